// Distances between one-dimensional samples, with bootstrap confidence intervals.
#pragma once

#include <cstdint>
#include <vector>

#include "ndrl/core/rng.hpp"

namespace ndrl::stats {

// 1-Wasserstein distance between the empirical distributions of x and y: the integral of
// |F_x - F_y| over the real line (for equal sizes, the mean of |sorted x - sorted y|).
double wasserstein1(std::vector<double> x, std::vector<double> y);

// Energy distance sqrt(2 E|X - Y| - E|X - X'| - E|Y - Y'|) of the empirical distributions
// (the convention of scipy.stats.energy_distance), computed exactly in O(n log n).
double energy_distance(std::vector<double> x, std::vector<double> y);

struct Interval {
  double estimate = 0, low = 0, high = 0;
  double bias = 0;  // mean of the bootstrap values minus the estimate
};

// The statistic on (x, y) and its bias-corrected (BC) percentile bootstrap interval at `level`
// (e.g. 0.95), always containing the estimate: both samples resampled with replacement
// `resamples` times from `rng`.
Interval bootstrap(double (*statistic)(std::vector<double>, std::vector<double>), const std::vector<double>& x,
                   const std::vector<double>& y, int resamples, double level, Rng& rng);

// The statistic on x and its percentile bootstrap interval at `level` (x resampled with
// replacement `resamples` times from `rng`), as rliable reports the interquartile mean of a few
// seeds (Agarwal et al., 2021).
Interval bootstrap(double (*statistic)(std::vector<double>), const std::vector<double>& x, int resamples,
                   double level, Rng& rng);

double normal_cdf(double z);
double normal_quantile(double p);  // inverse of normal_cdf, p in (0, 1)

double mean(const std::vector<double>& x);
double population_std(const std::vector<double>& x);
// Mean of the middle 50% (interquartile mean).
double interquartile_mean(std::vector<double> x);

}  // namespace ndrl::stats
