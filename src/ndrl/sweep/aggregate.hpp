// `ndrl plot SWEEP_DIR`: a sweep's finished cells summarised across seeds.
//
// Each finished cell yields named scalar metrics and curves (x, y) from its experiment's result
// files (the extractor table in aggregate.cpp). Cells that differ only in their seed form
// a group (SweepCell::group); per group and metric:
//   summary.csv  group,metric,n_seeds,mean,std,iqm,iqm_low,iqm_high
//                std with ddof 0 (stats::population_std); iqm the interquartile mean
//                (stats::interquartile_mean) with its percentile bootstrap interval across seeds
//   curves.csv   group,metric,x,n_seeds,mean,std   (the mean +- std bands of the paper's figures)
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "ndrl/sweep/directory.hpp"

namespace ndrl::sweep {

struct CurvePoint {
  std::string metric;
  double x = 0, y = 0;
};

struct CellMetrics {
  std::vector<std::pair<std::string, double>> scalars;
  std::vector<CurvePoint> curves;
};

// The metrics of one finished run directory, by its experiment (config.yaml); BadInput when a
// result file is missing or malformed.
CellMetrics extract_cell_metrics(const std::filesystem::path& run_dir);

struct SummaryRow {
  std::string group, metric;
  int n_seeds = 0;
  double mean = 0, std = 0, iqm = 0, iqm_low = 0, iqm_high = 0;
};

struct CurveRow {
  std::string group, metric;
  double x = 0;
  int n_seeds = 0;
  double mean = 0, std = 0;
};

struct SweepSummary {
  std::vector<SummaryRow> summary;  // groups in cell order, metrics in first-seen order
  std::vector<CurveRow> curves;     // the same, then by x
  std::string summary_csv() const;
  std::string curves_csv() const;
};

struct GroupedMetrics {
  std::string group;
  CellMetrics metrics;
};

// Pure: the numbers of summary.csv and curves.csv. Each (group, metric) row's bootstrap stream
// is derived from aggregate.seed and the row's name, so rows do not depend on each other.
SweepSummary summarise_cells(const std::vector<GroupedMetrics>& cells, const SweepAggregate& aggregate);

// Extracts every done cell of the sweep, writes <dir>/summary.csv and <dir>/curves.csv.
SweepSummary aggregate_sweep(const Sweep& sweep);

}  // namespace ndrl::sweep
