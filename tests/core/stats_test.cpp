#include "ndrl/core/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ndrl::stats {
namespace {
std::vector<double> gaussian(int n, double mu, double sd, std::uint64_t seed) {
  Rng r(seed);
  std::vector<double> v(static_cast<std::size_t>(n));
  for (auto& x : v) x = r.normal(mu, sd);
  return v;
}
// E|Z| for Z ~ N(mu, s^2).
double mean_abs(double mu, double s) {
  return s * std::sqrt(2 / M_PI) * std::exp(-mu * mu / (2 * s * s)) + mu * std::erf(mu / (s * std::sqrt(2.0)));
}
}  // namespace

TEST(Stats, WassersteinOfSmallSamplesByHand) {
  EXPECT_DOUBLE_EQ(wasserstein1({0, 1, 3}, {5, 6, 8}), 5.0);  // a shift by 5
  EXPECT_DOUBLE_EQ(wasserstein1({0, 1}, {0, 1}), 0.0);
  // F_x jumps at 0 and 2 (1/2 each), F_y at 1: |F_x - F_y| = 1/2 on [0, 2].
  EXPECT_DOUBLE_EQ(wasserstein1({0, 2}, {1}), 1.0);
}

TEST(Stats, EnergyDistanceOfSmallSamplesByHand) {
  // x = {0}, y = {1}: 2 * 1 - 0 - 0 = 2.
  EXPECT_DOUBLE_EQ(energy_distance({0}, {1}), std::sqrt(2.0));
  // x = {0, 2}, y = {1}: E|X-Y| = 1, E|X-X'| = (0 + 2 + 2 + 0) / 4 = 1, E|Y-Y'| = 0 -> sqrt(1).
  EXPECT_DOUBLE_EQ(energy_distance({0, 2}, {1}), 1.0);
}

// Two Gaussians N(0, 1) and N(mu, 1): W1 = |mu|; energy^2 = 2 E|N(mu, 2)| - 2 E|N(0, 2)|.
TEST(Stats, GaussianPairsMatchTheirClosedForms) {
  const double mu = 0.7;
  const auto x = gaussian(20000, 0, 1, 1), y = gaussian(20000, mu, 1, 2);
  EXPECT_NEAR(wasserstein1(x, y), mu, 0.03);
  const double energy = std::sqrt(2 * mean_abs(mu, std::sqrt(2.0)) - 2 * mean_abs(0, std::sqrt(2.0)));
  EXPECT_NEAR(energy_distance(x, y), energy, 0.03);
  // Different spreads, same mean: W1 of N(0, 1) and N(0, 4) is E|Z| (2 - 1) = sqrt(2 / pi).
  EXPECT_NEAR(wasserstein1(x, gaussian(20000, 0, 2, 3)), std::sqrt(2 / M_PI), 0.03);
}

TEST(Stats, BootstrapIntervalCoversTheTruthAndShrinksWithData) {
  Rng rng(7);
  const auto small = bootstrap(&wasserstein1, gaussian(200, 0, 1, 4), gaussian(200, 0.5, 1, 5), 500, 0.95, rng);
  EXPECT_LT(small.low, 0.5);
  EXPECT_GT(small.high, 0.5);
  EXPECT_LE(small.low, small.estimate);
  EXPECT_GE(small.high, small.estimate);
  const auto large = bootstrap(&wasserstein1, gaussian(3200, 0, 1, 6), gaussian(3200, 0.5, 1, 8), 200, 0.95, rng);
  EXPECT_LT(large.high - large.low, 0.5 * (small.high - small.low));  // width ~ 1/sqrt(n): 4x smaller
}

TEST(Stats, NormalQuantileInvertsTheCdf) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963985, 1e-8);
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-10);
  EXPECT_NEAR(normal_cdf(normal_quantile(0.01)), 0.01, 1e-12);
}

// Near a zero distance the bootstrap values of a distance sit above the estimate; the
// bias-corrected interval still contains the estimate.
TEST(Stats, BiasCorrectedIntervalContainsTheEstimateNearZero) {
  Rng rng(9);
  const auto x = gaussian(200, 0, 1, 10), y = gaussian(200, 0, 1, 11);
  const auto i = bootstrap(&wasserstein1, x, y, 500, 0.95, rng);
  EXPECT_LE(i.low, i.estimate);
  EXPECT_GE(i.high, i.estimate);
}

TEST(Stats, InterquartileMeanByHand) {
  EXPECT_DOUBLE_EQ(interquartile_mean({1, 2, 3, 4, 100, -100, 5, 6}), (3 + 4 + 2 + 5) / 4.0);  // middle 4 of 8
  EXPECT_DOUBLE_EQ(interquartile_mean({1, 2, 3, 4, 5}), (0.75 * 2 + 3 + 0.75 * 4) / 2.5);
  EXPECT_DOUBLE_EQ(population_std({1, 3}), 1.0);
}


TEST(Stats, OneSampleBootstrapOfTheMeanMatchesTheNormalInterval) {
  // The mean of n = 400 draws of N(0, 1): its sampling sd is 1/20, so the 95% percentile
  // interval is the estimate -+ 1.96/20 up to the bootstrap's own noise.
  const auto x = gaussian(400, 0.0, 1.0, 11);
  Rng rng(5);
  const auto ci = bootstrap([](std::vector<double> v) { return mean(v); }, x, 4000, 0.95, rng);
  EXPECT_DOUBLE_EQ(ci.estimate, mean(x));
  EXPECT_NEAR(ci.estimate - ci.low, 1.96 / 20, 0.015);
  EXPECT_NEAR(ci.high - ci.estimate, 1.96 / 20, 0.015);
  EXPECT_NEAR(ci.bias, 0.0, 0.01);
}

TEST(Stats, OneSampleBootstrapOfAConstantIsThatConstant) {
  Rng rng(1);
  const auto ci = bootstrap(&interquartile_mean, {2.5, 2.5, 2.5}, 100, 0.95, rng);
  EXPECT_EQ(ci.low, 2.5);
  EXPECT_EQ(ci.high, 2.5);
}

}  // namespace ndrl::stats
