#include "ndrl/core/run_dir.hpp"

#include <fcntl.h>
#include <unistd.h>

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

void append_provenance(const fs::path& file) {
  const Provenance& p = process_provenance();
  std::string text = fs::exists(file) ? read_file(file) : "started_utc,commit,gemm_backend,cpu_kernels,threads,host,pid\n";
  char when[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "unknown");
  text += csv_row(when, p.commit, p.gemm, p.cpu_kernels, p.threads, host, ::getpid());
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

RunDir RunDir::open(const fs::path& path, const std::string& resolved_config_yaml, const Reresolve& reresolve) {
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
  fs::create_directories(dir.checkpoints());
  append_provenance(dir.file("provenance.csv"));
  undo.armed = false;
  if (!dir.session_->begun) {
    progress::begin_run(path, resolved_config_yaml);
    dir.session_->begun = true;
  }
  return dir;
}

void set_provenance(Provenance provenance) { process_provenance() = std::move(provenance); }

}  // namespace ndrl
