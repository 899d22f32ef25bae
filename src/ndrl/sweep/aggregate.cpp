#include "ndrl/sweep/aggregate.hpp"

#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>

#include "ndrl/core/config.hpp"
#include "ndrl/core/csv.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/rng.hpp"
#include "ndrl/core/stats.hpp"

namespace ndrl::sweep {
namespace fs = std::filesystem;

namespace {

double number(const TextCsv& csv, std::size_t row, std::size_t column) {
  const std::string& text = csv.rows[row][column];
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0')
    throw BadInput(csv.source.string() + ":" + std::to_string(csv.line_numbers[row]) + ": column '" +
                   csv.header[column] + "' = '" + text + "' is not a number");
  return value;
}

// cartpole-transition: per model, state dimension and time index the W1 and energy distances
// (scalars `w1/<model>/<dim>/t=<t_index>`), and the same against the time fraction (curves
// `w1/<model>/<dim>`).
void extract_transition(const fs::path& dir, CellMetrics& out) {
  const TextCsv csv = read_text_csv(dir / "distribution_match.csv");
  const auto model = csv.column("model"), label = csv.column("label"), t_index = csv.column("t_index"),
             fraction = csv.column("time_fraction");
  for (const char* distance : {"w1", "energy"}) {
    const auto value = csv.column(distance);
    for (std::size_t r = 0; r < csv.rows.size(); ++r) {
      const std::string curve = std::string(distance) + "/" + csv.rows[r][model] + "/" + csv.rows[r][label];
      out.scalars.emplace_back(curve + "/t=" + csv.rows[r][t_index], number(csv, r, value));
      out.curves.push_back({curve, number(csv, r, fraction), number(csv, r, value)});
    }
  }
}

// cartpole-policy-in-model: each policy's mean real-env return (`return/<policy>`).
void extract_policy_in_model(const fs::path& dir, CellMetrics& out) {
  const TextCsv csv = read_text_csv(dir / "summary.csv");
  const auto policy = csv.column("policy"), mean_return = csv.column("mean_return");
  for (std::size_t r = 0; r < csv.rows.size(); ++r)
    out.scalars.emplace_back("return/" + csv.rows[r][policy], number(csv, r, mean_return));
}

// cartpole-adaptation: each policy's mean return per target pole length (scalars
// `return/<policy>/L=<length>`, curves `return/<policy>` against the length).
void extract_adaptation(const fs::path& dir, CellMetrics& out) {
  const TextCsv csv = read_text_csv(dir / "adaptation.csv");
  const auto policy = csv.column("policy"), length = csv.column("pole_length"), mean_return = csv.column("mean_return");
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const std::string curve = "return/" + csv.rows[r][policy];
    out.scalars.emplace_back(curve + "/L=" + csv.rows[r][length], number(csv, r, mean_return));
    out.curves.push_back({curve, number(csv, r, length), number(csv, r, mean_return)});
  }
}

// eval.csv (design §6: env_steps,episode,return,length,seed), written by the planning
// experiments: the learning curve `return` (mean episode return per evaluation step) and
// `final_return` (its last point).
void extract_eval(const fs::path& dir, CellMetrics& out) {
  const TextCsv csv = read_text_csv(dir / "eval.csv");
  const auto steps = csv.column("env_steps"), ret = csv.column("return");
  std::map<double, std::vector<double>> by_step;
  for (std::size_t r = 0; r < csv.rows.size(); ++r) by_step[number(csv, r, steps)].push_back(number(csv, r, ret));
  for (const auto& [x, returns] : by_step) out.curves.push_back({"return", x, stats::mean(returns)});
  if (!by_step.empty()) out.scalars.emplace_back("final_return", stats::mean(by_step.rbegin()->second));
}

struct Extractor {
  const char* experiment;
  void (*extract)(const fs::path&, CellMetrics&);
};

// One row per experiment; a new experiment joins with one function and one row.
const Extractor kExtractors[] = {
    {"cartpole-transition", extract_transition},
    {"cartpole-policy-in-model", extract_policy_in_model},
    {"cartpole-adaptation", extract_adaptation},
};

// Index of `name` in `names`, appending it when new: first-seen order.
std::size_t index_of(std::vector<std::string>& names, const std::string& name) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  names.push_back(name);
  return names.size() - 1;
}

}  // namespace

CellMetrics extract_cell_metrics(const fs::path& run_dir) {
  const fs::path config = run_dir / "config.yaml";
  if (!fs::exists(config)) throw BadInput("'" + run_dir.string() + "' is not a run directory (no config.yaml)");
  const YAML::Node root = load_yaml_file(config);
  const std::string experiment = root["experiment"] ? root["experiment"].Scalar() : "fit-model";
  CellMetrics out;
  for (const auto& e : kExtractors)
    if (experiment == e.experiment) e.extract(run_dir, out);
  if (fs::exists(run_dir / "eval.csv")) extract_eval(run_dir, out);
  return out;
}

SweepSummary summarise_cells(const std::vector<GroupedMetrics>& cells, const SweepAggregate& aggregate) {
  std::vector<std::string> groups, metrics, curve_metrics;
  std::map<std::pair<std::size_t, std::size_t>, std::vector<double>> values;              // (group, metric)
  std::map<std::pair<std::size_t, std::size_t>, std::map<double, std::vector<double>>> curve_values;
  for (const auto& cell : cells) {
    const std::size_t g = index_of(groups, cell.group);
    std::set<std::string> seen;
    for (const auto& [metric, value] : cell.metrics.scalars) {
      if (!seen.insert(metric).second)
        throw Error(ExitCode::failure, "sweep aggregate: a cell of group '" + cell.group + "' has metric '" + metric +
                                           "' twice");
      values[{g, index_of(metrics, metric)}].push_back(value);
    }
    for (const auto& point : cell.metrics.curves)
      curve_values[{g, index_of(curve_metrics, point.metric)}][point.x].push_back(point.y);
  }
  SweepSummary out;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      const auto it = values.find({g, m});
      if (it == values.end()) continue;
      const auto& x = it->second;
      Rng rng = Rng::derive(aggregate.seed, "sweep.iqm/" + groups[g] + "/" + metrics[m]);
      const auto iqm = stats::bootstrap(&stats::interquartile_mean, x, aggregate.bootstrap_resamples,
                                        aggregate.confidence, rng);
      out.summary.push_back({groups[g], metrics[m], static_cast<int>(x.size()), stats::mean(x),
                             stats::population_std(x), iqm.estimate, iqm.low, iqm.high});
    }
    for (std::size_t m = 0; m < curve_metrics.size(); ++m) {
      const auto it = curve_values.find({g, m});
      if (it == curve_values.end()) continue;
      for (const auto& [x, ys] : it->second)
        out.curves.push_back({groups[g], curve_metrics[m], x, static_cast<int>(ys.size()), stats::mean(ys),
                              stats::population_std(ys)});
    }
  }
  return out;
}

std::string SweepSummary::summary_csv() const {
  std::string csv = "group,metric,n_seeds,mean,std,iqm,iqm_low,iqm_high\n";
  for (const auto& r : summary)
    csv += csv_row(r.group, r.metric, r.n_seeds, r.mean, r.std, r.iqm, r.iqm_low, r.iqm_high);
  return csv;
}

std::string SweepSummary::curves_csv() const {
  std::string csv = "group,metric,x,n_seeds,mean,std\n";
  for (const auto& r : curves)
    csv += csv_row(r.group, r.metric, r.x, r.n_seeds, r.mean, r.std);
  return csv;
}

SweepSummary aggregate_sweep(const Sweep& sweep) {
  std::vector<GroupedMetrics> cells;
  int done = 0;
  for (const auto& cell : sweep.cells) {
    const fs::path dir = sweep.cell_dir(cell);
    if (read_cell_status(dir).state != CellState::done) continue;
    ++done;
    cells.push_back({cell.group(), extract_cell_metrics(dir)});
  }
  if (done == 0) throw BadInput("sweep '" + sweep.dir.string() + "' has no finished cell to aggregate yet");
  const SweepSummary summary = summarise_cells(cells, sweep.spec.aggregate);
  write_file_atomic(sweep.dir / "summary.csv", summary.summary_csv());
  write_file_atomic(sweep.dir / "curves.csv", summary.curves_csv());
  std::printf("aggregated %d of %zu cells: %s (%zu rows), %s (%zu rows)\n", done, sweep.cells.size(),
              (sweep.dir / "summary.csv").c_str(), summary.summary.size(), (sweep.dir / "curves.csv").c_str(),
              summary.curves.size());
  return summary;
}

}  // namespace ndrl::sweep
