#include "ndrl/sweep/status.hpp"

#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <optional>

#include "ndrl/core/config.hpp"
#include "ndrl/core/csv.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/process.hpp"
#include "ndrl/core/run_status.hpp"
#include "ndrl/sweep/detail.hpp"

namespace ndrl::sweep {
namespace fs = std::filesystem;
using namespace detail;

namespace {

// The last line a cell's run wrote to its log.txt, without its time stamp and level: how far a
// running cell has got ("" without a log).
std::string last_log_message(const fs::path& cell_dir) {
  std::ifstream in(cell_dir / "log.txt", std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff tail = std::min<std::streamoff>(size, 4096);
  in.seekg(size - tail);
  std::string text(static_cast<std::size_t>(tail), '\0');
  in.read(text.data(), tail);
  while (!text.empty() && text.back() == '\n') text.pop_back();
  const auto newline = text.rfind('\n');
  std::string line = newline == std::string::npos ? text : text.substr(newline + 1);
  if (!line.empty() && line[0] == '[') {
    const auto stamp_end = line.find("] ");
    const auto level_end = stamp_end == std::string::npos ? stamp_end : line.find(' ', stamp_end + 2);
    if (level_end != std::string::npos) line = line.substr(level_end + 1);
  }
  return line;
}

// A running cell's place from its run's status.yaml (`ndrl status`): "epoch 4/20, ETA 1h 06m (estimate);
// <its progress line>", or "" when its run has not said yet (a build before status.yaml).
std::string cell_progress(const fs::path& cell_dir) {
  if (!fs::exists(cell_dir / "config.yaml")) return "";
  const RunReport r = read_run_report(cell_dir);
  if (r.state != RunState::running) return "";
  std::string text;
  if (!r.run_unit.empty() && r.run_total > 0)
    text = r.run_unit + " " + std::to_string(static_cast<int>(r.run_done) + 1) + "/" +
           std::to_string(static_cast<int>(r.run_total));
  const std::string eta = run_eta_summary(r, std::time(nullptr));
  if (!eta.empty()) text += (text.empty() ? "" : ", ") + std::string("ETA ") + eta;
  if (!r.phase_line.empty()) text += (text.empty() ? "" : "; ") + r.phase_line;
  return text;
}

// The seconds of each epoch a cell's run has timed (metrics.csv `time` rows `epoch_seconds`, in
// order); none without a metrics.csv of epochs.
std::vector<double> timed_epochs(const fs::path& cell_dir) {
  std::vector<double> seconds;
  try {
    const TextCsv metrics = read_text_csv(cell_dir / "metrics.csv");
    const std::size_t phase = metrics.column("phase"), metric = metrics.column("metric"), value = metrics.column("value");
    for (const auto& row : metrics.rows)
      if (row[phase] == "time" && row[metric] == "epoch_seconds") seconds.push_back(std::stod(row[value]));
  } catch (const std::exception&) {  // no metrics.csv, or not one of epochs
    seconds.clear();
  }
  return seconds;
}

// A done cell's whole run time: its one attempt's wall time, or for a resumed cell (whose status
// keeps its last attempt only) the sum of the epochs its run timed; nothing when neither is known.
std::optional<double> cell_cost(const fs::path& cell_dir, const CellStatus& s) {
  if (s.attempt == 1 && s.finished_unix > s.started_unix && s.started_unix > 0) return elapsed_s(s);
  const std::vector<double> epochs = timed_epochs(cell_dir);
  if (epochs.empty()) return std::nullopt;
  double total = 0.0;
  for (double e : epochs) total += e;
  return total;
}

// "left: about 13.2 h of cell time in 12 unfinished cells (...), about 6.6 h with 2 at a time, as
// now; not estimated, ...".
std::string remaining_text(const RemainingWork& left, int running) {
  std::string text;
  if (left.cells > 0) {
    text = "left: about " + format_duration(left.seconds) + " of cell time in " + std::to_string(left.cells) +
           " unfinished cell" + (left.cells == 1 ? "" : "s") +
           " (from the running cells' ETAs and the finished seeds of each config" +
           (left.from_epochs > 0 ? ", and for " + std::to_string(left.from_epochs) + " cells of configs with none finished, the epochs their seeds have timed" : std::string()) +
           ")";
    if (running > 1)
      text += ", about " + format_duration(left.wall_s(running)) + " with " + std::to_string(running) +
              " at a time, as now";
  }
  if (!left.unmeasured.empty()) {
    int n = 0, listed = 0;
    std::string groups;
    for (const auto& [group, count] : left.unmeasured) {
      n += count;
      if (++listed <= 4) groups += (groups.empty() ? "" : ", ") + group + " (" + std::to_string(count) + ")";
    }
    if (listed > 4) groups += " and " + std::to_string(listed - 4) + " more";
    text += std::string(text.empty() ? "left:" : ";") + " not estimated, " + std::to_string(n) + " cell" +
            (n == 1 ? "" : "s") + " with no finished seed of their config yet: " + groups;
  }
  return text;
}

}  // namespace

int print_sweep_status(const Sweep& sweep) {
  // Slurm's view of the recorded job, per cell: squeue (-r: one line per array task, pending
  // ones included) for queued and running tasks, sacct (when accounting is on) for the rest.
  std::map<int, std::string> slurm_state;
  const std::string job_id = recorded_job_id(sweep);
  if (!job_id.empty()) {
    std::vector<int> task_cell;
    std::istringstream mapping(read_file(sweep.dir / "slurm" / "array.cells"));
    for (int index; mapping >> index;) task_cell.push_back(index);
    auto record = [&](const std::string& job_task, const std::string& state) {
      const auto underscore = job_task.find('_');
      if (underscore == std::string::npos || job_task.substr(0, underscore) != job_id) return;
      const std::string task = job_task.substr(underscore + 1);
      if (task.empty() || task.find_first_not_of("0123456789") != std::string::npos) return;
      const int t = std::atoi(task.c_str());
      if (t < static_cast<int>(task_cell.size())) slurm_state.emplace(task_cell[static_cast<std::size_t>(t)], state);
    };
    if (on_path("squeue")) {
      const ProcessResult queue = run_process({"squeue", "-h", "-r", "-j", job_id, "-o", "%i %T"}, true);
      std::istringstream lines(queue.exit_code == 0 ? queue.output : "");
      for (std::string id, state; lines >> id >> state;) record(id, state);
    }
    if (on_path("sacct")) {
      const ProcessResult accounting =
          run_process({"sacct", "-n", "-P", "-X", "-j", job_id, "-o", "JobID,State"}, true);
      std::istringstream lines(accounting.exit_code == 0 ? accounting.output : "");
      for (std::string line; std::getline(lines, line);) {
        const auto bar = line.find('|');
        if (bar != std::string::npos) record(line.substr(0, bar), trim(line.substr(bar + 1)));
      }
    }
    std::printf("Slurm job %s%s\n", job_id.c_str(),
                on_path("squeue") ? "" : " (squeue is not on PATH: states from the run directories only)");
  }
  std::map<CellState, int> counts;
  std::vector<CellCost> costs;
  int running_now = 0;
  std::printf("%-5s %-40s %-11s %5s %7s %9s  %s\n", "cell", "dir", "state", "exit", "attempt", "elapsed", "note");
  for (const auto& cell : sweep.cells) {
    const CellStatus s = read_cell_status(sweep.cell_dir(cell));
    // A cell recorded as running here whose process is gone counts, and shows, as interrupted.
    const bool gone =
        s.state == CellState::running && s.slurm_job.empty() && !running_here(s) && s.host == hostname();
    const CellState shown = gone ? CellState::interrupted : s.state;
    ++counts[shown];
    CellCost cost{cell.group(), shown, std::nullopt, 0.0, std::nullopt, {}, 0};
    if (s.state == CellState::done) {
      cost.cost_s = cell_cost(sweep.cell_dir(cell), s);
    } else if (fs::exists(sweep.cell_dir(cell) / "config.yaml")) {
      try {
        const RunReport r = read_run_report(sweep.cell_dir(cell));
        if (r.run_total > 0) cost.fraction_done = r.run_done / r.run_total;
        if (r.state == RunState::running) cost.eta_s = r.run_eta_at(std::time(nullptr));
        if (r.run_unit == "epoch") cost.epochs = static_cast<int>(r.run_total);
        cost.epoch_s = timed_epochs(sweep.cell_dir(cell));
      } catch (const std::exception&) {  // a run directory it cannot read: no estimate of its own
      }
    }
    std::string note;
    std::string elapsed = s.finished_unix > 0 ? format_duration(elapsed_s(s)) : "-";
    // A resumed cell's status keeps its last attempt only: show its whole run time instead.
    if (s.state == CellState::done && s.attempt > 1 && cost.cost_s) {
      elapsed = format_duration(*cost.cost_s);
      note = "elapsed: its epochs' times summed over " + std::to_string(s.attempt) +
             " attempts (work lost to an interruption left out)";
    }
    if (const auto it = slurm_state.find(cell.index); it != slurm_state.end())
      note = "slurm " + it->second + (note.empty() ? "" : "; " + note);
    else if (gone) note = "its process is gone (a rerun resumes it)";
    else if (s.state == CellState::running && s.slurm_job.empty() && s.host != hostname())
      note = "running on host " + s.host + ", as its last write says (this machine cannot see that process)";
    if (shown == CellState::running) ++running_now;
    costs.push_back(cost);
    if (shown == CellState::running) {
      if (s.started_unix > 0) elapsed = format_duration(now_unix() - s.started_unix);  // so far
      // Where its run says it is; a run of an older build: the last line it logged.
      std::string where = cell_progress(sweep.cell_dir(cell));
      if (where.empty()) where = last_log_message(sweep.cell_dir(cell));
      if (!where.empty()) note += (note.empty() ? "" : "; ") + where;
    }
    std::printf("%-5d %-40s %-11s %5d %7d %9s  %s\n", cell.index, cell.name.c_str(), state_name(shown), s.exit_code,
                s.attempt, elapsed.c_str(), note.c_str());
  }
  std::printf("%zu cells:", sweep.cells.size());
  for (auto state : {CellState::done, CellState::running, CellState::failed, CellState::interrupted, CellState::pending})
    std::printf(" %d %s", counts[state], state_name(state));
  std::printf("\n");
  if (const std::string left = remaining_text(estimate_remaining(costs), running_now); !left.empty())
    std::printf("%s\n", left.c_str());
  sweep.write_index();
  return 0;
}

}  // namespace ndrl::sweep
