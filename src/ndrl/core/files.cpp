#include "ndrl/core/files.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "ndrl/core/error.hpp"

namespace ndrl {
namespace fs = std::filesystem;

namespace {

// Test hook (tests/e2e/kill_at_write_test.sh): NDRL_TEST_KILL_AT_WRITE=N makes the process
// SIGKILL itself in its N-th atomic write, once the temporary file is complete and before the
// rename: the worst moment for a kill, aimed at each write of a run in turn. Unset, as always
// outside tests, it does nothing.
void kill_here_if_asked() {
  static const long target = [] {
    const char* n = std::getenv("NDRL_TEST_KILL_AT_WRITE");
    return n ? std::strtol(n, nullptr, 10) : 0L;
  }();
  static std::atomic<long> writes{0};
  if (target > 0 && ++writes == target) ::kill(::getpid(), SIGKILL);
}

}  // namespace

void write_file_atomic(const fs::path& path, std::string_view content) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  const fs::path tmp = path.string() + ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(ExitCode::failure, "cannot write '" + tmp.string() + "': " + std::strerror(errno));
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string reason = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      throw Error(ExitCode::failure, "cannot write '" + tmp.string() + "': " + reason);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(tmp.c_str());
    throw Error(ExitCode::failure, "cannot flush '" + tmp.string() + "': " + std::strerror(errno));
  }
  kill_here_if_asked();
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw Error(ExitCode::failure, "cannot rename '" + tmp.string() + "' to '" + path.string() + "': " + reason);
  }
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
