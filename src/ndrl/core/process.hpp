// Running other programs (python3 for the figures, sbatch/squeue/sacct for Slurm) without a
// shell: the arguments go to the program verbatim, so a path or job id that holds quotes, `;`,
// `$( )` or a newline is data, never a command.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace ndrl {

struct ProcessResult {
  int exit_code = 0;   // the program's exit status; 128 + the signal when a signal ended it
  int signal = 0;      // the signal that ended it, 0 when it exited
  std::string output;  // its stdout and stderr together, when captured
};

// Runs argv[0] (looked up with find_program when it holds no '/') with argv[1...] as its
// arguments and waits for it. With `capture` its stdout and stderr are read into `output`;
// without, they are this process's (flushed first, so what was printed before comes first).
// Throws Error (failure) naming the program when it cannot be started (not found, not executable).
ProcessResult run_process(const std::vector<std::string>& argv, bool capture = false);

// Starts argv[0] (a path) with argv[1...] and returns at once with its pid (the caller waits):
// its stdout and stderr are appended to `log`, and its other descriptors are this process's
// (those without close-on-exec, such as a held lock). With `new_group` it leads a process group
// of its own from its first instruction on, so that a stop sent to the group reaches it and its
// children, while a terminal's Ctrl-C reaches only the caller. Throws Error (failure) naming the
// program or the log when it cannot be started.
pid_t spawn_logged(const std::vector<std::string>& argv, const std::filesystem::path& log, bool new_group);

// The first executable regular file called `name` in the directories of $PATH, or an empty path
// when there is none (or $PATH is unset). Empty $PATH entries (the current directory, to a
// shell) are skipped: a program is never picked up from wherever ndrl happens to run.
std::filesystem::path find_program(const std::string& name);

// This process's peak resident memory so far (getrusage's ru_maxrss), in MiB.
double peak_rss_mib();

}  // namespace ndrl
