#include "ndrl/core/run_status.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "ndrl/core/error.hpp"
#include "ndrl/core/progress.hpp"
#include "ndrl/core/run_dir.hpp"

namespace ndrl {
namespace fs = std::filesystem;

const char* run_state_name(RunState state) {
  switch (state) {
    case RunState::running: return "running";
    case RunState::finished: return "finished";
    case RunState::stopped: return "stopped";
  }
  return "?";
}

namespace {

std::time_t file_time(const fs::path& file) {
  std::error_code ec;
  const auto t = fs::last_write_time(file, ec);
  if (ec) return 0;
  // file_clock and system_clock share their epoch on Linux (libstdc++ 12: both count from 1970
  // in nanoseconds, file_clock offset by a fixed amount), so convert through the difference now.
  const auto now_file = fs::file_time_type::clock::now();
  const auto now_sys = std::chrono::system_clock::now();
  return std::chrono::system_clock::to_time_t(
      now_sys + std::chrono::duration_cast<std::chrono::system_clock::duration>(t - now_file));
}

// The newest write among the run's files (its top level and checkpoints/), the lock aside.
std::time_t newest_write(const fs::path& dir) {
  std::time_t newest = 0;
  for (const fs::path& d : {dir, dir / "checkpoints"}) {
    std::error_code ec;
    for (fs::directory_iterator it(d, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->path().filename() == kRunLockFile || !it->is_regular_file(ec)) continue;
      newest = std::max(newest, file_time(it->path()));
    }
  }
  return newest;
}

std::string text(const YAML::Node& node, const char* key) {
  return node[key] ? node[key].as<std::string>() : std::string();
}
std::optional<double> number(const YAML::Node& node, const char* key) {
  if (!node[key]) return std::nullopt;
  try {
    return node[key].as<double>();
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

std::string local_time(std::time_t t) {
  char when[64];
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S %Z", std::localtime(&t));
  return when;
}

std::string count(double x) {
  // 67,100 rather than 67100: env steps and budgets read at a glance.
  std::string digits = fmt::format("{}", static_cast<long long>(std::llround(x)));
  std::string out;
  const std::size_t start = digits[0] == '-' ? 1 : 0;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > start && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

}  // namespace

std::optional<double> RunReport::run_eta_at(std::time_t now) const {
  if (state != RunState::running || !run_eta_s) return std::nullopt;
  return std::max(0.0, *run_eta_s - static_cast<double>(now - updated_unix));
}

std::optional<double> RunReport::phase_eta_at(std::time_t now) const {
  if (state != RunState::running || !phase_eta_s) return std::nullopt;
  return std::max(0.0, *phase_eta_s - static_cast<double>(now - updated_unix));
}

RunReport read_run_report(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw BadInput("status: '" + dir.string() + "' is not a directory (give a run directory, e.g. runs/hopper-sde-0)");
  if (!fs::exists(dir / "config.yaml") && fs::exists(dir / "sweep.yaml"))
    throw BadInput("status: '" + dir.string() + "' is a sweep directory: `ndrl sweep status " + dir.string() +
                   "` shows its cells (and `ndrl status` one cell's directory)");
  if (!fs::exists(dir / "config.yaml"))
    throw BadInput("status: '" + dir.string() + "' holds no run (no config.yaml): nothing has been run there");
  RunReport r;
  r.dir = dir;
  const bool locked = run_dir_locked(dir);
  r.last_write_unix = newest_write(dir);
  const fs::path status = dir / "status.yaml";
  YAML::Node s;
  if (fs::exists(status)) {
    try {
      s = YAML::LoadFile(status.string());
    } catch (const YAML::Exception&) {
      s = YAML::Node();  // being replaced right now is impossible (atomic writes); a damaged file says nothing
    }
  }
  r.has_status = s.IsMap();
  if (r.has_status) {
    r.experiment = text(s, "experiment");
    r.config = text(s, "config");
    r.seed = text(s, "seed");
    r.host = text(s, "host");
    r.started_utc = text(s, "started_utc");
    r.updated_utc = text(s, "updated_utc");
    r.said_state = text(s, "state");
    if (const auto pid = number(s, "pid")) r.pid = static_cast<long>(*pid);
    r.updated_unix = static_cast<std::time_t>(number(s, "updated_unix").value_or(0));
    r.phase = text(s, "phase");
    r.phase_unit = text(s, "phase_unit");
    r.phase_line = text(s, "phase_line");
    r.phase_done = number(s, "phase_done").value_or(0);
    r.phase_total = number(s, "phase_total").value_or(0);
    r.phase_rate = number(s, "phase_rate_per_s").value_or(0);
    r.phase_eta_s = number(s, "phase_eta_s");
    r.run_unit = text(s, "run_unit");
    r.run_done = number(s, "run_done").value_or(0);
    r.run_total = number(s, "run_total").value_or(0);
    r.run_eta_s = number(s, "run_eta_s");
    r.run_eta_estimate = text(s, "run_eta_estimate") != "false";
    r.run_unit_growth_s = number(s, "run_unit_growth_s");
    r.env_steps = number(s, "env_steps");
    r.last_eval_return = number(s, "last_eval_return");
    r.last_eval_env_steps = number(s, "last_eval_env_steps");
  } else {
    // A run of a build before status.yaml: what its config says.
    try {
      const YAML::Node config = YAML::LoadFile((dir / "config.yaml").string());
      r.experiment = text(config, "experiment");
      r.seed = text(config, "seed");
    } catch (const YAML::Exception&) {
    }
  }
  if (locked)
    r.state = RunState::running;
  else if (r.said_state == "finished")
    r.state = RunState::finished;
  else
    r.state = RunState::stopped;
  if (!r.has_status && fs::exists(dir / "sweep-status")) {
    // A sweep cell of a build before status.yaml (and its lock): what its sweep recorded, with
    // a running cell checked against its supervisor's process on this host.
    try {
      const YAML::Node cell = YAML::LoadFile((dir / "sweep-status").string());
      r.said_state = "sweep: " + text(cell, "state");
      r.host = text(cell, "host");
      const auto pid = number(cell, "pid");
      char host[256] = {};
      ::gethostname(host, sizeof host - 1);
      if (text(cell, "state") == "done") {
        r.state = RunState::finished;
      } else if (text(cell, "state") == "running" && pid && r.host == host && ::kill(static_cast<pid_t>(*pid), 0) == 0) {
        r.state = RunState::running;
        r.pid = static_cast<long>(*pid);
      }
    } catch (const YAML::Exception&) {
    }
  }
  return r;
}

std::string run_eta_summary(const RunReport& r, std::time_t now) {
  const auto eta = r.run_eta_at(now);
  if (!eta) return "";
  return progress::format_duration(*eta) + (r.run_eta_estimate ? " (estimate)" : "");
}

int print_run_status(const fs::path& dir) {
  const RunReport r = read_run_report(dir);
  const std::time_t now = std::time(nullptr);
  std::printf("run         %s\n", dir.c_str());
  std::string what = r.experiment.empty() ? "?" : r.experiment;
  if (!r.config.empty()) what += ", config " + r.config;
  if (!r.seed.empty()) what += ", seed " + r.seed;
  std::printf("experiment  %s\n", what.c_str());
  const std::string last_write =
      r.last_write_unix > 0 ? progress::format_duration(static_cast<double>(now - r.last_write_unix)) + " ago (" +
                                  local_time(r.last_write_unix) + ")"
                            : "never";
  std::string state = run_state_name(r.state);
  if (r.state == RunState::running && r.pid)
    state += " (pid " + std::to_string(*r.pid) + (r.host.empty() ? "" : " on " + r.host) + ")";
  else if (!r.has_status && r.said_state.rfind("sweep: ", 0) == 0)
    state += " (as its sweep-status says: " + r.said_state.substr(7) + "; a run of a build before status.yaml)";
  else if (r.state == RunState::stopped && !r.has_status)
    state += "? (no status.yaml: a run of an older build, or one that ended before writing it; see its log.txt)";
  else if (r.state == RunState::stopped && r.said_state == "running")
    state += " (its process ended without finishing: killed or interrupted; rerun the same command to continue)";
  else if (r.state == RunState::stopped)
    state += " (it ended with an error; see the end of its log.txt; rerun the same command to continue)";
  std::printf("state       %s\n", state.c_str());
  std::printf("last write  %s\n", last_write.c_str());
  if (!r.has_status) return 0;

  std::string at;
  if (!r.run_unit.empty() && r.run_total > 0) {
    const double done = r.state == RunState::finished ? r.run_total : r.run_done;
    at = fmt::format("{}/{} {}s done", count(std::floor(done + 1e-9)), count(r.run_total), r.run_unit);
  }
  if (r.env_steps) at += (at.empty() ? "" : ", ") + count(*r.env_steps) + " env steps";
  if (r.state != RunState::finished && !r.phase.empty())
    at += (at.empty() ? "" : "; ") + fmt::format("phase \"{}\" at {}/{} {}", r.phase, count(r.phase_done),
                                                 count(r.phase_total), r.phase_unit);
  if (!at.empty()) std::printf("at          %s\n", at.c_str());
  if (r.last_eval_return)
    std::printf("last eval   %.1f%s\n", *r.last_eval_return,
                r.last_eval_env_steps ? (" at " + count(*r.last_eval_env_steps) + " env steps").c_str() : "");
  if (r.state == RunState::running) {
    if (r.phase_rate > 0)
      std::printf("rate        %s %s/s (this phase)\n", progress::format_rate(r.phase_rate).c_str(), r.phase_unit.c_str());
    std::string eta;
    if (const auto p = r.phase_eta_at(now)) eta = "phase " + progress::format_duration(*p);
    if (const auto run = r.run_eta_at(now))
      eta += (eta.empty() ? "" : ", ") + std::string("run ") + progress::format_duration(*run) +
             (r.run_eta_estimate ? " (an estimate until one " + r.run_unit + " has finished)" : "") +
             (r.run_unit_growth_s ? " " + progress::growth_text(r.run_unit, *r.run_unit_growth_s) : "");
    std::printf("ETA         %s; as of %s ago\n", eta.empty() ? "not known yet" : eta.c_str(),
                progress::format_duration(static_cast<double>(now - r.updated_unix)).c_str());
  } else if (r.state == RunState::finished) {
    std::printf("finished    %s (started %s)\n", r.updated_utc.c_str(), r.started_utc.c_str());
  }
  return 0;
}

}  // namespace ndrl
