#include "ndrl/envs/cartpole.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ndrl/core/error.hpp"
#include "ndrl/envs/registry.hpp"

namespace ndrl::envs {
namespace {

// The spec's equations (§1.1.3, §2.1), written out independently of the env's code.
CartPoleState hand_step(CartPoleState s, double force, double xi, double sigma, double length, double pml) {
  const double g = 9.8, mp = 0.1, M = 1.1, tau = 0.02, l = length / 2;
  const double c = std::cos(s[2]), sn = std::sin(s[2]);
  const double temp = (force + pml * s[3] * s[3] * sn) / M;
  const double theta_acc = (g * sn - c * temp) / (l * (4.0 / 3.0 - mp * c * c / M));
  const double x_acc = temp - pml * theta_acc * c / M + sigma * xi / M;
  return {s[0] + tau * s[1], s[1] + tau * x_acc, s[2] + tau * s[3], s[3] + tau * theta_acc};
}

std::unique_ptr<CartPole> cartpole(const std::string& name, const std::string& options = "", std::uint64_t seed = 0) {
  return make_cartpole(name, options.empty() ? YAML::Node() : YAML::Load(options), seed);
}

void expect_state_eq(const CartPoleState& a, const CartPoleState& b) {
  for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(a[static_cast<std::size_t>(i)], b[static_cast<std::size_t>(i)]) << "dim " << i;
}

}  // namespace

TEST(CartPole, OneStepEqualsTheSpecEquations) {
  auto env = cartpole("det-cartpole");
  const CartPoleState s0{0.3, -0.4, 0.1, 0.7};
  env->reset_to(s0);
  const auto r = env->step({0.8f});
  const CartPoleState expected = hand_step(s0, 10.0 * 0.800000011920929, 0.0, 0.0, 1.0, 0.05);
  expect_state_eq(env->state(), expected);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(r.obs[static_cast<std::size_t>(i)], static_cast<float>(expected[static_cast<std::size_t>(i)]));
  EXPECT_EQ(r.reward, 1.0);
  EXPECT_FALSE(r.terminated);
}

TEST(CartPole, ForceRuleRaisesSmallActionsToHalfForce) {
  EXPECT_DOUBLE_EQ(CartPole::force_for_action(0.0, 10.0), 5.0);  // a = 0 pushes right at half force
  EXPECT_DOUBLE_EQ(CartPole::force_for_action(0.3, 10.0), 5.0);
  EXPECT_DOUBLE_EQ(CartPole::force_for_action(-0.3, 10.0), -5.0);
  EXPECT_DOUBLE_EQ(CartPole::force_for_action(1.0, 10.0), 10.0);
  EXPECT_DOUBLE_EQ(CartPole::force_for_action(-1.0, 20.0), -20.0);
  EXPECT_DOUBLE_EQ(CartPole::force_for_action(0.75, 20.0), 15.0);
  EXPECT_DOUBLE_EQ(CartPole::force_for_action(-7.0, 10.0), -10.0);  // beyond the box: full force
}

TEST(CartPole, TerminationThresholdsAreStrictAndOnTheNewState) {
  const double th = 12.0 * 2.0 * M_PI / 360.0;
  EXPECT_FALSE(CartPole::out_of_bounds({2.4, 0, 0, 0}));
  EXPECT_TRUE(CartPole::out_of_bounds({std::nextafter(2.4, 3.0), 0, 0, 0}));
  EXPECT_TRUE(CartPole::out_of_bounds({-2.41, 0, 0, 0}));
  EXPECT_FALSE(CartPole::out_of_bounds({0, 0, -th, 0}));
  EXPECT_TRUE(CartPole::out_of_bounds({0, 0, th + 1e-9, 0}));
  EXPECT_TRUE(CartPole::out_of_bounds({0, 0, -th - 1e-9, 0}));

  auto env = cartpole("det-cartpole");
  env->reset_to({2.39, 1.0, 0.0, 0.0});  // x = 2.39 + 0.02 * 1.0 = 2.41 after the step
  const auto r = env->step({1.0f});
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.reward, 1.0);  // the terminating step is rewarded too
  env->reset_to({2.39, 0.4, 0.0, 0.0});  // 2.398: still inside
  EXPECT_FALSE(env->step({1.0f}).terminated);
}

TEST(CartPole, TruncatesAtFiveHundredStepsUnderABalancingController) {
  auto env = cartpole("det-cartpole");
  auto obs = env->reset(5);
  int steps = 0;
  StepResult r;
  do {
    const double a = 0.1 * obs[0] + 0.2 * obs[1] + obs[2] + 0.5 * obs[3];
    r = env->step({static_cast<float>(a)});
    obs = r.obs;
    ++steps;
    ASSERT_FALSE(r.terminated) << "controller failed at step " << steps;
    if (steps < 500) ASSERT_FALSE(r.truncated) << steps;
  } while (!r.truncated);
  EXPECT_EQ(steps, 500);
  EXPECT_EQ(env->elapsed_steps(), 500);
}

TEST(CartPole, ResetIsUniformWithinBoundsAndFloat32) {
  auto env = cartpole("det-cartpole", "", 11);
  double sum = 0, sq = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const auto obs = env->reset();
    for (int d = 0; d < 4; ++d) {
      const double v = env->state()[static_cast<std::size_t>(d)];
      ASSERT_GE(v, -0.05);
      ASSERT_LE(v, 0.05);
      ASSERT_EQ(v, static_cast<double>(obs[static_cast<std::size_t>(d)]));  // rounded to float32
      sum += v;
      sq += v * v;
    }
  }
  // U(-0.05, 0.05): variance 0.1^2 / 12.
  EXPECT_NEAR(sq / (4 * n), 0.01 / 12, 4 * 0.01 / 12 * std::sqrt(0.8 / (4 * n)));
  EXPECT_NEAR(sum / (4 * n), 0.0, 4 * std::sqrt(0.01 / 12 / (4 * n)));
}

TEST(CartPole, SameSeedSameEpisodeOtherSeedOther) {
  auto a = cartpole("stoch-cartpole", "", 3), b = cartpole("stoch-cartpole", "", 3), c = cartpole("stoch-cartpole", "", 4);
  EXPECT_EQ(a->reset(), b->reset());
  EXPECT_NE(a->reset(), c->reset());
  auto r1 = a->reset(9), r2 = b->reset(9);
  EXPECT_EQ(r1, r2);
  for (int t = 0; t < 20; ++t) EXPECT_EQ(a->step({0.2f}).obs, b->step({0.2f}).obs);
}

// sigma_n enters the cart acceleration only: one step's x_dot increment has std tau*sigma/M
// and x, theta, theta_dot equal the deterministic step exactly.
TEST(CartPole, StochasticNoiseHitsOnlyCartVelocityWithTheSpecStd) {
  auto stoch = cartpole("stoch-cartpole", "", 21);  // force 20, sigma 12
  auto det = cartpole("stoch-cartpole", "noise_std: 0", 0);
  const CartPoleState s0{0.1, 0.2, -0.05, 0.3};
  det->reset_to(s0);
  det->step({-0.6f});
  const CartPoleState ref = det->state();
  const int n = 20000;
  double sum = 0, sq = 0;
  for (int i = 0; i < n; ++i) {
    stoch->reset_to(s0);
    stoch->step({-0.6f});
    const auto& s = stoch->state();
    ASSERT_EQ(s[0], ref[0]);
    ASSERT_EQ(s[2], ref[2]);
    ASSERT_EQ(s[3], ref[3]);
    const double d = s[1] - ref[1];
    sum += d;
    sq += d * d;
  }
  const double sigma = 0.02 * 12.0 / 1.1;  // 0.2182
  const double mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
  EXPECT_NEAR(sigma, 0.21818, 1e-4);
  EXPECT_NEAR(mean, 0.0, 4 * sigma / std::sqrt(n));
  EXPECT_NEAR(sd, sigma, 4 * sigma / std::sqrt(2.0 * n));  // std error of a sample std
}

TEST(CartPole, VaryingLengthKeepsTheFrozenMassLengthProduct) {
  const CartPoleState s0{0.0, 0.1, 0.08, -0.4};
  auto frozen = cartpole("det-cartpole-varlen", "pole_length: 2.6");
  frozen->reset_to(s0);
  frozen->step({0.9f});
  expect_state_eq(frozen->state(), hand_step(s0, 10.0 * 0.8999999761581421, 0, 0, 2.6, 0.05));
  EXPECT_DOUBLE_EQ(frozen->pole_mass_length(), 0.05);

  auto recomputed = cartpole("det-cartpole-varlen", "{pole_length: 2.6, recompute_pml: true}");
  recomputed->reset_to(s0);
  recomputed->step({0.9f});
  expect_state_eq(recomputed->state(), hand_step(s0, 10.0 * 0.8999999761581421, 0, 0, 2.6, 0.13));
  EXPECT_NE(recomputed->state()[1], frozen->state()[1]);

  // At L = 1 the varying-length variant is the deterministic CartPole.
  auto unit = cartpole("det-cartpole-varlen"), det = cartpole("det-cartpole");
  unit->reset_to(s0);
  det->reset_to(s0);
  EXPECT_EQ(unit->step({-0.2f}).obs, det->step({-0.2f}).obs);
}

TEST(CartPole, VariantsCarryTheSpecParameters) {
  EXPECT_EQ(cartpole("det-cartpole")->params().noise_std, 0.0);
  EXPECT_EQ(cartpole("stoch-cartpole")->params().force_mag, 20.0);
  EXPECT_EQ(cartpole("stoch-cartpole")->params().noise_std, 12.0);
  EXPECT_EQ(cartpole("stoch-cartpole-f10s2")->params().force_mag, 10.0);
  EXPECT_EQ(cartpole("stoch-cartpole-f10s2")->params().noise_std, 2.0);
  EXPECT_EQ(cartpole("stoch-cartpole-varlen", "pole_length: 3.8")->params().pole_length, 3.8);
  EXPECT_EQ(cartpole("stoch-cartpole-varlen")->params().noise_std, 2.0);
  const auto& spec = cartpole("det-cartpole")->spec();
  EXPECT_EQ(spec.obs_dim, 4);
  EXPECT_EQ(spec.act_dim, 1);
  EXPECT_DOUBLE_EQ(spec.dt_s, 0.02);
  EXPECT_EQ(spec.max_episode_steps, 500);
}

TEST(CartPole, BadParametersAreBadInput) {
  EXPECT_THROW(cartpole("det-cartpole", "pole_length: -1"), BadInput);
  EXPECT_THROW(cartpole("det-cartpole", "noise_std: -0.5"), BadInput);
  EXPECT_THROW(cartpole("det-cartpole", "force_magg: 3"), BadInput);
}

}  // namespace ndrl::envs
