// Running other programs (python3 for the figures, sbatch/squeue/sacct for Slurm) without a
// shell: the arguments go to the program verbatim, so a path or job id that holds quotes, `;`,
// `$( )` or a newline is data, never a command.
#pragma once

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

// The first executable regular file called `name` in the directories of $PATH, or an empty path
// when there is none (or $PATH is unset). Empty $PATH entries (the current directory, to a
// shell) are skipped: a program is never picked up from wherever ndrl happens to run.
std::filesystem::path find_program(const std::string& name);

}  // namespace ndrl
