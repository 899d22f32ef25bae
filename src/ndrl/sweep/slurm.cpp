#include "ndrl/sweep/slurm.hpp"

#include <cmath>
#include <cstdio>

#include "ndrl/core/config.hpp"
#include "ndrl/core/csv.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/process.hpp"
#include "ndrl/sweep/detail.hpp"

namespace ndrl::sweep {
namespace fs = std::filesystem;
using namespace detail;

std::string slurm_script(const Sweep& sweep, const std::vector<int>& cells, const fs::path& ndrl_exe,
                         const std::string& log_level) {
  const auto& r = sweep.spec.resources;
  const std::string dir = fs::absolute(sweep.dir).string();
  std::string s = "#!/bin/bash\n";
  s += "# Written by `ndrl sweep --launcher slurm`: array task i runs cell cells[i] of " + dir + ".\n";
  s += "#SBATCH --job-name=" + sweep.spec.name + "\n";
  s += "#SBATCH --array=0-" + std::to_string(cells.size() - 1) + "%" + std::to_string(r.max_parallel) + "\n";
  s += "#SBATCH --ntasks=1\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(r.cpus) + "\n";
  s += "#SBATCH --mem=" + r.mem + "\n";
  s += "#SBATCH --time=" + r.time + "\n";
  if (!r.partition.empty()) s += "#SBATCH --partition=" + r.partition + "\n";
  if (r.gpus > 0) s += "#SBATCH --gres=gpu:" + std::to_string(r.gpus) + "\n";
  s += "#SBATCH --output=" + dir + "/slurm/%A_%a.out\n";
  s += "#SBATCH --chdir=" + fs::current_path().string() + "\n";
  s += "cells=(";
  for (std::size_t i = 0; i < cells.size(); ++i) s += (i ? " " : "") + std::to_string(cells[i]);
  s += ")\n";
  s += "exec " + shell_quote(ndrl_exe.string()) + " --threads \"${SLURM_CPUS_PER_TASK:-" + std::to_string(r.cpus) +
       "}\" --log-level " + log_level + " sweep run-cell " + shell_quote(dir) +
       " \"${cells[$SLURM_ARRAY_TASK_ID]}\"\n";
  return s;
}

int submit_sweep_slurm(const Sweep& sweep, const SlurmOptions& options) {
  std::vector<int> todo;
  const std::vector<int> selected = parse_cell_selection(options.cells, static_cast<int>(sweep.cells.size()));
  for (int index : selected) {
    const CellStatus s = read_cell_status(sweep.cell_dir(sweep.cells[static_cast<std::size_t>(index)]));
    if (s.state != CellState::done) todo.push_back(index);
  }
  if (todo.empty()) {
    std::printf("sweep %s: all %zu %scells are done\n", sweep.spec.name.c_str(), selected.size(),
                options.cells.empty() ? "" : "selected ");
    return 0;
  }
  const std::string previous = recorded_job_id(sweep);
  if (!options.dry_run && slurm_job_queued(previous))
    throw BadInput("sweep '" + sweep.dir.string() + "': its Slurm job " + previous +
                   " is still queued or running (squeue); wait for it or scancel " + previous);
  const fs::path slurm_dir = sweep.dir / "slurm";
  const fs::path script = slurm_dir / "array.sbatch";
  write_file_atomic(script, slurm_script(sweep, todo, ndrl_executable(), options.log_level));
  std::string mapping;
  for (int index : todo) mapping += std::to_string(index) + "\n";
  write_file_atomic(slurm_dir / "array.cells", mapping);
  std::printf("sweep %s: %zu of %zu cells to run; script %s\n", sweep.spec.name.c_str(), todo.size(),
              sweep.cells.size(), script.c_str());
  if (options.dry_run) {
    for (std::size_t i = 0; i < todo.size(); ++i)
      std::printf("  array task %zu: cell %s\n", i, sweep.cells[static_cast<std::size_t>(todo[i])].name.c_str());
    std::printf("dry run: not submitted (sbatch %s submits it)\n", script.c_str());
    return 0;
  }
  if (!on_path("sbatch")) throw Error(ExitCode::failure, "sbatch is not on PATH: is this a Slurm login node?");
  const ProcessResult submitted = run_process({"sbatch", "--parsable", script.string()}, true);
  const std::string& out = submitted.output;
  const std::string job_id = trim(out.substr(0, out.find(';')));
  if (submitted.exit_code != 0 || job_id.empty() || job_id.find_first_not_of("0123456789") != std::string::npos)
    throw Error(ExitCode::failure,
                "sbatch failed (status " + std::to_string(submitted.exit_code) + "): " + trim(out));
  write_file_atomic(slurm_dir / "job_id", job_id + "\n");
  const fs::path history = slurm_dir / "submissions.csv";
  std::string log = fs::exists(history) ? read_file(history) : "job_id,submitted_unix,cells\n";
  log += csv_row(job_id, std::round(now_unix()), todo.size());
  write_file_atomic(history, log);
  std::printf("submitted Slurm job %s: %zu array tasks, at most %d at once; `ndrl sweep status %s` follows it\n",
              job_id.c_str(), todo.size(), sweep.spec.resources.max_parallel, sweep.dir.c_str());
  return 0;
}

}  // namespace ndrl::sweep
