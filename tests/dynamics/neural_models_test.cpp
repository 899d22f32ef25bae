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
// fitted first learns the mean flow, the WGAN-GP then fits the diffusion. Every weight comes
// from generators seeded base, base + 1 and base + 2.
struct OuFit {
  double std_1s_ratio = 0, stationary_ratio = 0;  // sampled std / exact, after 1 s and after 6 s
  double ode_spread = 0, ode_from_one = 0;        // the ODE alone: its std after 6 s; s(1 s) from s0 = 1
};
OuFit fit_ou_sde(int base, int drift_epochs, double generator_lr, double generator_ema) {
  const double theta = 1.0, sigma = 0.8, dt = 0.1;
  const double stationary = sigma / std::sqrt(2 * theta);  // 0.566
  auto gen = nn::make_generator(base);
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
  auto ode = make_ode(1, 1, dt, ode_config, base + 1);
  torch::optim::Adam ode_opt(ode->parameters(), torch::optim::AdamOptions(3e-3));
  train::FitConfig fit;
  fit.max_epochs = drift_epochs;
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
  auto init_gen = nn::make_generator(base + 2);
  sde.init_generator(init_gen);  // the drift is trained above
  nn::init_default(*critic, init_gen);
  train::WganConfig wgan;
  wgan.batch = 128;
  wgan.critic_lr = 2e-4;
  wgan.generator_lr = generator_lr;
  wgan.generator_ema = generator_ema;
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
  const double exact_1s = stationary * std::sqrt(1 - std::exp(-2 * theta * 1.0));  // 0.526
  OuFit r;
  r.std_1s_ratio = paths.select(1, 10).std().item<double>() / exact_1s;
  r.stationary_ratio = paths.select(1, 59).std().item<double>() / stationary;
  r.ode_spread = sde.rollout(start, actions, 60, c10::nullopt).select(1, 59).std().item<double>();
  r.ode_from_one = ode->rollout(torch::ones({1, 1}), actions.slice(0, 0, 1), 11, c10::nullopt)[0][10][0].item<double>();
  return r;
}

// Sampled paths have the exact std after 1 s (the training windows' span) and reach the
// stationary std sigma / sqrt(2 theta), both within 15%; the ODE alone has no spread and decays
// like exp(-theta t). Over 10 seed triples (21, 31, ..., 111) this set-up gave stationary std /
// exact in 0.89-1.08.
TEST(NeuralModels, NeuralSdeLearnsTheOuDiffusionByWganGp) {
  const OuFit r = fit_ou_sde(21, 40, 2e-4, 0.0);
  EXPECT_NEAR(r.std_1s_ratio, 1.0, 0.15) << "SDE std after 1 s / exact";
  EXPECT_NEAR(r.stationary_ratio, 1.0, 0.15) << "SDE stationary std / exact";
  EXPECT_LT(r.ode_spread, 1e-6);
  EXPECT_NEAR(r.ode_from_one, std::exp(-1.0), 0.1);
}

// With the generator's learning rate at 4x the critic's (the paper's ratio is 10x) and 15 drift
// epochs, the last iterate oscillates: over seeds 21, 31, ..., 81 its stationary std / exact was
// 0.96-1.34 (1.34 at seed 61, the one here). The moving average of the iterates
// (generator_ema 0.99, about the last 100 of 1,500) gave 0.97-1.11 over the same seeds, 1.07
// here; 0.999 averaged in too many early iterates (0.73-0.84).
TEST(NeuralModels, WganGeneratorEmaSteadiesTheOuDiffusionAtAFastGenerator) {
  const OuFit r = fit_ou_sde(61, 15, 8e-4, 0.99);
  EXPECT_NEAR(r.std_1s_ratio, 1.0, 0.15) << "SDE std after 1 s / exact";
  EXPECT_NEAR(r.stationary_ratio, 1.0, 0.15) << "SDE stationary std / exact";
}

// generator_ema: the training trajectory is the one without it (same critic, same last
// generator iterate), and the generator ends as the exponential moving average of its
// iterates, recomputed here from the iterates the hook sees.
TEST(NeuralModels, WganGeneratorEmaIsTheMovingAverageOfTheIterates) {
  const double decay = 0.8;
  const int iterations = 25;
  auto run = [&](double ema, std::vector<at::Tensor>* iterates) {
    NeuralOdeConfig ode_config;
    ode_config.width = 8;
    ode_config.n_hidden = 1;
    auto ode = make_ode(2, 1, 0.1, ode_config, 41);
    for (auto& p : ode->parameters()) p.requires_grad_(false);
    NeuralSdeConfig sde_config;
    sde_config.width = 8;
    sde_config.clip = false;
    auto sde = std::make_shared<NeuralSde>(ode, sde_config);
    CriticConfig critic_config;
    critic_config.hidden = {16};
    WganCritic critic(2, 1, 4, critic_config);
    auto init_gen = nn::make_generator(42);
    sde->init_generator(init_gen);
    nn::init_default(*critic, init_gen);
    train::WganConfig wgan;
    wgan.batch = 16;
    wgan.generator_ema = ema;
    torch::optim::Adam g_opt(sde->generator_parameters(), torch::optim::AdamOptions(1e-2).betas({0.0, 0.9}));
    torch::optim::Adam d_opt(critic->parameters(), torch::optim::AdamOptions(1e-2).betas({0.0, 0.9}));
    auto gen = nn::make_generator(43);
    const train::WindowSet data{at::normal(0.0, 1.0, {64, 4, 2}, gen), torch::zeros({64, 4, 1})};
    const auto flat = [&] {
      std::vector<at::Tensor> parts;
      for (const auto& p : sde->generator_parameters()) parts.push_back(p.detach().flatten());
      return torch::cat(parts);
    };
    if (iterates) iterates->push_back(flat());
    train::train_wgan(*sde, critic, g_opt, d_opt, train::reshuffled_batches(data, gen), iterations, wgan, gen, nullptr,
                      "gan", 0, 10, [&](int) {
                        if (iterates) iterates->push_back(flat());
                      });
    std::vector<at::Tensor> critic_params;
    for (const auto& p : critic->parameters()) critic_params.push_back(p.detach().clone().flatten());
    return std::make_pair(flat(), torch::cat(critic_params));
  };
  std::vector<at::Tensor> iterates;
  const auto [ema_generator, ema_critic] = run(decay, &iterates);
  const auto [last_generator, last_critic] = run(0.0, nullptr);
  ASSERT_EQ(iterates.size(), static_cast<std::size_t>(iterations + 1));
  EXPECT_TRUE(torch::equal(iterates.back(), last_generator)) << "the average changed the trajectory";
  EXPECT_TRUE(torch::equal(ema_critic, last_critic));
  auto expected = iterates[0].to(torch::kDouble);
  for (std::size_t k = 1; k < iterates.size(); ++k)
    expected = decay * expected + (1 - decay) * iterates[k].to(torch::kDouble);
  EXPECT_LT((ema_generator.to(torch::kDouble) - expected).abs().max().item<double>(), 1e-5);
  // and it is not the last iterate
  EXPECT_GT((ema_generator - last_generator).abs().max().item<double>(), 1e-3);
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
