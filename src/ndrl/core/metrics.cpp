#include "ndrl/core/metrics.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "ndrl/core/csv.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"

namespace ndrl {

double MetricsLog::last(const std::string& phase, const std::string& metric) const {
  for (auto it = rows_.rbegin(); it != rows_.rend(); ++it)
    if (it->phase == phase && it->metric == metric) return it->value;
  return std::numeric_limits<double>::quiet_NaN();
}

void MetricsLog::write(const std::filesystem::path& path) const {
  std::string text = "step,phase,metric,value\n";
  text.reserve(rows_.size() * 40);
  for (const auto& r : rows_)
    text += csv_row(r.step, r.phase, r.metric, r.value);
  write_file_atomic(path, text);
}

MetricsLog MetricsLog::read(const std::filesystem::path& path) {
  std::istringstream in(read_file(path));
  std::string line;
  MetricsLog log;
  std::getline(in, line);
  if (line != "step,phase,metric,value") throw BadInput(path.string() + ": not a metrics file (bad header)");
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream cells(line);
    std::string step, phase, metric, value;
    if (!std::getline(cells, step, ',') || !std::getline(cells, phase, ',') || !std::getline(cells, metric, ',') ||
        !std::getline(cells, value))
      throw BadInput(path.string() + ":" + std::to_string(line_no) + ": expected step,phase,metric,value");
    log.add(std::stoll(step), phase, metric, std::stod(value));
  }
  return log;
}

}  // namespace ndrl
