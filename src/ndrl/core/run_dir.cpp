#include "ndrl/core/run_dir.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <exception>
#include <map>
#include <mutex>

#include "ndrl/core/csv.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/progress.hpp"

namespace ndrl {
namespace fs = std::filesystem;

namespace {

Provenance& process_provenance() {
  static Provenance provenance;
  return provenance;
}

const std::string& this_cpu() {
  static const std::string cpu = [] {
    try {
      return cpu_description(read_file("/proc/cpuinfo"));
    } catch (const std::exception&) {
      return std::string("unknown");
    }
  }();
  return cpu;
}

// The file's text with this build's header: a file of an older build, whose header is a shorter
// prefix of this one (before the cpu or the resumed column), gets an empty cell for each column it
// lacks in each earlier row.
std::string with_current_header(const std::string& text) {
  const std::string current = kProvenanceHeader;
  const std::size_t eol = text.find('\n');
  if (eol == std::string::npos || eol >= current.size() || current.compare(0, eol + 1, text.substr(0, eol) + ",") != 0)
    return text;
  const std::string cells(static_cast<std::size_t>(std::count(current.begin() + static_cast<std::ptrdiff_t>(eol), current.end(), ',')), ',');
  std::string out = current + "\n";
  std::size_t pos = eol + 1;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    const std::size_t stop = end == std::string::npos ? text.size() : end;
    out += text.substr(pos, stop - pos) + cells + "\n";
    pos = stop + 1;
  }
  return out;
}

// Whether `checkpoints` holds a file an earlier start left (the run goes on from it).
bool holds_checkpoints(const fs::path& checkpoints) {
  std::error_code ec;
  if (!fs::is_directory(checkpoints, ec)) return false;
  for (const auto& entry : fs::directory_iterator(checkpoints, ec))
    if (entry.is_regular_file(ec)) return true;
  return false;
}

void append_provenance(const fs::path& file, bool resumed) {
  const Provenance& p = process_provenance();
  std::string text = fs::exists(file) ? with_current_header(read_file(file)) : std::string(kProvenanceHeader) + "\n";
  char when[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "unknown");
  text += csv_row(when, p.commit, p.gemm, p.cpu_kernels, p.threads, host, ::getpid(), this_cpu(), resumed ? "yes" : "no");
  write_file_atomic(file, text);
}

// Whether `existing`, read by this build, is the same run as `resolved`; an existing config
// this build cannot read (a key since removed, say) is not.
bool same_run(const std::string& existing, const std::string& resolved, const RunDir::Reresolve& reresolve) {
  if (existing == resolved) return true;
  if (!reresolve) return false;
  try {
    return reresolve(existing) == resolved;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

// The lock and the status of one open run directory, shared by every copy of its RunDir (and
// by a second RunDir::open of the same directory in this process).
struct RunDir::Session {
  fs::path dir;
  int fd = -1;
  int exceptions_at_open = 0;
  bool begun = false;
  ~Session() {
    if (begun) progress::end_run(dir, std::uncaught_exceptions() <= exceptions_at_open);
    if (fd >= 0) ::close(fd);  // releases the lock
  }
};

namespace {

std::mutex g_sessions_mutex;
std::map<std::string, std::weak_ptr<RunDir::Session>>& sessions() {
  static std::map<std::string, std::weak_ptr<RunDir::Session>> open_dirs;
  return open_dirs;
}

struct flock whole_file_lock(short type) {
  struct flock l{};
  l.l_type = type;
  l.l_whence = SEEK_SET;
  l.l_start = 0;
  l.l_len = 0;  // the whole file
  return l;
}

// Takes `dir`'s lock for this process, or says who holds it.
std::shared_ptr<RunDir::Session> lock_run_dir(const fs::path& dir) {
  std::lock_guard guard(g_sessions_mutex);
  const std::string key = fs::weakly_canonical(dir).string();
  if (auto existing = sessions()[key].lock()) return existing;
  auto session = std::make_shared<RunDir::Session>();
  session->dir = dir;
  session->exceptions_at_open = std::uncaught_exceptions();
  const fs::path file = dir / kRunLockFile;
  session->fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (session->fd < 0) throw BadInput("run directory '" + dir.string() + "': cannot open its lock file " + file.string());
  // An open-file-description lock: unlike a classic POSIX lock, closing another descriptor of
  // the file in this process (a status query, say) does not release it.
  struct flock l = whole_file_lock(F_WRLCK);
  if (::fcntl(session->fd, F_OFD_SETLK, &l) != 0)
    throw BadInput("run directory '" + dir.string() + "' is in use by another process; wait for it to end or " +
                   "stop it (`ndrl status " + dir.string() + "` says where it is)");
  sessions()[key] = session;
  return session;
}

}  // namespace

bool run_dir_locked(const fs::path& dir) {
  const int fd = ::open((dir / kRunLockFile).c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  struct flock l = whole_file_lock(F_WRLCK);
  const int rc = ::fcntl(fd, F_OFD_GETLK, &l);
  ::close(fd);
  return rc == 0 && l.l_type != F_UNLCK;
}

RunDir RunDir::open(const fs::path& path, const std::string& resolved_config_yaml, const Reresolve& reresolve,
                    const GoesOnFrom& goes_on_from) {
  RunDir dir;
  dir.path_ = path;
  const fs::path config = path / "config.yaml";
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_directory(path, ec))
    throw BadInput("run directory '" + path.string() + "' exists and is not a directory");
  require_writable_dir("--out", path);
  const bool had_lock_file = fs::exists(path / kRunLockFile, ec);
  fs::create_directories(path);
  dir.session_ = lock_run_dir(path);
  // A directory refused below keeps nothing of this attempt.
  struct Undo {
    fs::path lock_file;
    bool armed;
    ~Undo() {
      std::error_code ignored;
      if (armed) fs::remove(lock_file, ignored);
    }
  } undo{path / kRunLockFile, !had_lock_file};
  remove_stale_temporaries(path);  // a run killed in a write left them; nothing of this one is being written
  if (fs::exists(config)) {
    const std::string existing = read_file(config);
    if (!same_run(existing, resolved_config_yaml, reresolve))
      throw BadInput("run directory '" + path.string() + "' holds another config (" +
                     first_line_difference(existing, resolved_config_yaml) +
                     "); use another --out or remove it");
    dir.resumed_ = true;
  } else {
    write_file_atomic(config, resolved_config_yaml);
  }
  const bool resumed = goes_on_from ? goes_on_from(dir.checkpoints()) : holds_checkpoints(dir.checkpoints());
  fs::create_directories(dir.checkpoints());
  append_provenance(dir.file("provenance.csv"), resumed);
  undo.armed = false;
  if (!dir.session_->begun) {
    progress::begin_run(path, resolved_config_yaml);
    dir.session_->begun = true;
  }
  return dir;
}

void set_provenance(Provenance provenance) { process_provenance() = std::move(provenance); }

std::string cpu_description(const std::string& cpuinfo_text) {
  // The first processor's block ends at the first empty line.
  std::map<std::string, std::string> fields;
  std::size_t pos = 0;
  while (pos < cpuinfo_text.size()) {
    const std::size_t end = cpuinfo_text.find('\n', pos);
    const std::string line = cpuinfo_text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    pos = end == std::string::npos ? cpuinfo_text.size() : end + 1;
    const auto trim = [](std::string t) {
      const auto b = t.find_first_not_of(" \t"), e = t.find_last_not_of(" \t");
      return b == std::string::npos ? std::string() : t.substr(b, e - b + 1);
    };
    if (trim(line).empty()) {
      if (!fields.empty()) break;
      continue;
    }
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    fields.emplace(trim(line.substr(0, colon)), trim(line.substr(colon + 1)));
  }
  const auto get = [&](const std::string& key) {
    const auto it = fields.find(key);
    return it == fields.end() ? std::string() : it->second;
  };
  const std::string name = get("model name"), family = get("cpu family"), model = get("model");
  if (name.empty() && family.empty()) return "unknown";
  std::string out = name.empty() ? "unknown model name" : name;
  if (!family.empty()) out += " (family " + family + (model.empty() ? "" : " model " + model) + ")";
  return out;
}

}  // namespace ndrl
