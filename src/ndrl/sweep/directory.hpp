// The sweep directory: its resolved spec and config copies, the index (sweep.csv), each cell's
// status file (the truth every launcher and `ndrl sweep status` share) and which cells a
// launcher may run.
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

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "ndrl/sweep/spec.hpp"

namespace ndrl {
class Config;
}

namespace ndrl::sweep {

// Validates one cell's resolved config as `ndrl run` would, without running anything; throws
// BadInput naming the field. The sweep library knows no experiment: the program passes the
// experiments' own check (apps/ndrl.cpp: the registry's prepare step).
using ConfigCheck = std::function<void(const Config&)>;

// Resolves and validates every cell's config (as `ndrl run` would, without running anything):
// a typo in a grid key is caught before the first cell starts.
void check_sweep_cells(const std::vector<SweepCell>& cells, const ConfigCheck& check);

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

// Checks every cell (`check`) and picks the directory (`out`, or runs/sweeps/<name>); a directory that
// holds another resolved sweep, or whose copy of a config differs from that config now (as YAML
// data: comments and layout do not count) is refused. With
// `create`, makes the directory and writes the config copies, sweep.yaml and sweep.csv (a rerun
// of the same sweep reopens it). A directory made before sweeps kept their configs (its
// sweep.yaml names them by absolute path) is upgraded in place.
Sweep open_sweep(const SweepSpec& spec, const std::string& out, bool create, const ConfigCheck& check);
// Reopens an existing sweep directory (from its sweep.yaml; the cells' configs are its copies).
Sweep load_sweep(const std::filesystem::path& dir);
// True when `dir` holds a sweep (sweep.yaml).
bool is_sweep_dir(const std::filesystem::path& dir);

// `--cells`: the cell indices a launcher may run, from "4-7", "1,3,5" or "0-2,6" (ascending,
// each once); "" selects every cell. Bad text or an index outside [0, n_cells) is BadInput.
std::vector<int> parse_cell_selection(const std::string& text, int n_cells);

}  // namespace ndrl::sweep
