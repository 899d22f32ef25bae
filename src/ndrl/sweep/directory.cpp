#include "ndrl/sweep/directory.hpp"

#include <map>
#include <set>

#include "ndrl/core/config.hpp"
#include "ndrl/core/csv.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/sweep/detail.hpp"

namespace ndrl::sweep {
namespace fs = std::filesystem;
using namespace detail;

fs::path default_sweep_dir(const SweepSpec& spec) { return fs::path("runs") / "sweeps" / spec.name; }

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

void check_sweep_cells(const std::vector<SweepCell>& cells, const ConfigCheck& check) {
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
      check(config);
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
    csv += csv_row(cell.index, "cells/" + cell.name, index_config(cell), cell.label(), state_name(s.state), s.exit_code,
                   s.attempt, std::round(elapsed_s(s) * 10) / 10);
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

Sweep open_sweep(const SweepSpec& spec, const std::string& out, bool create, const ConfigCheck& check) {
  Sweep sweep;
  sweep.dir = out.empty() ? default_sweep_dir(spec) : fs::path(out);
  check_sweep_cells(expand_sweep(spec), check);  // from the sweep file's configs, before anything is written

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

}  // namespace ndrl::sweep
