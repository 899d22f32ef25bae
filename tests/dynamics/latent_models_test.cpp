// L-ODE and L-SDE (mujoco-pipeline.md §3.3, §3.4, §3.7, §4): parameter counts, input orders,
// the ELBO's terms, filtering, the SDE's noise, checkpoints, and a known-answer learning
// problem where a latent state is needed (a damped oscillator seen by its position only).
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "ndrl/dynamics/critic.hpp"
#include "ndrl/dynamics/latent_ode.hpp"
#include "ndrl/dynamics/latent_sde.hpp"
#include "ndrl/dynamics/neural_ode.hpp"
#include "ndrl/nn/fused.hpp"
#include "ndrl/nn/init.hpp"
#include "ndrl/nn/mlp.hpp"
#include "ndrl/train/elbo.hpp"
#include "ndrl/train/fit.hpp"
#include "ndrl/train/wgan.hpp"

namespace ndrl {
namespace {

using dynamics::LatentOde;
using dynamics::LatentOdeConfig;
using dynamics::LatentSde;
using dynamics::LatentSdeConfig;
using dynamics::ModelDims;
using dynamics::ModelState;

std::shared_ptr<LatentOde> make_lode(ModelDims dims, const LatentOdeConfig& config, std::uint64_t seed) {
  auto model = std::make_shared<LatentOde>(dims, config);
  auto gen = nn::make_generator(seed);
  nn::init_default(*model, gen);
  return model;
}

std::shared_ptr<LatentSde> make_lsde(std::shared_ptr<LatentOde> drift, const LatentSdeConfig& config,
                                     std::uint64_t seed) {
  auto model = std::make_shared<LatentSde>(std::move(drift), config);
  auto gen = nn::make_generator(seed);
  model->init_generator(gen);
  return model;
}

at::Tensor param(torch::nn::Module& m, const std::string& name) { return m.named_parameters()[name]; }

std::int64_t numel_sum(const std::vector<at::Tensor>& params) {
  std::int64_t n = 0;
  for (const auto& p : params) n += p.numel();
  return n;
}

at::Tensor randn(std::vector<std::int64_t> shape, at::Generator& gen) {
  return at::normal(0.0, 1.0, shape, gen, torch::kFloat);
}

// §3.7: trainable parameters for the four MuJoCo shapes, with the paper's default sizes.
TEST(LatentModels, ParameterCountsMatchSpecTable) {
  struct Row {
    const char* env;
    int S, A;
    std::int64_t lode, lsde;
  };
  const Row rows[] = {{"swimmer", 10, 2, 133283, 38418},
                      {"hopper", 12, 3, 135077, 38976},
                      {"hopper no-pos", 10, 3, 133795, 38518},
                      {"walker2d", 18, 6, 140459, 40650}};
  for (const auto& r : rows) {
    SCOPED_TRACE(r.env);
    auto lode = std::make_shared<LatentOde>(ModelDims{r.S, r.A, 0.05}, LatentOdeConfig{});
    EXPECT_EQ(nn::count_parameters(*lode), r.lode);
    LatentSde lsde(lode, LatentSdeConfig{});
    EXPECT_EQ(numel_sum(lsde.generator_parameters()), r.lsde);
    // With the drift frozen (the GAN round), g and E_sigma are all that is left to train.
    for (auto& p : lode->parameters()) p.requires_grad_(false);
    EXPECT_EQ(nn::count_parameters(lsde), r.lsde);
  }
}

// F(a, z, s) = Transform([a; z; s]) + one RK step of f_z; with f_z made constant (c), the 3/8
// rule is exact: F = W_a a + W_z z + W_s s + dt c. g reads [a; s; z].
TEST(LatentModels, StepInputOrdersAreActionLatentObsAndActionObsLatent) {
  torch::NoGradGuard no_grad;
  const double dt = 0.1;
  LatentOdeConfig cfg;
  cfg.latent_dim = 1;
  cfg.field_width = 4;
  auto lode = make_lode(ModelDims{1, 1, dt}, cfg, 1);
  param(*lode, "transform.weight").copy_(torch::tensor({{1.0f, 10.0f, 100.0f}}));  // columns a, z, s
  param(*lode, "transform.bias").fill_(0.0f);
  param(*lode, "field.linear2.weight").fill_(0.0f);
  param(*lode, "field.linear2.bias").fill_(0.5f);
  const auto a = torch::full({1, 1}, 1.0f), z = torch::full({1, 1}, 2.0f), s = torch::full({1, 1}, 3.0f);
  EXPECT_NEAR(lode->transition(a, z, s).item<double>(), 321.0 + dt * 0.5, 1e-4);
  param(*lode, "emission.weight").fill_(2.0f);
  param(*lode, "emission.bias").fill_(-1.0f);
  const auto next = lode->step({s, z}, a, c10::nullopt);
  EXPECT_NEAR(next.latent.item<double>(), 321.05, 1e-4);
  EXPECT_NEAR(next.obs.item<double>(), 2.0 * 321.05 - 1.0, 1e-3);

  // g's first layer sees only one block at a time: the block that moves g is its input slot.
  auto lsde = make_lsde(lode, LatentSdeConfig{}, 2);
  auto w0 = param(*lsde, "diffusion.linear0.weight");  // [100, A + S + L] = [100, 3]
  const auto g_at = [&](float av, float sv, float zv) {
    return lsde->diffusion(torch::full({1, 1}, av), torch::full({1, 1}, sv), torch::full({1, 1}, zv));
  };
  const char* names[] = {"action", "obs", "latent"};
  for (int slot = 0; slot < 3; ++slot) {
    SCOPED_TRACE(names[slot]);
    const auto saved = w0.clone();
    for (int c = 0; c < 3; ++c)
      if (c != slot) w0.select(1, c).zero_();
    const auto base = g_at(0.3f, 0.3f, 0.3f);
    EXPECT_FALSE(torch::equal(g_at(slot == 0 ? 1.5f : 0.3f, slot == 1 ? 1.5f : 0.3f, slot == 2 ? 1.5f : 0.3f), base));
    EXPECT_TRUE(torch::equal(g_at(slot == 0 ? 0.3f : 1.5f, slot == 1 ? 0.3f : 1.5f, slot == 2 ? 0.3f : 1.5f), base));
    w0.copy_(saved);
  }
}

// The planner's steps (no gradients, K = 1700 and a single row, hopper's sizes) run the transform,
// the field, g and both emissions as fused layers; LibTorch's own layers (gradients on) compute the
// same steps up to float32 reassociation.
TEST(LatentModels, StepsWithoutGradientsEqualLibTorchLayers) {
  const ModelDims dims{12, 3, 0.05};
  auto lode = make_lode(dims, LatentOdeConfig{}, 50);
  auto lsde = make_lsde(lode, LatentSdeConfig{}, 51);
  auto data_gen = nn::make_generator(52);
  for (const std::int64_t batch : {std::int64_t{1700}, std::int64_t{1}}) {
    SCOPED_TRACE(batch);
    const auto obs = randn({batch, 12}, data_gen), act = randn({batch, 3}, data_gen);
    const auto z = randn({batch, LatentOdeConfig{}.latent_dim}, data_gen);
    std::vector<ModelState> reference;  // L-ODE step, L-SDE step without and with noise
    for (int k = 0; k < 3; ++k) {
      auto gen = nn::make_generator(53);
      auto& model = k == 0 ? static_cast<dynamics::TransitionModel&>(*lode) : *lsde;
      reference.push_back(model.step({obs, z}, act, k == 2 ? c10::optional<at::Generator>(gen) : c10::nullopt));
    }
    torch::NoGradGuard no_grad;
    if (nn::fused_inference_enabled()) EXPECT_TRUE(nn::runs_fused(obs));
    for (int k = 0; k < 3; ++k) {
      SCOPED_TRACE(k);
      auto gen = nn::make_generator(53);
      auto& model = k == 0 ? static_cast<dynamics::TransitionModel&>(*lode) : *lsde;
      const auto got = model.step({obs, z}, act, k == 2 ? c10::optional<at::Generator>(gen) : c10::nullopt);
      EXPECT_TRUE(torch::allclose(got.latent, reference[k].latent.detach(), 1e-4, 1e-5));
      EXPECT_TRUE(torch::allclose(got.obs, reference[k].obs.detach(), 1e-4, 1e-5));
    }
    // The test can fail: the noisy L-SDE step is not the noiseless one.
    EXPECT_FALSE(torch::allclose(reference[2].latent, reference[1].latent, 1e-4, 1e-5));
  }
}

// KL(N(mu, sigma^2) || N(0, 1)) = 0.5 (mu^2 + sigma^2 - 1 - log sigma^2) per entry, summed.
TEST(LatentModels, KlTermMatchesHandComputation) {
  const auto mu = torch::tensor({{0.5f, -1.0f}, {0.0f, 2.0f}});
  const auto logvar = torch::tensor({{0.0f, static_cast<float>(std::log(4.0))}, {-1.0f, 0.5f}});
  // 0.125 + 0.5 (1 + 4 - 1 - ln 4) + 0.5 e^-1 + 0.5 (4 + e^0.5 - 1.5)
  const double expected = 0.125 + 0.5 * (4.0 - std::log(4.0)) + 0.5 * std::exp(-1.0) + 0.5 * (2.5 + std::exp(0.5));
  EXPECT_NEAR(train::kl_standard_normal_sum(mu, logvar).item<double>(), expected, 1e-5);
  EXPECT_NEAR(expected, 3.6901531754, 1e-9);
  // Summed over the batch, not averaged: two copies of the batch give twice the KL.
  EXPECT_NEAR(train::kl_standard_normal_sum(torch::cat({mu, mu}), torch::cat({logvar, logvar})).item<double>(),
              2 * expected, 1e-5);
  EXPECT_EQ(train::kl_standard_normal_sum(torch::zeros({3, 4}), torch::zeros({3, 4})).item<double>(), 0.0);
}

// A model whose step copies the fed observation (z' = s, s_hat = z') predicts o_n for o_{n+1}
// under teacher forcing, and o_0 forever when it runs free: two different hand answers.
TEST(LatentModels, ElboTeacherForcesAndValidationRunsFreeFromPrior) {
  LatentOdeConfig cfg;
  cfg.latent_dim = 1;
  cfg.encoder_hidden = 8;
  cfg.field_width = 4;
  cfg.kl_weight = 0.99;
  auto lode = make_lode(ModelDims{1, 1, 0.1}, cfg, 3);
  {
    torch::NoGradGuard no_grad;
    param(*lode, "transform.weight").copy_(torch::tensor({{0.0f, 0.0f, 1.0f}}));
    param(*lode, "transform.bias").zero_();
    param(*lode, "field.linear2.weight").zero_();
    param(*lode, "field.linear2.bias").zero_();
    param(*lode, "emission.weight").fill_(1.0f);
    param(*lode, "emission.bias").zero_();
  }
  const auto obs = torch::tensor({1.0f, 2.0f, 4.0f, 7.0f, -1.0f, 0.0f, 3.0f, 3.0f}).reshape({2, 4, 1});  // [B=2, T=4, 1]
  const train::WindowSet batch{obs, torch::zeros({2, 4, 1})};
  // teacher forced: diffs o_{n+1} - o_n = (1, 2, 3) and (1, 3, 0); free: o_n - o_0 = (1, 3, 6), (1, 4, 4)
  const double teacher = (1 + 4 + 9 + 1 + 9 + 0) / 6.0;
  const double free_running = (1 + 9 + 36 + 1 + 16 + 16) / 6.0;

  auto gen = nn::make_generator(11);
  const auto terms = train::elbo_terms(*lode, batch, gen);
  EXPECT_NEAR(terms.reconstruction.item<double>(), teacher, 1e-5);
  const auto [mu, logvar] = lode->encode(obs, batch.actions);
  EXPECT_NEAR(terms.kl.item<double>(), train::kl_standard_normal_sum(mu, logvar).item<double>(), 1e-6);
  EXPECT_GT(terms.kl.item<double>(), 0.0);
  EXPECT_NEAR(terms.loss.item<double>(), teacher + 0.99 * terms.kl.item<double>(), 1e-5);

  auto loss = train::elbo_loss(*lode, nn::make_generator(12));
  const auto trained = loss(batch, true);
  EXPECT_NEAR(trained.logged, teacher, 1e-5);  // logged: the reconstruction term only
  EXPECT_NEAR(trained.loss.item<double>(), teacher + 0.99 * terms.kl.item<double>(), 1e-5);
  EXPECT_TRUE(trained.loss.requires_grad());
  const auto validated = loss(batch, false);
  EXPECT_NEAR(validated.logged, free_running, 1e-5);
  EXPECT_NEAR(validated.loss.item<double>(), free_running, 1e-5);
}

// The encoder reads (a_i, o_i) for i = 0..T-2: the last observation and action never matter.
TEST(LatentModels, EncoderIgnoresTheLastStepOfTheWindow) {
  torch::NoGradGuard no_grad;
  LatentOdeConfig cfg;
  cfg.latent_dim = 8;
  cfg.encoder_hidden = 16;
  auto lode = make_lode(ModelDims{3, 2, 0.05}, cfg, 4);
  auto gen = nn::make_generator(5);
  const auto obs = randn({4, 6, 3}, gen), act = randn({4, 6, 2}, gen);
  const auto [mu, logvar] = lode->encode(obs, act);
  EXPECT_EQ(mu.sizes(), (std::vector<std::int64_t>{4, 8}));
  auto obs2 = obs.clone(), act2 = act.clone();
  obs2.select(1, 5).add_(10.0f);
  act2.select(1, 5).add_(10.0f);
  const auto [mu2, logvar2] = lode->encode(obs2, act2);
  EXPECT_TRUE(torch::equal(mu, mu2));
  EXPECT_TRUE(torch::equal(logvar, logvar2));
  obs2.select(1, 4).add_(1.0f);
  EXPECT_FALSE(torch::equal(lode->encode(obs2, act2).first, mu));
}

// §4 and §11 item 16: the L-SDE filters with the L-ODE's deterministic step and the real
// observation; neither its noise, nor E_sigma, nor any global RNG state enters.
TEST(LatentModels, SdeFilterIsTheDeterministicLatentOdeStep) {
  torch::NoGradGuard no_grad;
  const ModelDims dims{5, 2, 0.05};
  auto lode = make_lode(dims, LatentOdeConfig{}, 6);
  auto lsde = make_lsde(lode, LatentSdeConfig{}, 7);
  auto gen = nn::make_generator(8);
  const auto obs = randn({16, 5}, gen), real = randn({16, 5}, gen), act = randn({16, 2}, gen);
  const ModelState state = lsde->init(obs, gen);
  ASSERT_TRUE(state.latent.defined());

  const auto expected_z = lode->transition(act, state.latent, obs);
  torch::manual_seed(1);
  const auto f1 = lsde->filter(state, real, act);
  torch::manual_seed(2);
  const auto f2 = lsde->filter(state, real, act);
  EXPECT_TRUE(torch::equal(f1.latent, expected_z));
  EXPECT_TRUE(torch::equal(f2.latent, expected_z));
  EXPECT_TRUE(torch::equal(f1.obs, real));
  const auto ode_filtered = lode->filter(state, real, act);
  EXPECT_TRUE(torch::equal(f1.latent, ode_filtered.latent));
  EXPECT_TRUE(torch::equal(f1.latent, lode->step(state, act, c10::nullopt).latent));

  // The SDE's own step is not the filter: its noise moves z, and E_sigma is not E.
  auto g2 = nn::make_generator(9);
  const auto stepped = lsde->step(state, act, g2);
  EXPECT_GT((stepped.latent - expected_z).abs().max().item<double>(), 1e-3);
  EXPECT_GT((lsde->emit(expected_z) - lode->emit(expected_z)).abs().max().item<double>(), 1e-3);
}

// Without a generator every step is deterministic; with one the L-SDE's latent spreads by
// g(a, s, z) sqrt(dt) eps with ONE eps per sample (scalar noise), or one per dim (diagonal).
TEST(LatentModels, SdeNoiseIsScalarPerSampleAndScaledByDiffusion) {
  torch::NoGradGuard no_grad;
  const ModelDims dims{4, 2, 0.05};
  LatentOdeConfig ode_cfg;
  ode_cfg.latent_dim = 16;
  auto lode = make_lode(dims, ode_cfg, 10);
  auto lsde = make_lsde(lode, LatentSdeConfig{}, 11);
  auto gen = nn::make_generator(12);
  const int B = 4000;
  const auto obs = randn({1, 4}, gen).expand({B, 4}).contiguous();
  const auto act = randn({1, 2}, gen).expand({B, 2}).contiguous();
  const ModelState state{obs, randn({1, 16}, gen).expand({B, 16}).contiguous()};

  const auto det1 = lsde->step(state, act, c10::nullopt), det2 = lsde->step(state, act, c10::nullopt);
  EXPECT_TRUE(torch::equal(det1.latent, det2.latent));
  EXPECT_TRUE(torch::equal(det1.obs, det2.obs));
  EXPECT_TRUE(torch::equal(det1.latent, lode->transition(act, state.latent, obs)));
  auto g_ode = nn::make_generator(13);
  EXPECT_TRUE(torch::equal(lode->step(state, act, g_ode).latent, lode->step(state, act, c10::nullopt).latent));

  const auto noisy = lsde->step(state, act, gen);
  EXPECT_GT(noisy.latent.var(0).min().item<double>(), 0.0);
  EXPECT_GT(noisy.obs.var(0).min().item<double>(), 0.0);
  const auto delta = noisy.latent - det1.latent;           // [B, L]
  const auto g = lsde->diffusion(act, obs, state.latent);  // [B, L], rows equal
  // Scalar noise: delta_b = c_b g_b; c_b / sqrt(dt) is the N(0, 1) draw.
  const auto c = (delta * g).sum(1, true) / (g * g).sum(1, true);  // [B, 1]
  EXPECT_LT((delta - c * g).abs().max().item<double>(), 1e-4);
  const auto eps = c / std::sqrt(dims.dt_s);
  EXPECT_NEAR(eps.mean().item<double>(), 0.0, 0.1);   // sd of the mean 0.016
  EXPECT_NEAR(eps.var().item<double>(), 1.0, 0.15);   // sd of the variance 0.022

  LatentSdeConfig diag_cfg;
  diag_cfg.noise = dynamics::SdeNoise::diagonal;
  auto diag = make_lsde(lode, diag_cfg, 11);
  const auto d_delta = diag->step(state, act, gen).latent - det1.latent;
  const auto d_c = (d_delta * g).sum(1, true) / (g * g).sum(1, true);
  const double residual = (d_delta - d_c * g).pow(2).mean().item<double>() / d_delta.pow(2).mean().item<double>();
  EXPECT_GT(residual, 0.5);  // about 1 - 1/L for independent dims
  const auto d_eps = d_delta / (g * std::sqrt(dims.dt_s));
  EXPECT_NEAR(d_eps.var(0).mean().item<double>(), 1.0, 0.15);
  const auto e0 = d_eps.select(1, 0), e1 = d_eps.select(1, 1);
  const double corr = ((e0 - e0.mean()) * (e1 - e1.mean())).mean().item<double>() /
                      std::sqrt(e0.var(false).item<double>() * e1.var(false).item<double>());
  EXPECT_LT(std::abs(corr), 0.1);
}

// Clip bounds: identity until set, then the emitted observation is clamped per feature.
TEST(LatentModels, SdeClipsEmittedObservationsOnceBoundsAreSet) {
  torch::NoGradGuard no_grad;
  const ModelDims dims{3, 1, 0.05};
  LatentOdeConfig cfg;
  cfg.latent_dim = 8;
  auto lsde = make_lsde(make_lode(dims, cfg, 14), LatentSdeConfig{}, 15);
  auto gen = nn::make_generator(16);
  const auto obs = randn({64, 3}, gen) * 5, act = randn({64, 1}, gen);
  const ModelState state{obs, randn({64, 8}, gen) * 5};
  const auto free = lsde->step(state, act, c10::nullopt);
  EXPECT_TRUE(torch::equal(free.obs, lsde->emit(free.latent)));
  const auto low = torch::tensor({-0.1f, -0.2f, -0.3f}), high = torch::tensor({0.1f, 0.2f, 0.3f});
  lsde->set_clip_bounds(low, high);
  const auto clipped = lsde->step(state, act, c10::nullopt);
  EXPECT_TRUE(torch::equal(clipped.obs, torch::max(torch::min(free.obs, high), low)));
  EXPECT_TRUE(torch::equal(clipped.latent, free.latent));  // z itself is not clipped
}

// Saving to an archive and loading into a fresh instance reproduces every output bit for bit,
// the drift, standardizer and clip bounds included.
TEST(LatentModels, CheckpointRoundTripIsBitExact) {
  const ModelDims dims{5, 2, 0.05};
  LatentOdeConfig cfg;
  cfg.latent_dim = 32;
  cfg.encoder_hidden = 32;
  auto lsde = make_lsde(make_lode(dims, cfg, 20), LatentSdeConfig{}, 21);
  lsde->set_clip_bounds(torch::full({5}, -2.0f), torch::full({5}, 2.0f));
  auto s = nn::Standardizer::identity(5, 2);
  s.obs_mean = torch::arange(5, torch::kFloat);
  s.obs_std = torch::full({5}, 3.0f);
  lsde->set_standardizer(s);

  std::stringstream stream;
  {
    torch::serialize::OutputArchive archive;
    lsde->save(archive);
    archive.save_to(stream);
  }
  auto fresh = make_lsde(make_lode(dims, cfg, 30), LatentSdeConfig{}, 31);
  {
    torch::serialize::InputArchive archive;
    archive.load_from(stream);
    fresh->load(archive);
  }
  torch::NoGradGuard no_grad;
  auto data_gen = nn::make_generator(22);
  const auto obs = randn({8, 6, 5}, data_gen), act = randn({8, 6, 2}, data_gen);
  auto g1 = nn::make_generator(23), g2 = nn::make_generator(23);
  EXPECT_TRUE(torch::equal(lsde->rollout(obs.select(1, 0), act, 6, g1), fresh->rollout(obs.select(1, 0), act, 6, g2)));
  const auto [mu1, lv1] = lsde->drift_model()->encode(obs, act);
  const auto [mu2, lv2] = fresh->drift_model()->encode(obs, act);
  EXPECT_TRUE(torch::equal(mu1, mu2));
  EXPECT_TRUE(torch::equal(lv1, lv2));
  EXPECT_TRUE(torch::equal(fresh->standardizer().obs_mean, s.obs_mean));
  // The test can fail: a differently seeded model gives other outputs.
  auto other = make_lsde(make_lode(dims, cfg, 30), LatentSdeConfig{}, 31);
  auto g3 = nn::make_generator(23), g4 = nn::make_generator(23);
  EXPECT_FALSE(torch::equal(lsde->rollout(obs.select(1, 0), act, 6, g3), other->rollout(obs.select(1, 0), act, 6, g4)));

  // The L-ODE on its own round-trips too.
  std::stringstream ode_stream;
  {
    torch::serialize::OutputArchive archive;
    lsde->drift_model()->save(archive);
    archive.save_to(ode_stream);
  }
  auto fresh_ode = make_lode(dims, cfg, 40);
  {
    torch::serialize::InputArchive archive;
    archive.load_from(ode_stream);
    fresh_ode->load(archive);
  }
  auto g5 = nn::make_generator(24), g6 = nn::make_generator(24);
  EXPECT_TRUE(torch::equal(lsde->drift_model()->rollout(obs.select(1, 0), act, 6, g5),
                           fresh_ode->rollout(obs.select(1, 0), act, 6, g6)));
}

// The GAN round (§3.6) with the drift frozen: train_wgan's rollouts (prior z0, own feedback)
// train g and E_sigma through the frozen L-ODE step, and leave the drift untouched.
TEST(LatentModels, WganRoundTrainsOnlyDiffusionAndSdeEmission) {
  const ModelDims dims{3, 2, 0.05};
  LatentOdeConfig cfg;
  cfg.latent_dim = 16;
  cfg.encoder_hidden = 16;
  auto lode = make_lode(dims, cfg, 50);
  auto lsde = make_lsde(lode, LatentSdeConfig{}, 51);
  for (auto& p : lode->parameters()) p.requires_grad_(false);
  dynamics::WganCritic critic(3, 2, 10, dynamics::CriticConfig{});
  auto init_gen = nn::make_generator(52);
  nn::init_default(*critic, init_gen);
  train::WganConfig wcfg;
  wcfg.batch = 32;
  torch::optim::Adam g_opt(lsde->generator_parameters(), torch::optim::AdamOptions(wcfg.generator_lr).betas({0.0, 0.9}));
  torch::optim::Adam d_opt(critic->parameters(), torch::optim::AdamOptions(wcfg.critic_lr).betas({0.0, 0.9}));
  auto data_gen = nn::make_generator(53);
  const train::WindowSet data{randn({64, 10, 3}, data_gen), randn({64, 10, 2}, data_gen)};
  const auto source = [&](int batch) { return data.slice(0, batch); };

  std::vector<at::Tensor> drift_before, gen_before;
  for (const auto& p : lode->parameters()) drift_before.push_back(p.detach().clone());
  for (const auto& p : lsde->generator_parameters()) gen_before.push_back(p.detach().clone());
  auto gen = nn::make_generator(54);
  const auto report = train::train_wgan(*lsde, critic, g_opt, d_opt, source, 3, wcfg, gen, nullptr, "lsde_gan");
  EXPECT_EQ(report.iterations, 3);
  EXPECT_TRUE(std::isfinite(report.generator_loss));
  const auto drift_after = lode->parameters();
  for (std::size_t i = 0; i < drift_before.size(); ++i) EXPECT_TRUE(torch::equal(drift_after[i], drift_before[i]));
  const auto gen_after = lsde->generator_parameters();
  for (std::size_t i = 0; i < gen_before.size(); ++i)
    EXPECT_FALSE(torch::equal(gen_after[i], gen_before[i])) << "generator parameter " << i << " did not train";
}

// ---------------------------------------------------------------------------------------------
// Known answer: a damped, driven oscillator x'' = -w^2 x - 2 zeta w x' + b u observed by its
// position alone (S = 1). Position does not determine the state, velocity is hidden: an N-ODE
// ds/dt = f(u, x) must predict from x alone and cannot tell a mass passing x at speed from one
// turning round there; a latent model that has filtered a few observations can.

struct Oscillator {
  double w = M_PI;  // 0.5 Hz: a 20-step window of dt = 0.1 s covers one period
  double zeta = 0.1;
  double b = 2.0;
  double dt = 0.1;
};

// Exact zero-order-hold discretisation (matrix exponential of the augmented system); windows of
// positions [N, T, 1] under uniform random controls [N, T, 1], starts x ~ U(-1, 1), v ~ U(-w, w).
train::WindowSet oscillator_windows(const Oscillator& o, int n, int T, at::Generator& gen) {
  const auto aug = torch::tensor({0.0, 1.0, 0.0, -o.w * o.w, -2 * o.zeta * o.w, o.b, 0.0, 0.0, 0.0}, torch::kDouble)
                       .reshape({3, 3});
  const auto phi = torch::matrix_exp(aug * o.dt);
  const auto Ad = phi.slice(0, 0, 2).slice(1, 0, 2), Bd = phi.slice(0, 0, 2).select(1, 2);
  auto x = at::rand({n, 2}, gen, torch::kDouble) * 2 - 1;
  x.select(1, 1).mul_(o.w);
  const auto u = at::rand({n, T, 1}, gen, torch::kDouble) * 2 - 1;
  std::vector<at::Tensor> pos;
  for (int t = 0; t < T; ++t) {
    pos.push_back(x.slice(1, 0, 1));
    x = x.matmul(Ad.t()) + u.select(1, t) * Bd;
  }
  return {torch::stack(pos, 1).to(torch::kFloat), u.to(torch::kFloat)};
}

TEST(LatentModels, LatentOdeBeatsNeuralOdeOnPositionOnlyOscillator) {
  const auto t_start = std::chrono::steady_clock::now();
  const Oscillator osc;
  const int T = 20, k = 10, H = T - k;  // filter through o_0..o_k, then predict o_{k+1..T} open loop
  auto data_gen = nn::make_generator(100);
  const auto train_set = oscillator_windows(osc, 256, T, data_gen);
  const auto val_set = oscillator_windows(osc, 64, T, data_gen);
  const auto test_set = oscillator_windows(osc, 512, T + 1, data_gen);
  const ModelDims dims{1, 1, osc.dt};

  train::FitConfig fit;
  fit.batch = 64;
  fit.max_epochs = 40;  // 160 Adam steps each
  fit.early_stopping = false;

  LatentOdeConfig lcfg;
  lcfg.latent_dim = 16;
  lcfg.encoder_hidden = 32;
  lcfg.field_width = 32;
  auto lode = make_lode(dims, lcfg, 101);
  {
    torch::optim::Adam opt(lode->parameters(), torch::optim::AdamOptions(3e-3));
    auto gen = nn::make_generator(102);
    train::fit_windows(*lode, opt, train::elbo_loss(*lode, nn::make_generator(103)), train_set, val_set, fit, 1000,
                       gen, nullptr, "lode");
  }
  dynamics::NeuralOdeConfig ncfg;
  ncfg.width = 64;
  ncfg.n_hidden = 2;
  auto node = std::make_shared<dynamics::NeuralOde>(dims, ncfg);
  {
    auto init_gen = nn::make_generator(104);
    nn::init_default(*node, init_gen);
    torch::optim::Adam opt(node->parameters(), torch::optim::AdamOptions(3e-3));
    auto gen = nn::make_generator(105);
    train::fit_windows(*node, opt, train::rollout_mse_loss(*node), train_set, val_set, fit, 1000, gen, nullptr, "node");
  }
  const double train_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();

  torch::NoGradGuard no_grad;
  const auto target = test_set.obs.slice(1, k + 1, k + H + 1);  // [N, H, 1]
  auto filter_gen = nn::make_generator(106);
  ModelState state = lode->init(test_set.obs.select(1, 0), filter_gen);
  for (int t = 0; t < k; ++t) state = lode->filter(state, test_set.obs.select(1, t + 1), test_set.actions.select(1, t));
  std::vector<at::Tensor> predicted;
  for (int h = 0; h < H; ++h) {
    state = lode->step(state, test_set.actions.select(1, k + h), c10::nullopt);
    predicted.push_back(state.obs);
  }
  const double lode_mse = torch::mse_loss(torch::stack(predicted, 1), target).item<double>();
  const auto node_path = node->rollout(test_set.obs.select(1, k), test_set.actions.slice(1, k), H + 1, c10::nullopt);
  const double node_mse = torch::mse_loss(node_path.slice(1, 1), target).item<double>();
  const double hold_mse = (target - test_set.obs.slice(1, k, k + 1)).pow(2).mean().item<double>();
  std::cout << "[oscillator] open-loop MSE over " << H << " steps: L-ODE " << lode_mse << ", N-ODE " << node_mse
            << ", hold-last " << hold_mse << " (training " << train_s << " s)\n";

  // The N-ODE is a fair baseline: it learns something, beating "hold the last position".
  EXPECT_LT(node_mse, hold_mse);
  // Its 1-D state x' = f(u, x) cannot even oscillate, and x_k alone leaves v_k unknown: its
  // error stays near 0.10 whatever it is trained for (measured 0.100-0.110 over 6 data/model
  // seeds). The filtered L-ODE measured 0.0008-0.004 (ratios 0.01-0.04), and 0.16 if the filter
  // is skipped (latent drawn fresh at o_k): the margin comes from the filtered latent, and a
  // 4x requirement leaves room for seeds and platforms.
  EXPECT_LT(lode_mse, 0.25 * node_mse);
}

}  // namespace
}  // namespace ndrl
