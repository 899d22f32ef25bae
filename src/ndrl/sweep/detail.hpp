// Internals the sweep's files share: how a spec's config paths are resolved, mapped and
// labelled, and the small process, time and text helpers of the launchers. Not for use outside
// src/ndrl/sweep/.
#pragma once

#include <sys/types.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ndrl/core/error.hpp"
#include "ndrl/sweep/directory.hpp"

namespace ndrl::sweep::detail {

inline const char* const kConfigAxis = "config";

std::string flow_text(const YAML::Node& node);

// Where a sweep's relative config paths point. A sweep file's paths are relative to the current
// directory, else to the file's own directory, and come out absolute. A sweep directory's
// sweep.yaml names its own copies (configs/<label>.yaml), relative to that directory only, and
// they stay relative to it, so the directory can move; an absolute path there (a sweep made
// before the copies were kept) is taken as it is.
enum class PathBase { sweep_file, sweep_dir };

SweepSpec parse_sweep_text(const std::string& yaml, const std::string& source, const std::filesystem::path& origin,
                           PathBase base);

// Calls `f(path, field)` on every config path of a spec (base, the config axis, listed cells'
// config) and puts back what it returns.
template <class F>
void map_config_paths(SweepSpec& spec, F&& f) {
  if (!spec.base.empty()) spec.base = f(spec.base, std::string("base"));
  auto map_node = [&](YAML::Node node, const std::string& field) {
    if (!node.IsScalar()) throw_bad_value(field, flow_text(node), "must be a config file path");
    node = f(node.Scalar(), field);
  };
  if (spec.grid && spec.grid.IsMap())
    for (auto item : spec.grid)
      if (item.first.Scalar() == kConfigAxis && item.second.IsSequence())
        for (std::size_t i = 0; i < item.second.size(); ++i)
          map_node(item.second[i], "grid.config[" + std::to_string(i) + "]");
  for (std::size_t i = 0; i < spec.cells.size(); ++i)
    if (spec.cells[i][kConfigAxis]) map_node(spec.cells[i][kConfigAxis], "cells[" + std::to_string(i) + "].config");
}

// The deepest directory that holds every one of `paths`.
std::filesystem::path common_directory(const std::vector<std::string>& paths);
// A config as labels, cell names and the sweep directory's copies name it: its path below the
// deepest directory holding all the sweep's configs, without the extension. Configs of one
// folder are their stems (adaptation-det); swimmer/sac.yaml and hopper/sac.yaml stay apart.
std::string config_label(const std::string& path, const std::filesystem::path& root);
// A spec whose YAML nodes are its own (SweepSpec's copy shares them).
SweepSpec deep_copy(const SweepSpec& spec);
// Every config path of a spec, in map_config_paths' order.
std::vector<std::string> config_paths(const SweepSpec& spec);
// A config file as YAML data, without its comments and layout.
std::string config_content(const std::filesystem::path& path);

std::string hostname();
double now_unix();
int available_cores();
std::filesystem::path ndrl_executable();
std::string shell_quote(const std::string& text);
std::string format_duration(double seconds);
bool on_path(const std::string& program);
// A cell whose status says running under a process of this machine that is still alive.
bool running_here(const CellStatus& status);
double elapsed_s(const CellStatus& s);
// The status of a process's end: exit code, or 128 + signal.
void record_end(CellStatus& status, int wait_status);
std::string end_text(const CellStatus& s);
void append_line(const std::filesystem::path& log, const std::string& line);
std::string local_time_text();
std::string trim(std::string text);
// The job id `ndrl sweep --launcher slurm` recorded in slurm/job_id ("" when none).
std::string recorded_job_id(const Sweep& sweep);
// Whether squeue still lists the job.
bool slurm_job_queued(const std::string& job_id);

// A launcher's share of a sweep's work, in cells, for its progress line: the cells it runs to
// their end, the running ones by the fraction their run reports (status.yaml), less what each had
// done before the launcher first saw it running (a resumed cell), so that the rate counts this
// launcher's work alone.
class SweepWork {
 public:
  explicit SweepWork(int cells) : cells_(cells) {}
  // `cell` reports `fraction` of its run done; its first report fixes its head start.
  void running(int cell, double fraction);
  void finished(int cell);  // done or failed
  double total() const;     // the cells, less their head starts
  double done() const;

 private:
  int cells_;
  std::map<int, double> head_start_, share_;
  double finished_work_ = 0.0;
};

// What is left of a sweep in cell time (the seconds one cell runs, on the cores it was given),
// for `ndrl sweep status`: a running cell by its own ETA (status.yaml), any other unfinished cell
// by the mean cost of the finished cells of its group (the cells that differ only in their seed),
// less the share of its run it has done. In a group with no finished cell, the epochs its
// unfinished cells timed stand in: epoch 0 (warm-up and the first model round) at the median of
// the group's first epochs, each later one at the median of the later ones, or on their line
// where they grow beyond noise (progress::unit_trend; MBPO refits on a growing pool), summed over
// the epochs each cell has still to run. An unfinished cell without any of these is counted apart.
struct CellCost {
  std::string group;               // SweepCell::group()
  CellState state = CellState::pending;
  std::optional<double> cost_s;    // a done cell: the seconds its whole run took
  double fraction_done = 0.0;      // an unfinished cell: the share of its run done
  std::optional<double> eta_s;     // a running cell: its run's ETA
  std::vector<double> epoch_s;     // an unfinished cell: the seconds of each epoch it has finished
  int epochs = 0;                  // its run's epochs (0: not known, e.g. a cell not begun)
};
struct RemainingWork {
  double seconds = 0.0;                   // the cell time of the unfinished cells estimated
  int cells = 0;                          // how many unfinished cells that is
  int from_epochs = 0;                    // of them, estimated from unfinished seeds' epochs
  double longest_s = 0.0;                 // the longest of them
  std::map<std::string, int> unmeasured;  // group -> unfinished cells of it without an estimate
  // The wall time with `at_once` cells running side by side: the cell time shared out, but no
  // less than the longest cell.
  double wall_s(int at_once) const;
};
RemainingWork estimate_remaining(const std::vector<CellCost>& cells);

}  // namespace ndrl::sweep::detail
