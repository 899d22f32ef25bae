#include "ndrl/core/process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "ndrl/core/error.hpp"

extern char** environ;

namespace ndrl {
namespace fs = std::filesystem;

fs::path find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (name.empty() || name.find('/') != std::string::npos || path == nullptr) return {};
  const std::string dirs = path;
  for (std::size_t begin = 0; begin <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', begin), dirs.size());
    if (end > begin) {
      const fs::path candidate = fs::path(dirs.substr(begin, end - begin)) / name;
      std::error_code ec;
      if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    begin = end + 1;
  }
  return {};
}

namespace {

// Closes a descriptor when it goes out of scope (every early return and throw included).
struct Fd {
  int fd = -1;
  ~Fd() { reset(); }
  void reset() {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
};

// posix_spawn's file actions, destroyed however the spawn ends.
struct SpawnSetup {
  posix_spawn_file_actions_t actions;
  SpawnSetup() { posix_spawn_file_actions_init(&actions); }
  ~SpawnSetup() { posix_spawn_file_actions_destroy(&actions); }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

// posix_spawn's attributes, destroyed however the spawn ends.
struct SpawnAttributes {
  posix_spawnattr_t attr;
  SpawnAttributes() { posix_spawnattr_init(&attr); }
  ~SpawnAttributes() { posix_spawnattr_destroy(&attr); }
  SpawnAttributes(const SpawnAttributes&) = delete;
  SpawnAttributes& operator=(const SpawnAttributes&) = delete;
};

}  // namespace

pid_t spawn_logged(const std::vector<std::string>& argv, const fs::path& log, bool new_group) {
  if (argv.empty()) throw Error(ExitCode::failure, "spawn_logged: no program given");
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  Fd out;
  out.fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (out.fd < 0) throw Error(ExitCode::failure, "cannot open '" + log.string() + "': " + std::strerror(errno));
  SpawnSetup setup;
  posix_spawn_file_actions_adddup2(&setup.actions, out.fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&setup.actions, out.fd, STDERR_FILENO);
  SpawnAttributes attributes;
  if (new_group) {
    posix_spawnattr_setflags(&attributes.attr, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes.attr, 0);  // a group of its own, led by the child
  }
  pid_t pid = 0;
  const int spawn_error = ::posix_spawn(&pid, argv[0].c_str(), &setup.actions, &attributes.attr, args.data(), environ);
  if (spawn_error != 0) throw Error(ExitCode::failure, "cannot run '" + argv[0] + "': " + std::strerror(spawn_error));
  return pid;
}

ProcessResult run_process(const std::vector<std::string>& argv, bool capture) {
  if (argv.empty()) throw Error(ExitCode::failure, "run_process: no program given");
  const std::string& program = argv[0];
  const fs::path file = program.find('/') != std::string::npos ? fs::path(program) : find_program(program);
  if (file.empty()) throw Error(ExitCode::failure, "cannot run '" + program + "': not found on PATH");

  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  SpawnSetup setup;
  Fd read_end, write_end;
  if (capture) {
    int fds[2];
    // O_CLOEXEC: neither end stays open in the child once it has its copies on 1 and 2 (else
    // its own write end would keep the pipe from ever reaching end-of-file).
    if (::pipe2(fds, O_CLOEXEC) != 0)
      throw Error(ExitCode::failure, "cannot run '" + program + "': pipe: " + std::strerror(errno));
    read_end.fd = fds[0];
    write_end.fd = fds[1];
    posix_spawn_file_actions_adddup2(&setup.actions, write_end.fd, STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&setup.actions, write_end.fd, STDERR_FILENO);
  } else {
    std::fflush(stdout);
    std::fflush(stderr);
  }

  pid_t pid = 0;
  const int spawn_error = ::posix_spawn(&pid, file.c_str(), &setup.actions, nullptr, args.data(), environ);
  if (spawn_error != 0)
    throw Error(ExitCode::failure, "cannot run '" + file.string() + "': " + std::strerror(spawn_error));
  write_end.reset();

  ProcessResult result;
  if (capture) {
    char buffer[4096];
    while (true) {
      const ssize_t n = ::read(read_end.fd, buffer, sizeof buffer);
      if (n > 0) result.output.append(buffer, static_cast<std::size_t>(n));
      else if (n == 0 || errno != EINTR) break;  // a stop signal (EINTR) must not cut the output short
    }
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw Error(ExitCode::failure, "waiting for '" + program + "': " + std::strerror(errno));
  }
  if (WIFSIGNALED(status)) {
    result.signal = WTERMSIG(status);
    result.exit_code = 128 + result.signal;
  } else {
    result.exit_code = WEXITSTATUS(status);
  }
  return result;
}

double peak_rss_mib() {
  struct rusage usage {};
  if (::getrusage(RUSAGE_SELF, &usage) != 0) return 0.0;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: KiB
}

}  // namespace ndrl
