// The local launcher: a pool of `ndrl sweep run-cell` processes on this machine, and run-cell
// itself (one cell's `ndrl run`, its lock and its status file).
#pragma once

#include <string>

#include "ndrl/sweep/directory.hpp"

namespace ndrl::sweep {

struct LocalOptions {
  int jobs = 0;               // cells at once; 0: max(1, cores / resources.cpus)
  std::string log_level = "info";
  bool dry_run = false;
  std::string cells;  // --cells: run only these (parse_cell_selection); "" = all
};
// Runs every cell that is not done, `jobs` at a time, each with max(1, cores / jobs) LibTorch
// threads. A failing cell is marked failed and the rest go on. SIGINT/SIGTERM stop the running
// cells (marked interrupted; a rerun resumes them). Returns the exit status: 0 when every cell
// is done, 1 when some failed, 128 + signal when interrupted.
int run_sweep_local(const Sweep& sweep, const LocalOptions& options);

// `ndrl sweep run-cell DIR INDEX`: runs one cell's `ndrl run` (output to <cell>/stdout.log)
// and records its status. Returns 0 when done, 1 when failed, 128 + signal when interrupted,
// kCellBusyExit (touching nothing) when another process holds the cell's run.lock.
inline constexpr int kCellBusyExit = 75;  // EX_TEMPFAIL
int run_sweep_cell(const Sweep& sweep, int index, int threads, const std::string& log_level);

}  // namespace ndrl::sweep
