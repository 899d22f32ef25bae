#include "ndrl/sweep/detail.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <thread>

#include "ndrl/core/config.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/process.hpp"
#include "ndrl/core/progress.hpp"

namespace ndrl::sweep::detail {
namespace fs = std::filesystem;

std::string flow_text(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

fs::path common_directory(const std::vector<std::string>& paths) {
  fs::path root;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const fs::path dir = fs::path(paths[i]).parent_path();
    if (i == 0) {
      root = dir;
      continue;
    }
    fs::path common;
    for (auto a = root.begin(), b = dir.begin(); a != root.end() && b != dir.end() && *a == *b; ++a, ++b) common /= *a;
    root = common;
  }
  return root;
}

std::string config_label(const std::string& path, const fs::path& root) {
  fs::path relative = root.empty() ? fs::path(path) : fs::path(path).lexically_relative(root);
  if (relative.empty() || *relative.begin() == "..") relative = fs::path(path).filename();
  return relative.replace_extension().generic_string();
}

SweepSpec deep_copy(const SweepSpec& spec) {
  SweepSpec copy = spec;
  copy.overrides = YAML::Clone(spec.overrides);
  copy.grid = YAML::Clone(spec.grid);
  for (auto& cell : copy.cells) cell = YAML::Clone(cell);
  return copy;
}

std::vector<std::string> config_paths(const SweepSpec& spec) {
  std::vector<std::string> out;
  SweepSpec copy = deep_copy(spec);
  map_config_paths(copy, [&](const std::string& path, const std::string&) {
    out.push_back(path);
    return path;
  });
  return out;
}

std::string config_content(const fs::path& path) { return yaml_text(load_yaml_file(path)); }

std::string hostname() {
  char buffer[256] = {};
  if (::gethostname(buffer, sizeof buffer - 1) != 0) return "unknown";
  return buffer;
}

double now_unix() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

int available_cores() {
  cpu_set_t set;
  if (::sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

fs::path ndrl_executable() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error(ExitCode::failure, "cannot find the ndrl executable (/proc/self/exe): " + ec.message());
  return exe;
}

std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string format_duration(double seconds) {
  char buffer[32];
  if (seconds < 120) std::snprintf(buffer, sizeof buffer, "%.0f s", seconds);
  else if (seconds < 7200) std::snprintf(buffer, sizeof buffer, "%.1f min", seconds / 60);
  else std::snprintf(buffer, sizeof buffer, "%.1f h", seconds / 3600);
  return buffer;
}

bool on_path(const std::string& program) { return !find_program(program).empty(); }

bool running_here(const CellStatus& status) {
  if (status.state != CellState::running || status.host != hostname() || status.pid <= 0) return false;
  if (::kill(static_cast<pid_t>(status.pid), 0) != 0) return false;
  std::string cmdline;
  try {
    cmdline = read_file("/proc/" + std::to_string(status.pid) + "/cmdline");
  } catch (const BadInput&) {
    return false;
  }
  return cmdline.find("run-cell") != std::string::npos;
}

double elapsed_s(const CellStatus& s) {
  return s.finished_unix > 0 && s.started_unix > 0 ? s.finished_unix - s.started_unix : 0.0;
}

void record_end(CellStatus& status, int wait_status) {
  if (WIFSIGNALED(wait_status)) {
    status.signal = WTERMSIG(wait_status);
    status.exit_code = 128 + status.signal;
  } else {
    status.signal = 0;
    status.exit_code = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : 1;
  }
  status.finished_unix = now_unix();
}

std::string end_text(const CellStatus& s) {
  if (s.signal != 0) return std::string("killed by signal ") + std::to_string(s.signal) + " (" + strsignal(s.signal) + ")";
  return "exit status " + std::to_string(s.exit_code);
}

void append_line(const fs::path& log, const std::string& line) {
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return;
  const std::string text = line + "\n";
  (void)!::write(fd, text.data(), text.size());
  ::close(fd);
}

std::string local_time_text() {
  const std::time_t t = std::time(nullptr);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S", std::localtime(&t));
  return buffer;
}

std::string trim(std::string text) {
  const auto b = text.find_first_not_of(" \t\r\n");
  const auto e = text.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? "" : text.substr(b, e - b + 1);
}

std::string recorded_job_id(const Sweep& sweep) {
  const fs::path file = sweep.dir / "slurm" / "job_id";
  return fs::exists(file) ? trim(read_file(file)) : "";
}

bool slurm_job_queued(const std::string& job_id) {
  if (job_id.empty() || !on_path("squeue")) return false;
  const ProcessResult queued = run_process({"squeue", "-h", "-j", job_id, "-o", "%i"}, true);
  return queued.exit_code == 0 && !trim(queued.output).empty();
}

void SweepWork::running(int cell, double fraction) {
  share_[cell] = std::clamp(fraction, 0.0, 0.99);
  head_start_.emplace(cell, share_[cell]);
}

void SweepWork::finished(int cell) {
  const auto it = head_start_.find(cell);
  finished_work_ += 1.0 - (it == head_start_.end() ? 0.0 : it->second);
  share_.erase(cell);
}

double SweepWork::total() const {
  double ahead = 0.0;
  for (const auto& [cell, start] : head_start_) ahead += start;
  return cells_ - ahead;
}

double SweepWork::done() const {
  double work = finished_work_;
  for (const auto& [cell, fraction] : share_) work += fraction - head_start_.at(cell);
  return work;
}

double RemainingWork::wall_s(int at_once) const {
  return std::max(longest_s, seconds / std::max(1, at_once));
}

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// A group's epoch costs from its unfinished cells' timed epochs (see CellCost).
struct EpochCosts {
  std::vector<double> first, later;
  std::vector<progress::UnitPoint> points;  // the later epochs by index, for their trend
  int epochs = 0;                           // the runs' length, as the cells that know it say

  void add(const CellCost& c) {
    for (std::size_t i = 0; i < c.epoch_s.size(); ++i) {
      (i == 0 ? first : later).push_back(c.epoch_s[i]);
      if (i > 0) points.push_back({static_cast<double>(i), c.epoch_s[i], 1.0});
    }
    epochs = std::max(epochs, c.epochs);
  }
  bool known() const { return epochs > 0 && (!first.empty() || !later.empty()); }
  // The seconds of epochs `from` .. epochs-1.
  double seconds_from(int from) const {
    const double first_s = first.empty() ? median(later) : median(first);
    const double later_s = later.empty() ? first_s : median(later);
    const progress::UnitTrend trend = progress::unit_trend(points);
    const int later_from = std::max(1, from);  // the first later epoch still to run
    const double later_total = trend.growing ? progress::trend_seconds_left(trend, later_from, 0.0, epochs)
                                             : later_s * std::max(0, epochs - later_from);
    return (from <= 0 ? first_s : 0.0) + later_total;
  }
};

}  // namespace

RemainingWork estimate_remaining(const std::vector<CellCost>& cells) {
  std::map<std::string, std::pair<double, int>> cost;  // group -> (sum, count) over done cells
  std::map<std::string, EpochCosts> epochs;            // group -> its unfinished cells' epochs
  for (const auto& c : cells)
    if (c.state == CellState::done && c.cost_s) {
      auto& [sum, n] = cost[c.group];
      sum += *c.cost_s;
      ++n;
    } else if (c.state != CellState::done) {
      epochs[c.group].add(c);
    }
  RemainingWork left;
  for (const auto& c : cells) {
    if (c.state == CellState::done) continue;
    std::optional<double> seconds;
    if (c.state == CellState::running && c.eta_s) {
      seconds = std::max(0.0, *c.eta_s);
    } else if (const auto it = cost.find(c.group); it != cost.end()) {
      seconds = it->second.first / it->second.second * (1.0 - std::clamp(c.fraction_done, 0.0, 1.0));
    } else if (const EpochCosts& e = epochs[c.group]; e.known()) {
      seconds = e.seconds_from(static_cast<int>(c.epoch_s.size()));
      ++left.from_epochs;
    }
    if (seconds) {
      left.seconds += *seconds;
      left.longest_s = std::max(left.longest_s, *seconds);
      ++left.cells;
    } else {
      ++left.unmeasured[c.group];
    }
  }
  return left;
}

}  // namespace ndrl::sweep::detail
