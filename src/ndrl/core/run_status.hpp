// `ndrl status RUN_DIR`: where a run stands, from its files alone (status.yaml, the lock of
// RunDir::open, the files' times), so it answers for a run of another shell or another machine
// that shares the filesystem, and never disturbs it.
#pragma once

#include <ctime>
#include <filesystem>
#include <optional>
#include <string>

namespace ndrl {

enum class RunState { running, finished, stopped };
const char* run_state_name(RunState state);

struct RunReport {
  std::filesystem::path dir;
  RunState state = RunState::stopped;
  std::optional<long> pid;     // the process that wrote status.yaml
  bool has_status = false;     // status.yaml exists (builds before it wrote none)
  std::string experiment, config, seed, host, started_utc, updated_utc, said_state;
  std::time_t updated_unix = 0;     // when status.yaml was written
  std::time_t last_write_unix = 0;  // the newest file of the run
  std::string phase, phase_unit, phase_line;
  double phase_done = 0, phase_total = 0, phase_rate = 0;
  std::optional<double> phase_eta_s;
  std::string run_unit;
  double run_done = 0, run_total = 0;
  std::optional<double> run_eta_s;
  bool run_eta_estimate = true;
  std::optional<double> run_unit_growth_s;  // where the run ETA follows units growing longer
  std::optional<double> env_steps, last_eval_return, last_eval_env_steps;

  // The ETAs as of `now`: the recorded one less the time since it was recorded (running only).
  std::optional<double> run_eta_at(std::time_t now) const;
  std::optional<double> phase_eta_at(std::time_t now) const;
};

// BadInput when `dir` holds no run (no config.yaml).
RunReport read_run_report(const std::filesystem::path& dir);
// "1h 52m (estimate)" for a running run with an ETA, else "".
std::string run_eta_summary(const RunReport& report, std::time_t now);
// Prints the report; returns 0.
int print_run_status(const std::filesystem::path& dir);

}  // namespace ndrl
