// `ndrl sweep`: one experiment config run over a grid of overrides (seeds, envs, methods), on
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
// The sweep directory holds sweep.yaml (the resolved sweep: it refuses a different one, as a
// run directory refuses another config), configs/<label>.yaml (a copy of each config the sweep
// uses, made when it began; sweep.yaml names these, relative to the directory, so the directory
// can be moved or committed, and a resumed sweep whose config has changed since is refused),
// sweep.csv (the index), cells/<NNN>-<slug>/ (each cell's run directory, plus sweep-status and
// stdout.log) and slurm/ (script, job id, logs).
// A cell's sweep-status file, written only by the process that runs the cell, is the truth
// that the local pool, Slurm tasks and `ndrl sweep status` share.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace ndrl::experiments {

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

// Resolves and validates every cell's config (as `ndrl run` would, without running anything):
// a typo in a grid key is caught before the first cell starts.
void check_sweep_cells(const std::vector<SweepCell>& cells);

enum class CellState { pending, running, done, failed, interrupted };
const char* state_name(CellState state);

// A cell's sweep-status file.
struct CellStatus {
  CellState state = CellState::pending;
  int exit_code = 0;   // of `ndrl run`; 128 + signal when it died by a signal
  int signal = 0;      // the signal that ended it, 0 when it exited
  std::string host;
  long pid = 0;        // of the process supervising the cell (`ndrl sweep run-cell`)
  int attempt = 0;     // how many times the cell was started
  double started_unix = 0, finished_unix = 0;
  std::string slurm_job;  // <array job>_<task> when it ran under Slurm

  std::string to_yaml() const;
  static CellStatus from_yaml(const std::string& text, const std::string& source);
};

std::filesystem::path cell_status_path(const std::filesystem::path& cell_dir);
// pending when the file does not exist.
CellStatus read_cell_status(const std::filesystem::path& cell_dir);
void write_cell_status(const std::filesystem::path& cell_dir, const CellStatus& status);

// A sweep directory opened for work: its resolved spec and cells.
struct Sweep {
  std::filesystem::path dir;
  SweepSpec spec;
  std::vector<SweepCell> cells;

  std::filesystem::path cell_dir(const SweepCell& cell) const { return dir / "cells" / cell.name; }
  // Rewrites sweep.csv (cell,dir,config,overrides,status,exit_code,attempt,elapsed_s) from the status files.
  void write_index() const;
  // The cell's config as the index shows it: relative to the sweep directory when inside it.
  std::string index_config(const SweepCell& cell) const;
};

// runs/sweeps/<name>: where `ndrl sweep FILE` puts a sweep without --out (relative to the working directory).
std::filesystem::path default_sweep_dir(const SweepSpec& spec);

// Checks every cell and picks the directory (`out`, or runs/sweeps/<name>); a directory that
// holds another resolved sweep, or whose copy of a config differs from that config now (as YAML
// data: comments and layout do not count) is refused. With
// `create`, makes the directory and writes the config copies, sweep.yaml and sweep.csv (a rerun
// of the same sweep reopens it). A directory made before sweeps kept their configs (its
// sweep.yaml names them by absolute path) is upgraded in place.
Sweep open_sweep(const SweepSpec& spec, const std::string& out, bool create);
// Reopens an existing sweep directory (from its sweep.yaml; the cells' configs are its copies).
Sweep load_sweep(const std::filesystem::path& dir);
// True when `dir` holds a sweep (sweep.yaml).
bool is_sweep_dir(const std::filesystem::path& dir);

// `--cells`: the cell indices a launcher may run, from "4-7", "1,3,5" or "0-2,6" (ascending,
// each once); "" selects every cell. Bad text or an index outside [0, n_cells) is BadInput.
std::vector<int> parse_cell_selection(const std::string& text, int n_cells);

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

// `ndrl sweep run-cell DIR INDEX`: runs one cell's `ndrl run` (output to <cell>/stdout.log)
// and records its status. Returns 0 when done, 1 when failed, 128 + signal when interrupted,
// kCellBusyExit (touching nothing) when another process holds the cell's run.lock.
inline constexpr int kCellBusyExit = 75;  // EX_TEMPFAIL
int run_sweep_cell(const Sweep& sweep, int index, int threads, const std::string& log_level);

// `ndrl sweep status DIR`: every cell's state (a running one with its time so far and its last
// log line), with Slurm's view where a job was submitted and squeue/sacct exist; refreshes
// sweep.csv. Returns 0.
int print_sweep_status(const Sweep& sweep);

}  // namespace ndrl::experiments
