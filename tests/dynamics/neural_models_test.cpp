#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "ndrl/dynamics/critic.hpp"
#include "ndrl/dynamics/neural_ode.hpp"
#include "ndrl/dynamics/neural_sde.hpp"
#include "ndrl/nn/init.hpp"
#include "ndrl/train/fit.hpp"
#include "ndrl/train/wgan.hpp"

namespace ndrl::dynamics {
namespace {

struct Shape {
  int S, A;
  std::int64_t ode, sde_g, critic;
};

std::shared_ptr<NeuralOde> make_ode(int S, int A, double dt, NeuralOdeConfig config, std::uint64_t seed) {
  auto ode = std::make_shared<NeuralOde>(ModelDims{S, A, dt}, config);
  auto gen = nn::make_generator(seed);
  nn::init_default(*ode, gen);
  return ode;
}

}  // namespace

// mujoco-pipeline.md §3.7.
TEST(NeuralModels, TrainableParameterCountsEqualTheSpecTable) {
  for (const Shape& s : {Shape{10, 2, 22510, 12410, 21245}, Shape{12, 3, 23012, 12912, 23245},
                         Shape{10, 3, 22610, 12510, 21245}, Shape{18, 6, 24518, 14418, 29245}}) {
    auto ode = make_ode(s.S, s.A, 0.008, NeuralOdeConfig{}, 0);
    EXPECT_EQ(nn::count_parameters(*ode), s.ode) << "S=" << s.S;
    NeuralSde sde(ode, NeuralSdeConfig{});
    std::int64_t g = 0;
    for (const auto& p : sde.generator_parameters()) g += p.numel();
    EXPECT_EQ(g, s.sde_g) << "S=" << s.S;
    WganCritic critic(s.S, s.A, 10, CriticConfig{});
    EXPECT_EQ(nn::count_parameters(*critic), s.critic) << "S=" << s.S;
  }
}

// A 2-D controlled linear system ds = (A s + B a) dt, sampled exactly (zero-order hold) every
// dt = 0.1. A perfect model has zero error; the bound: 20-step open-loop RMSE below 5% of the
// RMS distance the true paths travel from s_0 (the error of predicting "no change").
TEST(NeuralModels, NeuralOdeLearnsAControlledLinearSystem) {
  torch::manual_seed(0);
  auto gen = nn::make_generator(11);
  const double dt = 0.1;
  const auto A = torch::tensor({{0.0, 1.0}, {-2.0, -0.5}}, torch::kDouble);
  const auto B = torch::tensor({{0.0}, {1.0}}, torch::kDouble);
  auto block = torch::zeros({3, 3}, torch::kDouble);
  block.slice(0, 0, 2).slice(1, 0, 2).copy_(A);
  block.slice(0, 0, 2).slice(1, 2, 3).copy_(B);
  const auto M = torch::matrix_exp(block * dt);
  const auto Ad = M.slice(0, 0, 2).slice(1, 0, 2).to(torch::kFloat), Bd = M.slice(0, 0, 2).slice(1, 2, 3).to(torch::kFloat);
  auto make = [&](int n, int T) {
    auto obs = torch::empty({n, T, 2});
    const auto act = at::rand({n, T, 1}, gen) * 2 - 1;
    auto s = at::rand({n, 2}, gen) * 2 - 1;
    for (int t = 0; t < T; ++t) {
      obs.select(1, t).copy_(s);
      s = s.matmul(Ad.t()) + act.select(1, t).matmul(Bd.t());
    }
    return train::WindowSet{obs, act};
  };
  const auto data = make(2000, 10), val = make(200, 10), test = make(300, 20);
  NeuralOdeConfig config;
  config.width = 64;
  config.n_hidden = 2;
  auto ode = make_ode(2, 1, dt, config, 12);
  torch::optim::Adam opt(ode->parameters(), torch::optim::AdamOptions(3e-3));
  train::FitConfig fit;
  fit.max_epochs = 40;
  fit.batch = 100;
  fit.early_stopping = false;
  train::fit_windows(*ode, opt, train::rollout_mse_loss(*ode), data, val, fit, 1000, gen, nullptr, "ode");
  torch::NoGradGuard no_grad;
  const auto predicted = ode->rollout(test.obs.select(1, 0), test.actions, 20, c10::nullopt);
  const double rmse = (predicted - test.obs).square().mean().sqrt().item<double>();
  const double travel = (test.obs - test.obs.select(1, 0).unsqueeze(1)).square().mean().sqrt().item<double>();
  EXPECT_LT(rmse, 0.05 * travel) << "rmse " << rmse << ", no-change baseline " << travel;
}

// A 1-D Ornstein-Uhlenbeck process ds = -theta s dt + sigma dW observed every dt: the N-ODE
// fitted first learns the mean flow, the WGAN-GP then fits the diffusion. Sampled paths must
// have the exact std after 1 s (the training windows' span) and reach the stationary std
// sigma / sqrt(2 theta), both within 15%; the ODE alone has no spread. Every weight comes from
// the test's generators. Over 10 seed triples this set-up gave stationary std / exact in
// 0.89-1.08; with a generator learning rate of 8e-4 (4x the critic's) and 15 drift epochs the
// final iterate ranged 0.96-1.34.
TEST(NeuralModels, NeuralSdeLearnsTheOuDiffusionByWganGp) {
  const double theta = 1.0, sigma = 0.8, dt = 0.1;
  const double stationary = sigma / std::sqrt(2 * theta);  // 0.566
  auto gen = nn::make_generator(21);
  auto make = [&](int n, int T) {  // exact OU transitions from the stationary law; actions 0
    auto obs = torch::empty({n, T, 1});
    auto s = at::normal(0.0, stationary, {n, 1}, gen);
    const double decay = std::exp(-theta * dt), noise = stationary * std::sqrt(1 - decay * decay);
    for (int t = 0; t < T; ++t) {
      obs.select(1, t).copy_(s);
      s = decay * s + noise * at::normal(0.0, 1.0, {n, 1}, gen);
    }
    return train::WindowSet{obs, torch::zeros({n, T, 1})};
  };
  const auto data = make(4000, 10), val = make(400, 10);
  NeuralOdeConfig ode_config;
  ode_config.width = 32;
  ode_config.n_hidden = 2;
  auto ode = make_ode(1, 1, dt, ode_config, 22);
  torch::optim::Adam ode_opt(ode->parameters(), torch::optim::AdamOptions(3e-3));
  train::FitConfig fit;
  fit.max_epochs = 40;
  fit.batch = 128;
  fit.early_stopping = false;
  train::fit_windows(*ode, ode_opt, train::rollout_mse_loss(*ode), data, val, fit, 1000, gen, nullptr, "ode");

  NeuralSdeConfig sde_config;
  sde_config.width = 32;
  sde_config.clip = false;
  NeuralSde sde(ode, sde_config);
  for (auto& p : ode->parameters()) p.requires_grad_(false);
  CriticConfig critic_config;
  WganCritic critic(1, 1, 10, critic_config);
  auto init_gen = nn::make_generator(23);
  sde.init_generator(init_gen);  // the drift is trained above
  nn::init_default(*critic, init_gen);
  train::WganConfig wgan;
  wgan.batch = 128;
  wgan.critic_lr = 2e-4;
  wgan.generator_lr = 2e-4;
  torch::optim::Adam g_opt(sde.generator_parameters(), torch::optim::AdamOptions(wgan.generator_lr).betas({0.0, 0.9}));
  torch::optim::Adam d_opt(critic->parameters(), torch::optim::AdamOptions(wgan.critic_lr).betas({0.0, 0.9}));
  const train::BatchSource source = [&](int batch) {
    return data.index(torch::randperm(data.size(), gen, torch::kLong).slice(0, 0, batch));
  };
  train::train_wgan(sde, critic, g_opt, d_opt, source, 1500, wgan, gen, nullptr, "gan");

  torch::NoGradGuard no_grad;
  const auto start = torch::zeros({4000, 1});
  const auto actions = torch::zeros({4000, 60, 1});
  const auto paths = sde.rollout(start, actions, 60, gen);  // 6 s: 6 relaxation times
  const double std_1s = paths.select(1, 10).std().item<double>();
  const double exact_1s = stationary * std::sqrt(1 - std::exp(-2 * theta * 1.0));  // 0.526
  EXPECT_NEAR(std_1s, exact_1s, 0.15 * exact_1s) << "SDE std after 1 s " << std_1s;
  const double std_end = paths.select(1, 59).std().item<double>();
  EXPECT_NEAR(std_end, stationary, 0.15 * stationary) << "SDE stationary std " << std_end;
  const auto ode_paths = sde.rollout(start, actions, 60, c10::nullopt);
  EXPECT_LT(ode_paths.select(1, 59).std().item<double>(), 1e-6);
  // and the drift has the OU mean flow: from s0 = 1 the ODE decays like exp(-theta t).
  const auto from_one = ode->rollout(torch::ones({1, 1}), actions.slice(0, 0, 1), 11, c10::nullopt);
  EXPECT_NEAR(from_one[0][10][0].item<double>(), std::exp(-theta * 1.0), 0.1);
}

// The penalty's gradient norm and its parameter gradient (double back-propagation) against
// central finite differences in double precision.
TEST(NeuralModels, GradientPenaltyMatchesFiniteDifferences) {
  CriticConfig config;
  config.hidden = {16, 8};
  config.include_actions = true;
  WganCritic critic(2, 1, 3, config);
  critic->to(torch::kDouble);
  auto gen = nn::make_generator(31);
  const auto real = at::normal(0.0, 1.0, {4, 3, 2}, gen).to(torch::kDouble);
  const auto fake = at::normal(0.0, 1.0, {4, 3, 2}, gen).to(torch::kDouble);
  const auto actions = at::normal(0.0, 1.0, {4, 3, 1}, gen).to(torch::kDouble);
  const auto eps = at::rand({4}, gen).to(torch::kDouble);
  const double weight = 10.0, h = 1e-6;

  auto penalty_fd = [&]() {
    torch::NoGradGuard no_grad;
    const auto mix = eps.view({-1, 1, 1});
    const auto x = mix * real + (1 - mix) * fake;
    double total = 0.0;
    for (int b = 0; b < 4; ++b) {
      double sq = 0.0;
      for (int t = 0; t < 3; ++t)
        for (int j = 0; j < 2; ++j) {
          auto plus = x.clone(), minus = x.clone();
          plus[b][t][j] += h;
          minus[b][t][j] -= h;
          const double d = (critic->forward(plus, actions)[b][0].item<double>() -
                            critic->forward(minus, actions)[b][0].item<double>()) / (2 * h);
          sq += d * d;
        }
      total += (std::sqrt(sq) - 1) * (std::sqrt(sq) - 1);
    }
    return weight * total / 4;
  };
  const auto gp = gradient_penalty(critic, real, fake, actions, eps, weight);
  EXPECT_NEAR(gp.item<double>(), penalty_fd(), 1e-6);

  // d GP / d (one weight) through double back-propagation vs central differences of the
  // penalty itself (computed by autograd's first derivative, which the check above validated).
  auto w = critic->parameters()[0];
  gp.backward();
  const double analytic = w.grad()[3][1].item<double>();
  auto penalty_at = [&](double delta) {
    {
      torch::NoGradGuard no_grad;
      w[3][1] += delta;
    }
    const double value = gradient_penalty(critic, real, fake, actions, eps, weight).item<double>();
    torch::NoGradGuard no_grad;
    w[3][1] -= delta;
    return value;
  };
  const double up = penalty_at(h), down = penalty_at(-h);
  EXPECT_NEAR(analytic, (up - down) / (2 * h), 1e-6 * std::max(1.0, std::fabs(analytic)));
}

TEST(NeuralModels, SdeClipsToTheDataRangeAndProjectionCarriesTheSdeState) {
  auto ode = make_ode(2, 1, 0.1, NeuralOdeConfig{}, 41);
  NeuralSdeConfig config;
  config.projection = true;
  NeuralSde sde(ode, config);
  sde.set_clip_bounds(torch::tensor({-0.1f, -0.2f}), torch::tensor({0.1f, 0.2f}));
  auto gen = nn::make_generator(42);
  torch::NoGradGuard no_grad;
  const auto state = sde.step({torch::full({50, 2}, 5.0f), {}}, torch::zeros({50, 1}), gen);
  ASSERT_TRUE(state.latent.defined());
  EXPECT_LE(state.latent.select(1, 0).abs().max().item<float>(), 0.1f);
  EXPECT_LE(state.latent.select(1, 1).abs().max().item<float>(), 0.2f);
  EXPECT_EQ(state.obs.sizes(), (std::vector<std::int64_t>{50, 2}));
}

}  // namespace ndrl::dynamics
