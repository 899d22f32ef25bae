// Long-format metrics (step,phase,metric,value), kept in memory and written atomically.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "ndrl/core/interrupt.hpp"

namespace ndrl {

class MetricsLog {
 public:
  struct Row {
    std::int64_t step;
    std::string phase, metric;
    double value;
  };
  // Also a safe point for an embedder's interrupt (core/interrupt.hpp), after the row is in.
  void add(std::int64_t step, const std::string& phase, const std::string& metric, double value) {
    rows_.push_back({step, phase, metric, value});
    interruption_point();
  }
  const std::vector<Row>& rows() const { return rows_; }
  std::size_t size() const { return rows_.size(); }
  // Keeps the first `n` rows (a resumed run drops what came after its checkpoint).
  void truncate(std::size_t n) {
    if (n < rows_.size()) rows_.resize(n);
  }
  // The last value of (phase, metric), or NaN.
  double last(const std::string& phase, const std::string& metric) const;
  // Rewrites the whole file (temp + rename).
  void write(const std::filesystem::path& path) const;
  // Loads rows written by write() (for resuming a run).
  static MetricsLog read(const std::filesystem::path& path);

 private:
  std::vector<Row> rows_;
};

}  // namespace ndrl
