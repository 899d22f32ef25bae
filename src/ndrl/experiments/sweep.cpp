#include "ndrl/experiments/sweep.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "ndrl/core/config.hpp"
#include "ndrl/core/csv.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/process.hpp"
#include "ndrl/experiments/registry.hpp"

namespace ndrl::experiments {
namespace fs = std::filesystem;

void SweepResources::validate() const {
  require(cpus >= 1, "resources.cpus", cpus, "must be >= 1");
  require(!mem.empty(), "resources.mem", mem, "must be a Slurm memory size, e.g. 4G");
  require(!time.empty(), "resources.time", time, "must be a Slurm time limit, e.g. 04:00:00");
  require(gpus >= 0, "resources.gpus", gpus, "must be >= 0");
  require(max_parallel >= 1, "resources.max_parallel", max_parallel, "must be >= 1");
}

void SweepAggregate::validate() const {
  require(bootstrap_resamples >= 1, "aggregate.bootstrap_resamples", bootstrap_resamples, "must be >= 1");
  require(confidence > 0 && confidence < 1, "aggregate.confidence", confidence, "must be in (0, 1)");
}

namespace {

const char* const kConfigAxis = "config";

std::string flow_text(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

// A value as a label shows it: a config file by its `label` (set by expand_sweep), anything else
// as flow YAML.
std::string value_label(const SweepSetting& s) {
  if (s.key == kConfigAxis) return s.label.empty() ? fs::path(s.value.Scalar()).stem().string() : s.label;
  return s.value.IsScalar() ? s.value.Scalar() : flow_text(s.value);
}

std::string join_labels(const std::vector<SweepSetting>& settings, bool skip_seed) {
  std::string text;
  for (const auto& s : settings) {
    if (skip_seed && s.key == "seed") continue;
    text += (text.empty() ? "" : " ") + s.key + "=" + value_label(s);
  }
  return text;
}

// Nested maps set their leaves one by one (data: {train_windows: 300} is data.train_windows=300),
// so a cell never drops the rest of a base section.
void flatten(const YAML::Node& value, const std::string& key, std::vector<SweepSetting>& out) {
  if (value.IsMap() && value.size() > 0) {
    for (const auto& item : value) flatten(item.second, key + "." + item.first.Scalar(), out);
    return;
  }
  out.push_back({key, YAML::Clone(value), ""});
}

std::vector<SweepSetting> settings_of(const YAML::Node& map) {
  std::vector<SweepSetting> out;
  if (!map || !map.IsMap()) return out;
  for (const auto& item : map) flatten(item.second, item.first.Scalar(), out);
  return out;
}

// Where a sweep's relative config paths point. A sweep file's paths are relative to the current
// directory, else to the file's own directory, and come out absolute. A sweep directory's
// sweep.yaml names its own copies (configs/<label>.yaml), relative to that directory only, and
// they stay relative to it, so the directory can move; an absolute path there (a sweep made
// before the copies were kept) is taken as it is.
enum class PathBase { sweep_file, sweep_dir };

std::string resolve_config_path(const std::string& text, const fs::path& origin, const std::string& field,
                                PathBase base) {
  const fs::path p(text);
  std::vector<fs::path> tried;
  if (p.is_absolute()) {
    tried.push_back(p);
  } else {
    if (base == PathBase::sweep_file) tried.push_back(fs::current_path() / p);
    tried.push_back(origin / p);
  }
  for (const auto& candidate : tried) {
    if (!fs::is_regular_file(candidate)) continue;
    if (base == PathBase::sweep_dir) return candidate.lexically_normal().string();
    return fs::weakly_canonical(candidate).string();
  }
  std::string where;
  for (const auto& candidate : tried) where += (where.empty() ? "" : " or ") + candidate.string();
  throw_bad_value(field, text, ("must be a config file (looked for " + where + ")").c_str());
}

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

// A config as labels, cell names and the sweep directory's copies name it: its path below the
// deepest directory holding all the sweep's configs, without the extension. Configs of one
// folder are their stems (adaptation-det); swimmer/sac.yaml and hopper/sac.yaml stay apart.
std::string config_label(const std::string& path, const fs::path& root) {
  fs::path relative = root.empty() ? fs::path(path) : fs::path(path).lexically_relative(root);
  if (relative.empty() || *relative.begin() == "..") relative = fs::path(path).filename();
  return relative.replace_extension().generic_string();
}

// A spec whose YAML nodes are its own (SweepSpec's copy shares them).
SweepSpec deep_copy(const SweepSpec& spec) {
  SweepSpec copy = spec;
  copy.overrides = YAML::Clone(spec.overrides);
  copy.grid = YAML::Clone(spec.grid);
  for (auto& cell : copy.cells) cell = YAML::Clone(cell);
  return copy;
}

// Every config path of a spec, in map_config_paths' order.
std::vector<std::string> config_paths(const SweepSpec& spec) {
  std::vector<std::string> out;
  SweepSpec copy = deep_copy(spec);
  map_config_paths(copy, [&](const std::string& path, const std::string&) {
    out.push_back(path);
    return path;
  });
  return out;
}

SweepSpec parse_sweep_text(const std::string& yaml, const std::string& source, const fs::path& origin,
                           PathBase base) {
  const Config file = Config::from_string(yaml, source);
  SweepSpec spec;
  ConfigReader::read(file.root(), "", spec);
  if (spec.name.empty()) spec.name = fs::path(source).stem().string();
  require(spec.name.find('/') == std::string::npos && spec.name != "." && spec.name != "..", "name", spec.name,
          "must be a plain name (it names the sweep directory)");
  if (spec.overrides && spec.overrides.IsMap() && spec.overrides[kConfigAxis])
    throw_bad_value("overrides.config", flow_text(spec.overrides[kConfigAxis]), "set the base config with `base:`");
  if (spec.grid && !spec.grid.IsNull() && (!spec.grid.IsMap() || spec.grid.size() == 0))
    throw_bad_value("grid", flow_text(spec.grid), "must map at least one key to a list of values (e.g. grid: {seed: [0, 1]})");
  if (spec.grid && spec.grid.IsMap())
    for (const auto& item : spec.grid) {
      const std::string field = "grid." + item.first.Scalar();
      if (!item.second.IsSequence() || item.second.size() == 0)
        throw_bad_value(field, flow_text(item.second), "must be a non-empty list of values");
      std::set<std::string> values;
      for (const auto& value : item.second)
        if (!values.insert(flow_text(value)).second)
          throw_bad_value(field, flow_text(item.second), ("must list each value once (" + flow_text(value) + " twice)").c_str());
    }
  map_config_paths(spec, [&](const std::string& path, const std::string& field) {
    return resolve_config_path(path, origin, field, base);
  });
  spec.resources.validate();
  spec.aggregate.validate();
  return spec;
}

// A config file as YAML data, without its comments and layout.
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

// A cell whose status says running under a process of this machine that is still alive.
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

// The status of a process's end: exit code, or 128 + signal.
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

// Set by the signal handlers of the launcher and of run-cell.
volatile sig_atomic_t g_stop_signal = 0;
volatile sig_atomic_t g_child_pid = 0;

extern "C" void on_stop_signal(int sig) {
  g_stop_signal = sig;
  if (g_child_pid > 0) ::kill(static_cast<pid_t>(g_child_pid), sig);
}

// Installs on_stop_signal for SIGINT, SIGTERM and SIGHUP (without SA_RESTART, so waits wake up)
// and restores the previous handlers when it goes out of scope.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    for (std::size_t i = 0; i < 3; ++i) ::sigaction(kSignals[i], &action, &previous_[i]);
  }
  ~StopSignals() {
    for (std::size_t i = 0; i < 3; ++i) ::sigaction(kSignals[i], &previous_[i], nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  static constexpr int kSignals[3] = {SIGINT, SIGTERM, SIGHUP};
  struct sigaction previous_[3] {};
};

// Starts `argv` with stdout and stderr appended to `log`; with `new_group` it leads a process
// group of its own, so that a stop reaches it and its children (and a terminal's Ctrl-C reaches
// only the launcher, which decides).
pid_t spawn(const std::vector<std::string>& argv, const fs::path& log, bool new_group) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // Everything the child needs is made before fork: only async-signal-safe calls after it.
  const std::string exec_failed = "ndrl sweep: cannot run " + argv[0] + "\n";
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(ExitCode::failure, "cannot open '" + log.string() + "': " + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fd);
    throw Error(ExitCode::failure, std::string("fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    if (new_group) ::setpgid(0, 0);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::execv(args[0], args.data());
    (void)!::write(STDERR_FILENO, exec_failed.data(), exec_failed.size());
    ::_exit(127);
  }
  if (new_group) ::setpgid(pid, pid);
  ::close(fd);
  return pid;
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

}  // namespace

fs::path default_sweep_dir(const SweepSpec& spec) { return fs::path("runs") / "sweeps" / spec.name; }

std::string SweepSetting::assignment() const { return key + "=" + flow_text(value); }

std::vector<std::string> SweepCell::assignments() const {
  std::vector<std::string> out;
  for (const auto* list : {&fixed, &varying})
    for (const auto& s : *list)
      if (s.key != kConfigAxis) out.push_back(s.assignment());
  return out;
}

std::string SweepCell::group() const {
  const std::string text = join_labels(varying, true);
  return text.empty() ? "all" : text;
}

std::string SweepCell::label() const { return join_labels(varying, false); }

std::string SweepSpec::resolved_yaml() const { return yaml_text(ConfigWriter::to_yaml(*this)); }

SweepSpec parse_sweep(const std::string& yaml, const std::string& source, const fs::path& origin) {
  return parse_sweep_text(yaml, source, origin, PathBase::sweep_file);
}

SweepSpec read_sweep_file(const fs::path& path) {
  if (!fs::is_regular_file(path)) throw BadInput("sweep file '" + path.string() + "' cannot be read");
  return parse_sweep(read_file(path), path.string(), fs::absolute(path).parent_path());
}

std::vector<SweepCell> expand_sweep(const SweepSpec& spec) {
  // Grid points, first axis slowest: like nested loops in the order the file lists the axes.
  std::vector<std::vector<SweepSetting>> points{{}};
  if (spec.grid && spec.grid.IsMap()) {
    for (const auto& axis : spec.grid) {
      std::vector<std::vector<SweepSetting>> next;
      for (const auto& point : points)
        for (const auto& value : axis.second) {
          auto extended = point;
          flatten(value, axis.first.Scalar(), extended);
          next.push_back(std::move(extended));
        }
      points = std::move(next);
    }
  }
  std::vector<std::vector<SweepSetting>> listed;
  for (const auto& cell : spec.cells) listed.push_back(settings_of(cell));
  if (listed.empty()) listed.emplace_back();

  const fs::path config_root = common_directory(config_paths(spec));
  for (auto* list : {&listed, &points})
    for (auto& settings : *list)
      for (auto& s : settings)
        if (s.key == kConfigAxis) s.label = config_label(s.value.Scalar(), config_root);

  const std::vector<SweepSetting> fixed = settings_of(spec.overrides);
  const std::size_t total = listed.size() * points.size();
  const int width = std::max(3, static_cast<int>(std::to_string(total - 1).size()));
  std::vector<SweepCell> cells;
  for (std::size_t l = 0; l < listed.size(); ++l) {
    for (const auto& point : points) {
      for (const auto& a : listed[l])
        for (const auto& b : point)
          if (a.key == b.key || b.key.rfind(a.key + ".", 0) == 0 || a.key.rfind(b.key + ".", 0) == 0)
            throw BadInput("sweep: cells[" + std::to_string(l) + "] sets '" + a.key + "' and the grid sets '" + b.key +
                           "'; set it in one of them");
      SweepCell cell;
      cell.index = static_cast<int>(cells.size());
      cell.fixed = fixed;
      cell.varying = listed[l];
      cell.varying.insert(cell.varying.end(), point.begin(), point.end());
      cell.config = spec.base;
      for (const auto& s : cell.varying)
        if (s.key == kConfigAxis) cell.config = s.value.Scalar();
      if (cell.config.empty())
        throw BadInput("sweep: cell " + std::to_string(cell.index) + " has no config (set `base:` or a `config` axis)");
      std::string index = std::to_string(cell.index);
      index.insert(0, static_cast<std::size_t>(std::max(0, width - static_cast<int>(index.size()))), '0');
      std::string slug;
      for (char c : cell.label()) {
        if (c == ' ') slug += '_';
        else if (c == '=') slug += '-';
        else slug += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
      }
      if (slug.size() > 80) slug.resize(80);
      cell.name = slug.empty() ? index : index + "-" + slug;
      cells.push_back(std::move(cell));
    }
  }
  return cells;
}

namespace {

// The first entry of `dir` that no sweep writes, or "" (none, or no directory): a sweep begins
// only in an empty directory or one holding parts of a sweep (another launcher's, a prepared
// cells/ folder).
std::string foreign_entry(const fs::path& dir) {
  static const std::set<std::string> own{"cells", "configs", "slurm", "figures", "sweep.yaml", "sweep.csv",
                                          "summary.csv", "curves.csv"};
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!own.count(name) && name.find(".tmp-") == std::string::npos) return name;
  }
  return "";
}

}  // namespace

void check_sweep_cells(const std::vector<SweepCell>& cells) {
  std::map<std::vector<std::string>, int> seen;  // config and overrides -> first cell
  for (const auto& cell : cells) {
    std::vector<std::string> run = cell.assignments();
    run.push_back(cell.config.string());
    const auto [it, fresh] = seen.emplace(run, cell.index);
    if (!fresh)
      throw BadInput("sweep cells " + std::to_string(it->second) + " and " + std::to_string(cell.index) +
                     " are the same run (" + cell.label() + "); list each cell once");
    try {
      Config config = Config::from_file(cell.config.string());
      config.apply_overrides(cell.assignments());
      prepare_experiment(config, "unused");
    } catch (const BadInput& e) {
      throw BadInput("sweep cell " + std::to_string(cell.index) + " (" + cell.label() + "): " + e.what());
    }
  }
}

const char* state_name(CellState state) {
  switch (state) {
    case CellState::pending: return "pending";
    case CellState::running: return "running";
    case CellState::done: return "done";
    case CellState::failed: return "failed";
    case CellState::interrupted: return "interrupted";
  }
  return "?";
}

std::string CellStatus::to_yaml() const {
  YAML::Node node(YAML::NodeType::Map);
  node["state"] = state_name(state);
  node["exit_code"] = exit_code;
  node["signal"] = signal;
  node["host"] = host;
  node["pid"] = pid;
  node["attempt"] = attempt;
  node["started_unix"] = format_double(started_unix);
  node["finished_unix"] = format_double(finished_unix);
  node["slurm_job"] = slurm_job;
  return yaml_text(node);
}

CellStatus CellStatus::from_yaml(const std::string& text, const std::string& source) {
  CellStatus s;
  try {
    const YAML::Node node = YAML::Load(text);
    const std::string state = node["state"].as<std::string>();
    bool known = false;
    for (auto candidate : {CellState::pending, CellState::running, CellState::done, CellState::failed,
                           CellState::interrupted})
      if (state == state_name(candidate)) {
        s.state = candidate;
        known = true;
      }
    if (!known) throw BadInput("cell status '" + source + "': unknown state '" + state + "'");
    s.exit_code = node["exit_code"].as<int>();
    s.signal = node["signal"].as<int>();
    s.host = node["host"].as<std::string>();
    s.pid = node["pid"].as<long>();
    s.attempt = node["attempt"].as<int>();
    s.started_unix = node["started_unix"].as<double>();
    s.finished_unix = node["finished_unix"].as<double>();
    s.slurm_job = node["slurm_job"].as<std::string>();
  } catch (const YAML::Exception& e) {
    throw BadInput("cell status '" + source + "' is malformed: " + e.what());
  }
  return s;
}

fs::path cell_status_path(const fs::path& cell_dir) { return cell_dir / "sweep-status"; }

CellStatus read_cell_status(const fs::path& cell_dir) {
  const fs::path path = cell_status_path(cell_dir);
  if (!fs::exists(path)) return {};
  return CellStatus::from_yaml(read_file(path), path.string());
}

void write_cell_status(const fs::path& cell_dir, const CellStatus& status) {
  write_file_atomic(cell_status_path(cell_dir), status.to_yaml());
}

// A cell's config as sweep.yaml names it: relative to the sweep directory when it is inside.
std::string Sweep::index_config(const SweepCell& cell) const {
  const fs::path relative = cell.config.lexically_relative(dir);
  if (relative.empty() || *relative.begin() == "..") return cell.config.string();
  return relative.string();
}

void Sweep::write_index() const {
  std::string csv = "cell,dir,config,overrides,status,exit_code,attempt,elapsed_s\n";
  for (const auto& cell : cells) {
    const CellStatus s = read_cell_status(cell_dir(cell));
    csv += std::to_string(cell.index) + "," + csv_field("cells/" + cell.name) + "," + csv_field(index_config(cell)) +
           "," + csv_field(cell.label()) + "," + state_name(s.state) + "," + std::to_string(s.exit_code) + "," +
           std::to_string(s.attempt) + "," + format_double(std::round(elapsed_s(s) * 10) / 10) + "\n";
  }
  write_file_atomic(dir / "sweep.csv", csv);
}

bool is_sweep_dir(const fs::path& dir) { return fs::is_regular_file(dir / "sweep.yaml"); }

std::vector<int> parse_cell_selection(const std::string& text, int n_cells) {
  std::vector<int> cells;
  if (text.empty()) {
    for (int i = 0; i < n_cells; ++i) cells.push_back(i);
    return cells;
  }
  const std::string allowed = "must be cell indices in [0, " + std::to_string(n_cells - 1) +
                              "] as ascending ranges and singles, e.g. 4-7 or 0,2,5-6";
  const auto bad = [&] { throw_bad_value("--cells", text, allowed.c_str()); };
  const auto number = [&](const std::string& part) {
    if (part.empty() || part.size() > 9 || part.find_first_not_of("0123456789") != std::string::npos) bad();
    const int value = std::stoi(part);
    if (value >= n_cells) bad();
    return value;
  };
  std::stringstream parts(text);
  for (std::string part; std::getline(parts, part, ',');) {
    const auto dash = part.find('-');
    const int first = number(part.substr(0, dash));
    const int last = dash == std::string::npos ? first : number(part.substr(dash + 1));
    if (last < first || (!cells.empty() && first <= cells.back())) bad();
    for (int i = first; i <= last; ++i) cells.push_back(i);
  }
  if (cells.empty() || text.back() == ',') bad();
  return cells;
}

Sweep open_sweep(const SweepSpec& spec, const std::string& out, bool create) {
  Sweep sweep;
  sweep.dir = out.empty() ? default_sweep_dir(spec) : fs::path(out);
  check_sweep_cells(expand_sweep(spec));  // from the sweep file's configs, before anything is written

  // The directory keeps a copy of each config as configs/<label>.yaml and its sweep.yaml names
  // those copies: it does not depend on where the sweep file's configs are, and a config edited
  // after the sweep began cannot change the cells still to run.
  std::map<std::string, std::string> copies;  // configs/<label>.yaml -> the config it copies
  SweepSpec stored = deep_copy(spec);
  const fs::path config_root = common_directory(config_paths(spec));
  map_config_paths(stored, [&](const std::string& path, const std::string& field) {
    const std::string name = "configs/" + config_label(path, config_root) + ".yaml";
    const auto [it, fresh] = copies.emplace(name, path);
    if (!fresh && it->second != path)
      throw_bad_value(field, path, ("must not differ from " + it->second + " only in its extension").c_str());
    return name;
  });
  const std::string resolved = stored.resolved_yaml();
  const fs::path file = sweep.dir / "sweep.yaml";
  bool write_copies = true;
  bool upgrade = false;
  if (fs::exists(file)) {
    const std::string existing = read_file(file);
    if (existing == resolved) {
      write_copies = false;
      for (const auto& [name, source] : copies) {
        const fs::path copy = sweep.dir / name;
        if (!fs::is_regular_file(copy))
          throw BadInput("sweep directory '" + sweep.dir.string() + "' lacks " + copy.string() +
                         ", its copy of " + source + "; restore it, or use another --out");
        const std::string kept = config_content(copy), now = config_content(source);
        if (kept != now)
          throw BadInput("config " + source + " has changed since the sweep in '" + sweep.dir.string() +
                         "' began (" + first_line_difference(kept, now) + " against its copy " + copy.string() +
                         "); restore it, or use another --out");
      }
    } else if (existing == spec.resolved_yaml()) {
      upgrade = true;  // made before sweep directories kept their configs: it names the files themselves
    } else {
      throw BadInput("sweep directory '" + sweep.dir.string() + "' holds another sweep (" +
                     first_line_difference(existing, resolved) + "); use another --out or remove it");
    }
  } else if (fs::exists(sweep.dir) && !fs::is_directory(sweep.dir)) {
    throw BadInput("sweep directory '" + sweep.dir.string() + "' exists and is not a directory");
  } else if (fs::exists(sweep.dir / "config.yaml")) {
    throw BadInput("sweep directory '" + sweep.dir.string() + "' is a run directory (it holds config.yaml); use another --out");
  } else if (const std::string stranger = foreign_entry(sweep.dir); !stranger.empty()) {
    throw BadInput("sweep directory '" + sweep.dir.string() + "' holds no sweep (no sweep.yaml) but holds '" + stranger +
                   "'; use another --out");
  }
  if (create) {
    require_writable_dir("--out", sweep.dir);
    fs::create_directories(sweep.dir / "cells");
    if (write_copies) {
      // The copies first: sweep.yaml, which makes the directory a sweep, comes last.
      for (const auto& [name, source] : copies) {
        fs::create_directories((sweep.dir / name).parent_path());
        write_file_atomic(sweep.dir / name, read_file(source));
      }
      write_file_atomic(file, resolved);
      if (upgrade)
        std::printf("sweep %s: %s now names its own copies of the configs (configs/), not %s\n", spec.name.c_str(),
                    file.c_str(), copies.begin()->second.c_str());
    }
  }
  if (create || !write_copies) {
    sweep.spec = stored;
    map_config_paths(sweep.spec,
                     [&](const std::string& name, const std::string&) { return (sweep.dir / name).string(); });
  } else {
    sweep.spec = spec;  // a dry run of a sweep not begun yet: the configs it would copy
  }
  sweep.cells = expand_sweep(sweep.spec);
  if (create) sweep.write_index();
  return sweep;
}

Sweep load_sweep(const fs::path& dir) {
  if (!is_sweep_dir(dir)) throw BadInput("'" + dir.string() + "' is not a sweep directory (no sweep.yaml)");
  Sweep sweep;
  sweep.dir = dir;
  sweep.spec = parse_sweep_text(read_file(dir / "sweep.yaml"), (dir / "sweep.yaml").string(), dir, PathBase::sweep_dir);
  sweep.cells = expand_sweep(sweep.spec);
  return sweep;
}

int run_sweep_cell(const Sweep& sweep, int index, int threads, const std::string& log_level) {
  if (index < 0 || index >= static_cast<int>(sweep.cells.size()))
    throw_bad_value("cell", std::to_string(index),
                    ("must be a cell index in [0, " + std::to_string(sweep.cells.size() - 1) + "]").c_str());
  const SweepCell& cell = sweep.cells[static_cast<std::size_t>(index)];
  const fs::path dir = sweep.cell_dir(cell);
  fs::create_directories(dir);
  // One run per cell at a time, whichever launcher (two local sweeps, a Slurm task next to a
  // local sweep) asks: an exclusive lock on <cell>/run.lock, held until this process and the
  // ndrl run it starts (which inherits the descriptor) have both ended, so it is never left
  // behind by a crash. A cell whose lock is held is skipped with kCellBusyExit.
  const fs::path lock_path = dir / "run.lock";
  const int lock_fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT, 0644);
  if (lock_fd < 0) throw Error(ExitCode::failure, "cannot open '" + lock_path.string() + "': " + std::strerror(errno));
  if (::flock(lock_fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(lock_fd);
    if (err != EWOULDBLOCK)
      throw Error(ExitCode::failure, "cannot lock '" + lock_path.string() + "': " + std::strerror(err));
    std::printf("cell %d (%s) is being run by another process (%s is locked); skipped\n", index, cell.name.c_str(),
                lock_path.c_str());
    return kCellBusyExit;
  }
  const CellStatus previous = read_cell_status(dir);
  if (previous.state == CellState::done) {
    std::printf("cell %d (%s) is already done\n", index, cell.name.c_str());
    return 0;
  }
  CellStatus status;
  status.state = CellState::running;
  status.host = hostname();
  status.pid = ::getpid();
  status.attempt = previous.attempt + 1;
  status.started_unix = now_unix();
  if (const char* job = std::getenv("SLURM_ARRAY_JOB_ID")) {
    const char* task = std::getenv("SLURM_ARRAY_TASK_ID");
    status.slurm_job = std::string(job) + "_" + (task ? task : "?");
  } else if (const char* job_id = std::getenv("SLURM_JOB_ID")) {
    status.slurm_job = job_id;
  }
  write_cell_status(dir, status);

  std::vector<std::string> argv{ndrl_executable().string(), "--threads", std::to_string(threads), "--log-level",
                                log_level, "run", cell.config.string(), "--out", dir.string()};
  for (const auto& a : cell.assignments()) argv.push_back(a);
  std::string command;
  for (const auto& a : argv) command += (command.empty() ? "" : " ") + shell_quote(a);
  const fs::path log = dir / "stdout.log";
  append_line(log, "==== " + local_time_text() + " attempt " + std::to_string(status.attempt) + " on " + status.host +
                       ": " + command);
  std::printf("cell %d (%s): %s\n", index, cell.name.c_str(), command.c_str());
  std::fflush(stdout);

  int wait_status = 0;
  {
    StopSignals stop;
    const pid_t child = spawn(argv, log, false);
    g_child_pid = child;
    while (::waitpid(child, &wait_status, 0) < 0 && errno == EINTR) {
    }
    g_child_pid = 0;
    record_end(status, wait_status);
    if (status.exit_code == 0) status.state = CellState::done;
    else status.state = g_stop_signal != 0 ? CellState::interrupted : CellState::failed;
    if (status.state == CellState::interrupted) status.signal = g_stop_signal;
  }
  append_line(log, "==== " + local_time_text() + " " + state_name(status.state) + ": " + end_text(status) + " after " +
                       format_duration(elapsed_s(status)));
  write_cell_status(dir, status);
  std::printf("cell %d (%s) %s: %s\n", index, cell.name.c_str(), state_name(status.state), end_text(status).c_str());
  if (status.state == CellState::done) return 0;
  return status.state == CellState::interrupted ? 128 + status.signal : 1;
}

int run_sweep_local(const Sweep& sweep, const LocalOptions& options) {
  const int cores = available_cores();
  const int jobs = options.jobs > 0 ? options.jobs : std::max(1, cores / sweep.spec.resources.cpus);
  // A cell gets the CPUs its sweep file asks for (as a Slurm task does), never more than its share
  // of the machine: on 2 shared cores a hopper SAC epoch ran 19x slower with 2 threads than with 1.
  const int threads = std::max(1, std::min(sweep.spec.resources.cpus, cores / jobs));
  const std::vector<int> selected = parse_cell_selection(options.cells, static_cast<int>(sweep.cells.size()));
  std::vector<int> todo;
  int done = 0;
  for (int index : selected) {
    const SweepCell& cell = sweep.cells[static_cast<std::size_t>(index)];
    const CellStatus s = read_cell_status(sweep.cell_dir(cell));
    if (s.state == CellState::done) {
      ++done;
    } else if (running_here(s)) {
      std::printf("cell %d (%s) is being run by process %ld; skipped\n", cell.index, cell.name.c_str(), s.pid);
    } else {
      todo.push_back(cell.index);
    }
  }
  const int total = static_cast<int>(selected.size());
  const std::string of_all = total < static_cast<int>(sweep.cells.size())
                                 ? " (--cells " + options.cells + " of " + std::to_string(sweep.cells.size()) + ")"
                                 : "";
  std::printf("sweep %s: %d cells%s (%d done, %zu to run), %d at a time with %d LibTorch threads each; %s\n",
              sweep.spec.name.c_str(), total, of_all.c_str(), done, todo.size(), jobs, threads,
              (sweep.dir / "cells").c_str());
  if (options.dry_run) {
    for (int index : selected) {
      const SweepCell& cell = sweep.cells[static_cast<std::size_t>(index)];
      const CellStatus s = read_cell_status(sweep.cell_dir(cell));
      std::string args;
      for (const auto& a : cell.assignments()) args += " " + a;
      std::printf("  %-40s %-11s ndrl run %s%s\n", cell.name.c_str(), state_name(s.state), cell.config.c_str(),
                  args.c_str());
    }
    std::printf("dry run: nothing started\n");
    return 0;
  }

  const std::string exe = ndrl_executable().string();
  // As given, not made absolute (the cells share this working directory): a sweep launched with
  // a relative --out logs relative paths, and its directory holds no trace of where it was made.
  const std::string sweep_dir = sweep.dir.string();
  std::map<pid_t, int> running;  // supervisor pid -> cell index
  std::vector<int> failed;
  std::size_t next = 0;
  double finished_time = 0;
  int finished_here = 0;
  const auto started = std::chrono::steady_clock::now();
  auto progress = [&](const SweepCell& cell, const std::string& what) {
    const std::size_t left = todo.size() - next + running.size();
    std::string eta;
    if (finished_here > 0 && left > 0)
      eta = ", ETA " + format_duration(finished_time / finished_here * std::ceil(static_cast<double>(left) / jobs));
    std::printf("[%d/%d done, %zu running, %zu failed] cell %d (%s) %s%s\n", done, total, running.size(), failed.size(),
                cell.index, cell.name.c_str(), what.c_str(), eta.c_str());
    std::fflush(stdout);
  };

  StopSignals stop;
  bool stopping = false;
  while (true) {
    while (!g_stop_signal && static_cast<int>(running.size()) < jobs && next < todo.size()) {
      const SweepCell& cell = sweep.cells[static_cast<std::size_t>(todo[next++])];
      const fs::path dir = sweep.cell_dir(cell);
      // Another launcher may have taken or finished this cell since the list was made.
      const CellStatus now = read_cell_status(dir);
      if (now.state == CellState::done) {
        ++done;
        progress(cell, "done by another process; skipped");
        continue;
      }
      if (running_here(now)) {
        progress(cell, "is being run by process " + std::to_string(now.pid) + "; skipped");
        continue;
      }
      fs::create_directories(dir);
      const pid_t pid = spawn({exe, "--threads", std::to_string(threads), "--log-level", options.log_level, "sweep",
                               "run-cell", sweep_dir, std::to_string(cell.index)},
                              dir / "stdout.log", true);
      running[pid] = cell.index;
      progress(cell, "started");
    }
    if (running.empty()) break;
    if (g_stop_signal && !stopping) {
      stopping = true;
      std::printf("signal %d: stopping %zu running cells (a rerun resumes them)\n", static_cast<int>(g_stop_signal),
                  running.size());
      std::fflush(stdout);
      for (const auto& [pid, index] : running) ::kill(-pid, SIGTERM);
    }
    int wait_status = 0;
    const pid_t pid = ::waitpid(-1, &wait_status, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const SweepCell& cell = sweep.cells[static_cast<std::size_t>(it->second)];
    running.erase(it);
    const fs::path dir = sweep.cell_dir(cell);
    if (WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == kCellBusyExit) {
      // Its lock was held: another process runs it and records its end.
      progress(cell, "is being run by another process; skipped");
      continue;
    }
    CellStatus s = read_cell_status(dir);
    if (s.state == CellState::running || s.state == CellState::pending) {
      // The supervisor itself died before it could record the end.
      record_end(s, wait_status);
      s.state = stopping ? CellState::interrupted : CellState::failed;
      write_cell_status(dir, s);
    }
    if (s.state == CellState::done) {
      ++done;
      ++finished_here;
      finished_time += elapsed_s(s);
      progress(cell, "done in " + format_duration(elapsed_s(s)));
    } else if (s.state == CellState::failed) {
      failed.push_back(cell.index);
      ++finished_here;
      finished_time += elapsed_s(s);
      progress(cell, "failed (" + end_text(s) + "), see " + (dir / "stdout.log").string());
    } else {
      progress(cell, std::string(state_name(s.state)));
    }
    sweep.write_index();
  }
  sweep.write_index();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf("sweep %s: %d/%d cells done in %s", sweep.spec.name.c_str(), done, total, format_duration(wall).c_str());
  if (!failed.empty()) {
    std::printf("; %zu failed:", failed.size());
    for (int index : failed) std::printf(" %s", sweep.cells[static_cast<std::size_t>(index)].name.c_str());
  }
  std::printf("; index %s\n", (sweep.dir / "sweep.csv").c_str());
  std::fflush(stdout);
  if (g_stop_signal) return 128 + g_stop_signal;
  return failed.empty() ? 0 : 1;
}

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

namespace {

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

}  // namespace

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
  log += job_id + "," + format_double(std::round(now_unix())) + "," + std::to_string(todo.size()) + "\n";
  write_file_atomic(history, log);
  std::printf("submitted Slurm job %s: %zu array tasks, at most %d at once; `ndrl sweep status %s` follows it\n",
              job_id.c_str(), todo.size(), sweep.spec.resources.max_parallel, sweep.dir.c_str());
  return 0;
}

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
  std::printf("%-5s %-40s %-11s %5s %7s %9s  %s\n", "cell", "dir", "state", "exit", "attempt", "elapsed", "note");
  for (const auto& cell : sweep.cells) {
    const CellStatus s = read_cell_status(sweep.cell_dir(cell));
    ++counts[s.state];
    std::string note;
    std::string elapsed = s.finished_unix > 0 ? format_duration(elapsed_s(s)) : "-";
    const bool gone =
        s.state == CellState::running && s.slurm_job.empty() && !running_here(s) && s.host == hostname();
    if (const auto it = slurm_state.find(cell.index); it != slurm_state.end()) note = "slurm " + it->second;
    else if (gone) note = "its process is gone (interrupted; a rerun resumes it)";
    if (s.state == CellState::running && !gone) {
      if (s.started_unix > 0) elapsed = format_duration(now_unix() - s.started_unix);  // so far
      const std::string last = last_log_message(sweep.cell_dir(cell));
      if (!last.empty()) note += (note.empty() ? "" : "; ") + last;
    }
    std::printf("%-5d %-40s %-11s %5d %7d %9s  %s\n", cell.index, cell.name.c_str(), state_name(s.state), s.exit_code,
                s.attempt, elapsed.c_str(), note.c_str());
  }
  std::printf("%zu cells:", sweep.cells.size());
  for (auto state : {CellState::done, CellState::running, CellState::failed, CellState::interrupted, CellState::pending})
    std::printf(" %d %s", counts[state], state_name(state));
  std::printf("\n");
  sweep.write_index();
  return 0;
}

}  // namespace ndrl::experiments
