#include "ndrl/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace ndrl {

TEST(Rng, SameSeedSameStreamOtherSeedOtherStream) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    differs |= x != c.next_u64();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, DerivedStreamsAreDistinctAndIndependentOfParentPosition) {
  Rng parent(7);
  const Rng child_before = parent.split("env.noise");
  for (int i = 0; i < 10; ++i) parent.next_u64();
  Rng child_after = parent.split("env.noise");
  Rng copy = child_before;
  EXPECT_EQ(copy.next_u64(), child_after.next_u64());
  Rng other = Rng::derive(7, "env.reset");
  Rng noise = Rng::derive(7, "env.noise");
  EXPECT_NE(other.next_u64(), noise.next_u64());
}

TEST(Rng, UniformMomentsMatchTheory) {
  Rng r(1);
  const int n = 200000;
  double sum = 0, sq = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sq += u * u;
  }
  const double mean = sum / n, var = sq / n - mean * mean;
  // Standard errors: sqrt(1/12/n) = 6.5e-4 for the mean; var of U^2... ~ 1.5e-4 for the variance.
  EXPECT_NEAR(mean, 0.5, 4 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(var, 1.0 / 12.0, 4 * std::sqrt(1.0 / 180.0 / n));
}

TEST(Rng, NormalMomentsMatchTheory) {
  Rng r(2);
  const int n = 200000;
  double sum = 0, sq = 0, cube = 0, quad = 0;
  for (int i = 0; i < n; ++i) {
    const double z = r.normal();
    sum += z;
    sq += z * z;
    cube += z * z * z;
    quad += z * z * z * z;
  }
  // Standard errors of the sample moments of N(0,1): mean 1/sqrt(n), E[z^2] sqrt(2/n),
  // E[z^3] sqrt(15/n), E[z^4] sqrt(96/n).
  EXPECT_NEAR(sum / n, 0.0, 4 / std::sqrt(n));
  EXPECT_NEAR(sq / n, 1.0, 4 * std::sqrt(2.0 / n));
  EXPECT_NEAR(cube / n, 0.0, 4 * std::sqrt(15.0 / n));
  EXPECT_NEAR(quad / n, 3.0, 4 * std::sqrt(96.0 / n));
}

TEST(Rng, BelowIsInRangeAndUniform) {
  Rng r(3);
  const int k = 7, n = 70000;
  std::vector<int> counts(k, 0);
  for (int i = 0; i < n; ++i) {
    const auto v = r.below(k);
    ASSERT_LT(v, static_cast<std::uint64_t>(k));
    ++counts[v];
  }
  double chi2 = 0;
  const double expected = static_cast<double>(n) / k;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 22.46);  // chi-square, 6 degrees of freedom, p = 0.001
}

TEST(Rng, SnapshotRestoreContinuesExactly) {
  Rng r(9);
  r.normal();  // leaves a spare normal cached
  const auto snap = r.snapshot();
  std::vector<double> first;
  for (int i = 0; i < 5; ++i) first.push_back(r.normal());
  Rng other(0);
  other.restore(snap);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(other.normal(), first[static_cast<std::size_t>(i)]);
}

}  // namespace ndrl
