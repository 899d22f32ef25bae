// Sweep files (`ndrl sweep`): one experiment config run over a grid of overrides (seeds, envs, methods), on
// this machine (a process pool) or on a Slurm cluster (one job array).
//
// A sweep file names a base config and what varies:
//
//   name: transition-seeds                        # default: the file's stem
//   base: configs/cartpole/transition-small.yaml  # relative to the current directory, else to the sweep file
//   overrides: {eval_windows: 40}                 # every cell
//   grid: {seed: [0, 1, 2, 3]}                    # cartesian product, first axis slowest
//   cells: [{model: ode}, {model: sde}]           # listed cells, each combined with every grid point
//   resources: {cpus: 2, mem: 4G, time: "04:00:00", partition: "", gpus: 0, max_parallel: 8}
//   aggregate: {bootstrap_resamples: 2000, confidence: 0.95, seed: 0}
//
// Keys are config keys as on `ndrl run`'s command line (dotted, or nested maps, which set their
// leaves one by one rather than replacing a section); the key `config` picks the base file per
// cell. Later wins: base file < overrides < listed cell < grid point; a key set by both a listed
// cell and the grid is refused as ambiguous.
//
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace ndrl::sweep {

struct SweepResources {
  int cpus = 1;                 // per cell: Slurm's --cpus-per-task; locally the default --jobs is cores / cpus
  std::string mem = "4G";       // per cell (Slurm --mem)
  std::string time = "04:00:00";  // per cell (Slurm --time)
  std::string partition;        // Slurm partition, empty: the cluster's default
  int gpus = 0;                 // Slurm --gres=gpu:N when > 0
  int max_parallel = 8;         // Slurm array tasks running at once (--array=...%N)

  template <class V>
  void fields(V& v) {
    v("cpus", cpus);
    v("mem", mem);
    v("time", time);
    v("partition", partition);
    v("gpus", gpus);
    v("max_parallel", max_parallel);
  }
  void validate() const;
};

// How `ndrl plot SWEEP_DIR` summarises seeds (summary.csv).
struct SweepAggregate {
  int bootstrap_resamples = 2000;
  double confidence = 0.95;
  std::uint64_t seed = 0;  // of the bootstrap streams

  template <class V>
  void fields(V& v) {
    v("bootstrap_resamples", bootstrap_resamples);
    v("confidence", confidence);
    v("seed", seed);
  }
  void validate() const;
};

// One config key set to one value; the value is YAML (a scalar, a list, ...).
struct SweepSetting {
  std::string key;  // dotted, e.g. data.train_windows
  YAML::Node value;
  std::string label;  // of a config: its path below the sweep's common config folder, no extension
  // key=value as `ndrl run` takes it (the value in YAML flow style).
  std::string assignment() const;
};

struct SweepCell {
  int index = 0;
  std::filesystem::path config;         // the base config file (in an opened sweep: its copy in the sweep directory)
  std::vector<SweepSetting> fixed;      // the sweep's `overrides`
  std::vector<SweepSetting> varying;    // from the listed cell and the grid point, in that order
  std::string name;                     // directory name under cells/: <NNN>-<slug of varying>

  // Every override, in the order they apply.
  std::vector<std::string> assignments() const;
  // The varying settings without `seed` (a config as config=<label>: its path below the folder
  // that holds all the sweep's configs, without the extension, e.g. adaptation-det when they
  // share one folder, swimmer/sac and hopper/sac when not): the cells that differ only in their
  // seed share it. "all" when nothing else varies.
  std::string group() const;
  // The varying settings as "k=v k=v" (a config as its label).
  std::string label() const;
};

struct SweepSpec {
  std::string name;
  std::string base;            // absolute path; may be empty when every cell sets `config`
  YAML::Node overrides;        // map
  YAML::Node grid;             // map: key -> list of values
  std::vector<YAML::Node> cells;
  SweepResources resources;
  SweepAggregate aggregate;

  template <class V>
  void fields(V& v) {
    v("name", name);
    v("base", base);
    v("overrides", overrides);
    v("grid", grid);
    v("cells", cells);
    v("resources", resources);
    v("aggregate", aggregate);
  }
  // The YAML of the resolved spec (every default; its config paths as they are).
  std::string resolved_yaml() const;
};

// Reads a sweep file; relative config paths are resolved against the current directory, then
// the sweep file's directory. Unknown keys and malformed axes are BadInput naming the field.
SweepSpec read_sweep_file(const std::filesystem::path& path);
// Parses sweep YAML text; `origin` is the directory that relative paths may be relative to.
SweepSpec parse_sweep(const std::string& yaml, const std::string& source, const std::filesystem::path& origin);

// The cells of a spec, in a stable order: listed cells (outer) x grid points (first axis slowest).
std::vector<SweepCell> expand_sweep(const SweepSpec& spec);

}  // namespace ndrl::sweep
