#include "ndrl/core/stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "ndrl/core/error.hpp"

namespace ndrl::stats {

double wasserstein1(std::vector<double> x, std::vector<double> y) {
  if (x.empty() || y.empty()) throw Error(ExitCode::failure, "wasserstein1 of an empty sample");
  std::sort(x.begin(), x.end());
  std::sort(y.begin(), y.end());
  // Sweep the merged support; between consecutive points the CDF gap is constant.
  const double nx = static_cast<double>(x.size()), ny = static_cast<double>(y.size());
  std::size_t i = 0, j = 0;
  double total = 0.0, prev = std::min(x[0], y[0]);
  while (i < x.size() || j < y.size()) {
    const double next = (j >= y.size() || (i < x.size() && x[i] <= y[j])) ? x[i] : y[j];
    total += std::fabs(static_cast<double>(i) / nx - static_cast<double>(j) / ny) * (next - prev);
    prev = next;
    while (i < x.size() && x[i] == next) ++i;
    while (j < y.size() && y[j] == next) ++j;
  }
  return total;
}

namespace {
// Sum over all ordered pairs (a in sorted u, b in sorted v) of |a - b|, in O(n + m) after sorting.
double sum_abs_diff(const std::vector<double>& u, const std::vector<double>& v) {
  double total = 0.0, prefix = 0.0;
  std::size_t j = 0;
  const double sum_v = std::accumulate(v.begin(), v.end(), 0.0);
  for (double a : u) {
    while (j < v.size() && v[j] <= a) prefix += v[j++];
    const double below = static_cast<double>(j), above = static_cast<double>(v.size() - j);
    total += a * below - prefix + (sum_v - prefix) - a * above;
  }
  return total;
}
}  // namespace

double energy_distance(std::vector<double> x, std::vector<double> y) {
  if (x.empty() || y.empty()) throw Error(ExitCode::failure, "energy_distance of an empty sample");
  std::sort(x.begin(), x.end());
  std::sort(y.begin(), y.end());
  const double nx = static_cast<double>(x.size()), ny = static_cast<double>(y.size());
  const double xy = sum_abs_diff(x, y) / (nx * ny);
  const double xx = sum_abs_diff(x, x) / (nx * nx);
  const double yy = sum_abs_diff(y, y) / (ny * ny);
  return std::sqrt(std::max(0.0, 2 * xy - xx - yy));
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

double normal_quantile(double p) {
  if (!(p > 0 && p < 1)) throw Error(ExitCode::failure, "normal_quantile needs p in (0, 1)");
  double lo = -40, hi = 40;
  for (int i = 0; i < 200 && hi - lo > 1e-13; ++i) {
    const double mid = 0.5 * (lo + hi);
    (normal_cdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

namespace {
// Linear interpolation between order statistics (numpy's default quantile).
double sorted_quantile(const std::vector<double>& values, double q) {
  const double pos = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}
}  // namespace

Interval bootstrap(double (*statistic)(std::vector<double>, std::vector<double>), const std::vector<double>& x,
                   const std::vector<double>& y, int resamples, double level, Rng& rng) {
  Interval out;
  out.estimate = statistic(x, y);
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(resamples));
  std::vector<double> bx(x.size()), by(y.size());
  for (int r = 0; r < resamples; ++r) {
    for (auto& v : bx) v = x[rng.below(x.size())];
    for (auto& v : by) v = y[rng.below(y.size())];
    values.push_back(statistic(bx, by));
  }
  std::sort(values.begin(), values.end());
  // Bias-corrected percentile interval (Efron's BC): a distance between two resampled samples
  // is biased upward (duplicated points), so the plain percentile interval often excludes the
  // estimate itself. z0 measures that shift and moves the percentiles back.
  const auto below = static_cast<double>(std::lower_bound(values.begin(), values.end(), out.estimate) - values.begin());
  const auto equal =
      static_cast<double>(std::upper_bound(values.begin(), values.end(), out.estimate) - values.begin()) - below;
  const double b = static_cast<double>(values.size());
  const double p0 = std::clamp((below + 0.5 * equal) / b, 1.0 / (b + 1), b / (b + 1));
  const double z0 = normal_quantile(p0), za = normal_quantile((1 - level) / 2);
  // When nearly every resample lies above the estimate (distances near 0) the correction
  // saturates and the interval can miss the estimate; it is then extended to include it.
  out.low = std::min(sorted_quantile(values, normal_cdf(2 * z0 + za)), out.estimate);
  out.high = std::max(sorted_quantile(values, normal_cdf(2 * z0 - za)), out.estimate);
  out.bias = std::accumulate(values.begin(), values.end(), 0.0) / b - out.estimate;
  return out;
}

Interval bootstrap(double (*statistic)(std::vector<double>), const std::vector<double>& x, int resamples,
                   double level, Rng& rng) {
  if (x.empty() || resamples < 1) throw Error(ExitCode::failure, "bootstrap of an empty sample or with no resamples");
  Interval out;
  out.estimate = statistic(x);
  std::vector<double> values(static_cast<std::size_t>(resamples)), bx(x.size());
  for (auto& value : values) {
    for (auto& v : bx) v = x[rng.below(x.size())];
    value = statistic(bx);
  }
  std::sort(values.begin(), values.end());
  out.low = sorted_quantile(values, (1 - level) / 2);
  out.high = sorted_quantile(values, (1 + level) / 2);
  out.bias = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(resamples) - out.estimate;
  return out;
}

double mean(const std::vector<double>& x) {
  return x.empty() ? std::nan("") : std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

double population_std(const std::vector<double>& x) {
  const double m = mean(x);
  double s = 0.0;
  for (double v : x) s += (v - m) * (v - m);
  return x.empty() ? std::nan("") : std::sqrt(s / static_cast<double>(x.size()));
}

double interquartile_mean(std::vector<double> x) {
  if (x.empty()) return std::nan("");
  std::sort(x.begin(), x.end());
  // Weighted so that exactly the middle half of the mass counts (also for n not divisible by 4).
  const double n = static_cast<double>(x.size()), lo = n / 4, hi = 3 * n / 4;
  double total = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double a = std::max(lo, static_cast<double>(i)), b = std::min(hi, static_cast<double>(i + 1));
    if (b > a) total += (b - a) * x[i];
  }
  return total / (hi - lo);
}

}  // namespace ndrl::stats
