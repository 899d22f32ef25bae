#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "ndrl/agents/inverse_dynamics.hpp"
#include "ndrl/core/rng.hpp"
#include "ndrl/envs/env.hpp"

namespace ndrl::agents {
namespace {

// ds/dt = M s + b a with M = [[0, 1], [-1, -0.5]], one Euler step of dt = 0.1; the target
// system has b = (0, 1), the source system b_src = 1.5 b.
constexpr double kDt = 0.1;

at::Tensor linear_step(const at::Tensor& s, const at::Tensor& a, double gain) {
  const auto x = s.select(1, 0), v = s.select(1, 1);
  const auto dx = v, dv = -x - 0.5 * v + gain * a.select(1, 0);
  return s + kDt * torch::stack({dx, dv}, 1);
}

class LinearEnv final : public envs::Env {
 public:
  explicit LinearEnv(std::uint64_t seed) : rng_(seed) {
    spec_.name = "linear";
    spec_.family = envs::Family::other;
    spec_.obs_dim = 2;
    spec_.act_dim = 1;
    spec_.dt_s = kDt;
    spec_.max_episode_steps = 50;
    spec_.act_low = {-1.0f};
    spec_.act_high = {1.0f};
  }
  const envs::EnvSpec& spec() const override { return spec_; }
  envs::Obs reset(std::optional<std::uint64_t> seed) override {
    if (seed) rng_ = Rng(*seed);
    s_ = {static_cast<float>(rng_.uniform(-1, 1)), static_cast<float>(rng_.uniform(-1, 1))};
    steps_ = 0;
    return s_;
  }
  envs::StepResult step(const envs::Action& a) override {
    const auto next = linear_step(torch::tensor({{s_[0], s_[1]}}), torch::tensor({{a[0]}}), 1.0);
    s_ = {next[0][0].item<float>(), next[0][1].item<float>()};
    ++steps_;
    return {s_, 0.0, false, steps_ >= spec_.max_episode_steps};
  }
  int elapsed_steps() const override { return steps_; }

 private:
  envs::EnvSpec spec_;
  Rng rng_;
  envs::Obs s_;
  int steps_ = 0;
};

at::Tensor source_policy(const at::Tensor& s) {  // 0.5 tanh(-(x + v)): |a_src| < 0.5
  return 0.5 * torch::tanh(-(s.select(1, 0) + s.select(1, 1))).unsqueeze(1);
}

}  // namespace

// Given the true target model, the inverse model learns the action that takes the target
// system where the source system would go: here a* = 1.5 a_src exactly (b_src = 1.5 b).
// Stated bound: RMS action error below 0.05 on fresh reset states (|a*| < 0.75).
TEST(InverseDynamics, LearnsTheActionThatReachesTheDesiredNextState) {
  InverseDynamicsConfig config;
  config.env_steps = 3000;
  LinearEnv env(11);
  InverseDynamics inverse(2, 1, config, 12);
  torch::optim::Adam opt(inverse->parameters(), torch::optim::AdamOptions(config.lr));
  const TransitionFn source_model = [](const at::Tensor& s, const at::Tensor& a) { return linear_step(s, a, 1.5); };
  const TransitionFn target_model = [](const at::Tensor& s, const at::Tensor& a) { return linear_step(s, a, 1.0); };
  Rng rng(13);
  const auto report = train_inverse_dynamics(inverse, opt, env, source_policy, source_model, target_model, rng);
  EXPECT_EQ(report.env_steps, 3000);
  EXPECT_EQ(report.updates, 3000 - 256);  // the first update once the buffer holds 257 pairs
  EXPECT_EQ(report.episodes, 3000 / 50 + 1);
  EXPECT_EQ(inverse->observed(), 3000);

  auto gen = torch::make_generator<at::CPUGeneratorImpl>(14);
  const auto s = torch::rand({1000, 2}, gen) * 2.0 - 1.0;
  const auto policy = adapted_policy(inverse, source_policy, source_model);
  const auto a = policy(s);
  const auto a_star = 1.5 * source_policy(s);
  const double rms = torch::sqrt(torch::mean(torch::square(a - a_star))).item<double>();
  EXPECT_LT(rms, 0.05) << "RMS action error " << rms;
  // The non-adapted source action misses by far more.
  const double source_rms = torch::sqrt(torch::mean(torch::square(source_policy(s) - a_star))).item<double>();
  EXPECT_GT(source_rms, 4 * rms);
  // And the reached state is where the source system would have gone.
  const auto desired = source_model(s, source_policy(s)), reached = target_model(s, a);
  EXPECT_LT((reached - desired).abs().max().item<double>(), 0.02);
}

// The saturated-action diagnostic: where the desired next states are reachable within the
// action bounds (a* = 1.5 a_src, |a*| < 0.75) few collected actions sit at +-1; where the source
// system also has a constant push of 10 (a* = a_src + 10 everywhere) the inverse model can only
// push to the bound, and most of them end there.
TEST(InverseDynamics, ReportsTheActionsPinnedAtTheBound) {
  auto run = [](double source_gain, double source_push) {
    InverseDynamicsConfig config;
    config.env_steps = 3000;
    LinearEnv env(11);
    InverseDynamics inverse(2, 1, config, 12);
    torch::optim::Adam opt(inverse->parameters(), torch::optim::AdamOptions(config.lr));
    const TransitionFn source_model = [=](const at::Tensor& s, const at::Tensor& a) {
      return linear_step(s, a + source_push / source_gain, source_gain);
    };
    const TransitionFn target_model = [](const at::Tensor& s, const at::Tensor& a) { return linear_step(s, a, 1.0); };
    Rng rng(13);
    return train_inverse_dynamics(inverse, opt, env, source_policy, source_model, target_model, rng)
        .saturated_action_fraction;
  };
  const double reachable = run(1.5, 0.0), unreachable = run(1.0, 10.0);
  EXPECT_LT(reachable, 0.05);
  EXPECT_GT(unreachable, 0.5);
}

TEST(InverseDynamics, DeltaModeAddsTwiceTheTanhToTheSourceAction) {
  InverseDynamicsConfig config;
  config.delta_action = true;
  InverseDynamics inverse(2, 1, config, 1);
  torch::NoGradGuard no_grad;
  const auto s = torch::zeros({3, 2}), s_hat = torch::ones({3, 2}), a_src = torch::tensor({{0.1f}, {0.2f}, {-0.3f}});
  const auto raw = inverse->net()->forward(torch::cat({s, s_hat}, 1));
  EXPECT_TRUE(torch::allclose(inverse->forward(s, s_hat, a_src, /*normalise=*/false), a_src + 2.0 * raw));
}

TEST(InverseDynamics, RunningStatisticsArePopulationWelford) {
  InverseDynamics inverse(2, 1, InverseDynamicsConfig{}, 1);
  inverse->observe(torch::tensor({{1.0f, 0.0f}, {3.0f, 0.0f}}), torch::tensor({{0.0f, 2.0f}, {0.0f, 6.0f}}));
  // n1: mean (2, 0), std (1, 0); n2: mean (0, 4), std (0, 2). Inputs then normalise with them.
  const auto buffers = inverse->named_buffers();
  EXPECT_TRUE(torch::allclose(buffers["n1_mean"], torch::tensor({2.0f, 0.0f})));
  EXPECT_TRUE(torch::allclose(buffers["n1_std"], torch::tensor({1.0f, 0.0f})));
  EXPECT_TRUE(torch::allclose(buffers["n2_mean"], torch::tensor({0.0f, 4.0f})));
  EXPECT_TRUE(torch::allclose(buffers["n2_std"], torch::tensor({0.0f, 2.0f})));
}

}  // namespace ndrl::agents
