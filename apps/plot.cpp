#include "plot.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/process.hpp"
#include "ndrl/experiments/registry.hpp"
#include "ndrl/sweep/aggregate.hpp"
#include "ndrl/sweep/directory.hpp"
#include "ndrl/sweep/status.hpp"

namespace ndrl::apps {

namespace {

// Figures are drawn by the matplotlib scripts shipped in share/ndrl/tools/plot, one per
// experiment (sweep.py for a sweep directory), with Debian's python3 (another python3 may come
// first on PATH), run without a shell: the directories reach the script verbatim, whatever they
// hold. Exit status 2 is the script's answer to bad input (a run without its results yet), said
// on one line of stderr already, so it is returned as it is.
int run_plot_script(const std::string& name, const std::vector<std::string>& dirs, const std::string& out) {
  const auto script = data_path("tools/plot") / (name + ".py");
  if (!std::filesystem::exists(script)) throw BadInput("plot: no figures are defined for experiment '" + name + "'");
  std::vector<std::string> argv{std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3",
                                script.string()};
  if (!out.empty()) argv.push_back("--out=" + out);  // one word, so an --out starting with '-' stays a value
  argv.push_back("--");                               // and a directory starting with '-' a directory
  argv.insert(argv.end(), dirs.begin(), dirs.end());
  const ProcessResult result = run_process(argv);
  if (result.exit_code == static_cast<int>(ExitCode::bad_input)) return result.exit_code;
  if (result.exit_code != 0)
    throw Error(ExitCode::failure,
                "plot: " + script.string() + " failed (exit status " + std::to_string(result.exit_code) + ")");
  return 0;
}

// The experiment a run directory holds (its config.yaml's `experiment`; fit-model's has none).
std::string run_experiment_name(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) throw BadInput("plot: '" + dir.string() + "' does not exist");
  if (!std::filesystem::is_directory(dir, ec))
    throw BadInput("plot: '" + dir.string() + "' is not a directory (give run directories or a sweep directory)");
  const auto config_file = dir / "config.yaml";
  if (!std::filesystem::is_regular_file(config_file, ec))
    throw BadInput("plot: '" + dir.string() + "' is not a run directory (no config.yaml)");
  const Config config = Config::from_file(config_file.string());  // names the file when it is not YAML
  const YAML::Node experiment = config.root()["experiment"];
  if (!experiment) return "fit-model";
  // The name picks the script that runs: only a known experiment, never a path.
  const auto names = experiments::experiment_names();
  if (!experiment.IsScalar() || std::find(names.begin(), names.end(), experiment.Scalar()) == names.end()) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    throw BadInput("plot: '" + config_file.string() + "': experiment '" +
                   (experiment.IsScalar() ? experiment.Scalar() : "<not a name>") + "' must be one of " + known);
  }
  return experiment.Scalar();
}

// Each experiment's own figures and claims over the finished cells of `sweeps` (their seeds
// together), in <figures>/<experiment>/, as `ndrl plot CELL_DIR...` would draw them.
int plot_finished_cells(const std::vector<ndrl::sweep::Sweep>& sweeps, const std::filesystem::path& figures) {
  std::map<std::string, std::vector<std::string>> done;  // experiment -> finished cell dirs
  for (const auto& sweep : sweeps)
    for (const auto& cell : sweep.cells) {
      const auto cell_dir = sweep.cell_dir(cell);
      if (ndrl::sweep::read_cell_status(cell_dir).state == ndrl::sweep::CellState::done)
        done[run_experiment_name(cell_dir)].push_back(cell_dir.string());
    }
  for (const auto& [experiment, dirs] : done) {
    if (!std::filesystem::exists(data_path("tools/plot") / (experiment + ".py"))) continue;
    std::printf("%s figures of %zu finished cell(s):\n", experiment.c_str(), dirs.size());
    if (const int rc = run_plot_script(experiment, dirs, (figures / experiment).string()); rc != 0) return rc;
  }
  return 0;
}

// A sweep directory: the aggregate (summary.csv, curves.csv, figures/curve_*, figures/iqm), then
// each experiment's own figures and claims over the sweep's finished cells.
int plot_sweep(const std::string& dir, const std::string& out) {
  const auto sweep = ndrl::sweep::load_sweep(dir);
  ndrl::sweep::aggregate_sweep(sweep);
  if (const int rc = run_plot_script("sweep", {dir}, out); rc != 0) return rc;
  return plot_finished_cells({sweep}, out.empty() ? sweep.dir / "figures" : std::filesystem::path(out));
}

// Several sweep directories, the parts of one grid (Fig. 5's tiers): each experiment's figures
// over the finished cells of all of them, in <out>/<experiment>/. Each sweep keeps its own
// aggregate (`ndrl plot SWEEP_DIR`); no file is written inside them.
int plot_sweeps(const std::vector<std::string>& dirs, const std::string& out) {
  if (out.empty())
    throw BadInput("plot: --out is required with several sweep directories (where the figures over all of them go)");
  std::vector<ndrl::sweep::Sweep> sweeps;
  for (const auto& dir : dirs) {
    std::error_code ec;
    if (!std::filesystem::exists(dir, ec)) throw BadInput("plot: '" + dir + "' does not exist");
    if (!ndrl::sweep::is_sweep_dir(dir))
      throw BadInput("plot: '" + dir + "' is not a sweep directory (no sweep.yaml); give run directories, one sweep " +
                     "directory, or several sweep directories with --out");
    sweeps.push_back(ndrl::sweep::load_sweep(dir));
  }
  return plot_finished_cells(sweeps, out);
}

}  // namespace

int plot(const std::vector<std::string>& run_dirs, const std::string& out) {
  if (!out.empty()) require_writable_dir("--out", out);
  if (run_dirs.size() == 1 && ndrl::sweep::is_sweep_dir(run_dirs[0])) return plot_sweep(run_dirs[0], out);
  if (std::any_of(run_dirs.begin(), run_dirs.end(), [](const std::string& d) { return ndrl::sweep::is_sweep_dir(d); }))
    return plot_sweeps(run_dirs, out);
  std::string experiment;
  for (const auto& dir : run_dirs) {
    const std::string name = run_experiment_name(dir);
    if (!experiment.empty() && name != experiment)
      throw BadInput("plot: '" + dir + "' is a " + name + " run, the others are " + experiment + " runs");
    experiment = name;
  }
  return run_plot_script(experiment, run_dirs, out);
}

}  // namespace ndrl::apps
