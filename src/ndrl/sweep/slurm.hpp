// The Slurm launcher: one job array over the cells not done, each task an `ndrl sweep run-cell`.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "ndrl/sweep/directory.hpp"

namespace ndrl::sweep {

struct SlurmOptions {
  std::string log_level = "info";
  bool dry_run = false;  // write the script, do not submit
  std::string cells;     // --cells: submit only these (parse_cell_selection); "" = all
};
// Writes slurm/array.sbatch over the cells that are not done and submits it with sbatch,
// recording the job id in slurm/job_id. Refuses while a previous job of the sweep is queued.
int submit_sweep_slurm(const Sweep& sweep, const SlurmOptions& options);
// The sbatch script for these cells (array index i runs cells[i]).
std::string slurm_script(const Sweep& sweep, const std::vector<int>& cells, const std::filesystem::path& ndrl_exe,
                         const std::string& log_level);

}  // namespace ndrl::sweep
