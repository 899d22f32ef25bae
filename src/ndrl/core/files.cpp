#include "ndrl/core/files.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <ostream>
#include <sstream>
#include <streambuf>
#include <vector>

#include "ndrl/core/error.hpp"
#include "ndrl/core/interrupt.hpp"

namespace ndrl {
namespace fs = std::filesystem;

namespace {

long number_in_env(const char* name, long otherwise) {
  const char* text = std::getenv(name);
  return text ? std::strtol(text, nullptr, 10) : otherwise;
}

// Test hook (tests/e2e/kill_at_write_test.sh, interrupt_test.sh): NDRL_TEST_KILL_AT_WRITE=N
// makes the process raise a signal in its N-th atomic write, once the temporary file is complete
// and before the rename. SIGKILL by default, the worst moment for a kill, aimed at each write of a
// run in turn; NDRL_TEST_KILL_SIGNAL=15 (or 2) raises SIGTERM (SIGINT), which must wait for the
// rename. NDRL_TEST_KILL_AT_WRITE_OF=NAME aims at the first write of a file named NAME instead,
// wherever it falls in the run. Unset, as always outside tests, it does nothing.
void kill_here_if_asked(const fs::path& path) {
  static const long target = number_in_env("NDRL_TEST_KILL_AT_WRITE", 0);
  static const char* name = std::getenv("NDRL_TEST_KILL_AT_WRITE_OF");
  static const int signal = static_cast<int>(number_in_env("NDRL_TEST_KILL_SIGNAL", SIGKILL));
  static std::atomic<long> writes{0};
  const long n = ++writes;
  // To this thread, which is inside the write.
  if ((target > 0 && n == target) || (name && *name && path.filename() == name)) ::raise(signal);
}

// The writer's pid in the name of a write_file_atomic temporary, "<name>.tmp-<pid>"; 0 for any
// other name.
pid_t temporary_writer(const std::string& name) {
  const auto at = name.rfind(".tmp-");
  if (at == std::string::npos || at == 0) return 0;
  const std::string digits = name.substr(at + 5);
  const bool number = !digits.empty() && digits.size() <= 9 &&
                      std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!number) return 0;
  return static_cast<pid_t>(std::stol(digits));
}

bool process_alive(pid_t pid) { return ::kill(pid, 0) == 0 || errno == EPERM; }

// Whether `dir` exists and takes new entries, or can be made: a directory is made and removed at
// once in its nearest existing part, so a path under /proc, under a regular file, with a name
// over the file system's limit, or in a read-only file system fails here and nothing is left
// behind. The reason it cannot, or "".
std::string probe_directory(const fs::path& dir) {
  std::error_code ec;
  fs::path existing = fs::absolute(dir, ec);
  if (ec) return ec.message();
  while (!fs::exists(existing, ec) && existing.has_relative_path()) existing = existing.parent_path();
  if (!fs::is_directory(existing, ec)) return "'" + existing.string() + "' is not a directory";
  // The first missing component must be a valid name there (NAME_MAX), which mkdtemp alone
  // would not show.
  const fs::path missing = fs::absolute(dir, ec).lexically_relative(existing);
  for (const auto& part : missing)
    if (part.string().size() > NAME_MAX) return std::strerror(ENAMETOOLONG);
  std::string probe = (existing / ".ndrl-probe-XXXXXX").string();
  if (::mkdtemp(probe.data()) == nullptr) return "no directory can be made in '" + existing.string() + "': " + std::strerror(errno);
  fs::remove(probe, ec);
  return "";
}

// An output stream buffer over a file descriptor: 1 MiB buffered, larger writes passed straight
// to write(2). error() is the errno of the first failed write (0 while none failed).
class FdOutBuf : public std::streambuf {
 public:
  explicit FdOutBuf(int fd) : fd_(fd), buffer_(std::size_t{1} << 20) { setp(buffer_.data(), buffer_.data() + buffer_.size()); }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char* data, std::streamsize n) override {
    if (n < epptr() - pptr()) {
      std::memcpy(pptr(), data, static_cast<std::size_t>(n));
      pbump(static_cast<int>(n));
      return n;
    }
    if (!drain() || !put(data, static_cast<std::size_t>(n))) return 0;
    return n;
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool put(const char* data, std::size_t n) {
    while (n > 0) {
      const ssize_t done = ::write(fd_, data, n);
      if (done < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        return false;
      }
      data += done;
      n -= static_cast<std::size_t>(done);
    }
    return true;
  }
  bool drain() {
    if (error_ != 0) return false;
    const bool ok = put(pbase(), static_cast<std::size_t>(pptr() - pbase()));
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return ok;
  }

  int fd_;
  std::vector<char> buffer_;
  int error_ = 0;
};

}  // namespace

void write_file_atomic(const fs::path& path, std::string_view content) {
  write_file_atomic(path, [&](std::ostream& out) { out.write(content.data(), static_cast<std::streamsize>(content.size())); });
}

void write_file_atomic(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  // A SIGINT or SIGTERM from here on ends the process after the rename, not between a complete
  // temporary and its rename (which would leave the temporary and lose the write).
  const AtomicWriteGuard no_interrupt_inside;
  const fs::path tmp = path.string() + ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(ExitCode::failure, "cannot write '" + tmp.string() + "': " + std::strerror(errno));
  // On any failure: the temporary goes, and `path` keeps its old content.
  const auto discard = [&] {
    ::close(fd);
    ::unlink(tmp.c_str());
  };
  FdOutBuf buf(fd);
  {
    std::ostream out(&buf);
    try {
      write(out);
    } catch (...) {
      discard();
      throw;
    }
    out.flush();
    if (!out || buf.error() != 0) {
      const std::string reason = std::strerror(buf.error() != 0 ? buf.error() : EIO);
      discard();
      throw Error(ExitCode::failure, "cannot write '" + tmp.string() + "': " + reason);
    }
  }
  if (::fsync(fd) != 0) {
    const std::string reason = std::strerror(errno);
    discard();
    throw Error(ExitCode::failure, "cannot flush '" + tmp.string() + "': " + reason);
  }
  if (::close(fd) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw Error(ExitCode::failure, "cannot flush '" + tmp.string() + "': " + reason);
  }
  kill_here_if_asked(path);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw Error(ExitCode::failure, "cannot rename '" + tmp.string() + "' to '" + path.string() + "': " + reason);
  }
}

void require_writable_file(const std::string& flag, const fs::path& path) {
  const std::string allowed = "must be a file path that can be written";
  if (path.empty()) throw_bad_value(flag, "''", allowed);
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw_bad_value(flag, path.string(), allowed + " (it is a directory)");
  if (path.string().size() + 16 >= PATH_MAX) throw_bad_value(flag, path.string(), allowed + " (path too long)");
  if (path.filename().string().size() > NAME_MAX) throw_bad_value(flag, path.string(), allowed + " (file name too long)");
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const std::string reason = probe_directory(parent);
  if (!reason.empty()) throw_bad_value(flag, path.string(), allowed + " (" + reason + ")");
}

void require_writable_dir(const std::string& flag, const fs::path& dir) {
  const std::string allowed = "must be a directory that can be created and written";
  if (dir.empty()) throw_bad_value(flag, "''", allowed);
  if (dir.string().size() + kMaxRelativeName >= PATH_MAX)
    throw_bad_value(flag, dir.string().substr(0, 60) + "...",
                    allowed + " (a path of at most " + std::to_string(PATH_MAX - kMaxRelativeName - 1) +
                        " bytes; this one has " + std::to_string(dir.string().size()) + ")");
  const std::string reason = probe_directory(dir);
  if (!reason.empty()) throw_bad_value(flag, dir.string(), allowed + " (" + reason + ")");
}

std::size_t remove_stale_temporaries(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return 0;
  std::vector<fs::path> stale;
  const auto options = fs::directory_options::skip_permission_denied;
  for (fs::recursive_directory_iterator it(dir, options, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code type_ec;
    if (!it->is_regular_file(type_ec)) continue;
    const pid_t writer = temporary_writer(it->path().filename().string());
    if (writer > 0 && (writer == ::getpid() || !process_alive(writer))) stale.push_back(it->path());
  }
  std::size_t removed = 0;
  for (const auto& file : stale) removed += fs::remove(file, ec) ? 1 : 0;
  return removed;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadInput("file '" + path.string() + "' cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string first_line_difference(const std::string& existing, const std::string& proposed) {
  std::istringstream sa(existing), sb(proposed);
  std::string la, lb;
  while (true) {
    const bool ga = static_cast<bool>(std::getline(sa, la));
    const bool gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga && !gb) return "";
    if (!ga) la = "<end>";
    if (!gb) lb = "<end>";
    if (la != lb) return "'" + la + "' there, '" + lb + "' here";
  }
}

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

fs::path data_path(const std::string& relative) {
  std::vector<fs::path> roots;
  if (const char* env = std::getenv("NDRL_DATA_DIR"); env && *env) roots.emplace_back(env);
  const fs::path exe = executable_dir();
  roots.push_back(exe / ".." / "share" / "ndrl");
  roots.push_back(exe / ".." / ".." / "share" / "ndrl");
  for (const auto& root : roots) {
    const fs::path candidate = root / relative;
    if (fs::exists(candidate)) return fs::weakly_canonical(candidate);
  }
  std::string tried;
  for (const auto& root : roots) tried += (tried.empty() ? "" : ", ") + (root / relative).string();
  throw Error(ExitCode::failure, "ndrl data '" + relative + "' not found (tried " + tried +
                                     "); set NDRL_DATA_DIR to the folder holding assets/");
}

}  // namespace ndrl
