#include "ndrl/sweep/spec.hpp"

#include <algorithm>
#include <set>

#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/sweep/detail.hpp"

namespace ndrl::sweep {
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

namespace detail {
namespace {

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

}  // namespace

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
  // An empty grid beside listed cells is no grid (a sweep directory's sweep.yaml writes a sweep
  // without one as `grid: {}`).
  if (spec.grid && !spec.grid.IsNull() && (!spec.grid.IsMap() || (spec.grid.size() == 0 && spec.cells.size() == 0)))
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

}  // namespace detail

using namespace detail;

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

}  // namespace ndrl::sweep
