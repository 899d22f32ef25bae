#include "ndrl/dynamics/gaussian_ensemble.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/metrics.hpp"
#include "ndrl/nn/checkpoint.hpp"
#include "ndrl/nn/fused.hpp"
#include "ndrl/nn/init.hpp"
#include "ndrl/nn/mlp.hpp"
#include "ndrl/train/ensemble_fit.hpp"

namespace ndrl::dynamics {
namespace {

using train::EnsembleFitConfig;
using train::EnsembleStopper;
using train::EnsembleTrainer;

// A small ensemble for tests that check behaviour, not size.
EnsembleConfig small_config(std::vector<int> hidden = {32, 32}) {
  EnsembleConfig c;
  c.hidden = std::move(hidden);
  c.weight_decay.assign(c.hidden.size() + 1, 1e-5);
  return c;
}

// The soft bounds worked in double, independently of the model's tensors.
double softplus(double z) { return z > 30.0 ? z : std::log1p(std::exp(z)); }
double bounded(double raw, double max_lv, double min_lv) {
  const double upper = max_lv - softplus(max_lv - raw);
  return min_lv + softplus(upper - min_lv);
}

// The ensemble's forward pass written out member by member (no batched products), in double.
struct Reference {
  torch::Tensor mean, logvar;  // [E, B, D] double
};
Reference per_member_forward(const GaussianEnsemble& model, const torch::Tensor& obs, const torch::Tensor& act) {
  const auto cfg = model.config();
  const auto x = ((torch::cat({obs, act}, 1).to(torch::kFloat64) - model.input_mean().to(torch::kFloat64)) /
                  model.input_std().to(torch::kFloat64));
  const std::int64_t d = model.output_dim();
  std::vector<torch::Tensor> means, logvars;
  for (int e = 0; e < model.members(); ++e) {
    auto h = x;
    for (int l = 0; l < model.n_layers(); ++l) {
      h = torch::matmul(h, model.weights()[l][e].to(torch::kFloat64)) + model.biases()[l][e].to(torch::kFloat64);
      if (l + 1 < model.n_layers()) h = h * torch::sigmoid(h);
    }
    auto raw = h.slice(1, d, 2 * d).contiguous();
    auto lv = torch::empty_like(raw);
    auto* r = raw.data_ptr<double>();
    auto* out = lv.data_ptr<double>();
    for (std::int64_t i = 0; i < raw.numel(); ++i) out[i] = bounded(r[i], cfg.max_logvar, cfg.min_logvar);
    means.push_back(h.slice(1, 0, d));
    logvars.push_back(lv);
  }
  return {torch::stack(means), torch::stack(logvars)};
}

double max_abs_diff(const torch::Tensor& a, const torch::Tensor& b) {
  return (a.to(torch::kFloat64) - b.to(torch::kFloat64)).abs().max().item<double>();
}

// --- (1) parameter counts of mujoco-pipeline.md §3.7 -------------------------------------

TEST(GaussianEnsemble, TrainableParameterCountsMatchTheSpecTable) {
  struct Row {
    int s, a;
    std::int64_t expected;
  };
  // swimmer, hopper, hopper no-pos, walker2d
  const Row rows[] = {{10, 2, 893354}, {12, 3, 903182}, {10, 3, 894754}, {18, 6, 932666}};
  auto gen = nn::make_generator(0);
  for (const auto& row : rows) {
    GaussianEnsemble frozen({row.s, row.a, 0.0}, EnsembleConfig{}, gen);
    EXPECT_EQ(nn::count_parameters(frozen), row.expected) << "S=" << row.s << " A=" << row.a;
    // The table counts weights and biases only: learnable bounds add 2 * (1 + S).
    EnsembleConfig learnable;
    learnable.learnable_bounds = true;
    GaussianEnsemble learned({row.s, row.a, 0.0}, learnable, gen);
    EXPECT_EQ(nn::count_parameters(learned), row.expected + 2 * (1 + row.s));
  }
}

TEST(GaussianEnsemble, FrozenBoundsScalerAndElitesAreBuffers) {
  auto gen = nn::make_generator(0);
  GaussianEnsemble model({3, 1, 0.0}, small_config(), gen);
  std::set<std::string> buffers;
  for (const auto& item : model.named_buffers()) buffers.insert(item.key());
  for (const char* name : {"max_logvar", "min_logvar", "input_mean", "input_std", "elite_index"})
    EXPECT_TRUE(buffers.count(name)) << name;
  EXPECT_EQ(model.parameters().size(), 6u);  // 3 layers x (weight, bias)
}

// --- initialisation -----------------------------------------------------------------------

TEST(GaussianEnsemble, InitIsNormalWithHalfInverseRootFanInAndTruncatesOnlyWhenAsked) {
  auto gen = nn::make_generator(3);
  EnsembleConfig cfg;  // 4 x 200 hidden: 7 * 200 * 200 = 280,000 values per hidden layer
  GaussianEnsemble plain({12, 3, 0.0}, cfg, gen);
  cfg.truncated_init = true;
  GaussianEnsemble truncated({12, 3, 0.0}, cfg, gen);
  const double sigma = 1.0 / (2.0 * std::sqrt(200.0));
  const auto& w = plain.weights()[1];
  const double n = static_cast<double>(w.numel());
  // Sample std of n normals: relative sd sqrt(1 / (2n)) ~ 0.13%; allow 1%.
  EXPECT_NEAR(w.std().item<double>(), sigma, 0.01 * sigma);
  // P(|z| > 2) = 4.55%: binomial sd sqrt(n p (1 - p)) ~ 110 of 12,740; allow 5 sd.
  const double beyond = (w.abs() > 2.0 * sigma).sum().item<double>();
  EXPECT_NEAR(beyond, 0.0455 * n, 5.0 * std::sqrt(n * 0.0455 * 0.9545));
  for (int l = 0; l < truncated.n_layers(); ++l) {
    const double s = 1.0 / (2.0 * std::sqrt(static_cast<double>(truncated.weights()[l].size(1))));
    EXPECT_LE(truncated.weights()[l].abs().max().item<double>(), 2.0 * s) << "layer " << l;
    EXPECT_EQ(truncated.biases()[l].abs().max().item<double>(), 0.0);
  }
  // Truncated at 2 sigma, the std shrinks to 0.880 sigma.
  EXPECT_NEAR(truncated.weights()[1].std().item<double>(), 0.880 * sigma, 0.01 * sigma);
}

// --- (5) batched forward against a per-member loop ----------------------------------------

TEST(GaussianEnsemble, BatchedForwardEqualsPerMemberLoop) {
  for (int chunk : {0, 5}) {
    auto gen = nn::make_generator(5);
    auto cfg = small_config({16, 24, 8});
    cfg.inference_chunk = chunk;  // whole, and in chunks of 5 rows (the last one partial)
    GaussianEnsemble model({4, 2, 0.0}, cfg, gen);
    {
      torch::NoGradGuard no_grad;  // non-zero biases, so they are checked too
      for (const auto& b : model.biases()) b.normal_(0.0, 0.3, gen);
    }
    const auto obs = torch::randn({37, 4}, gen) * 3.0 + 1.0;
    const auto act = torch::rand({37, 2}, gen) * 2.0 - 1.0;
    model.fit_input_scaler(torch::cat({obs, act}, 1));
    torch::NoGradGuard no_grad;
    const auto batched = model.predict_all(obs, act);
    const auto ref = per_member_forward(model, obs, act);
    ASSERT_EQ(batched.mean.sizes(), (std::vector<std::int64_t>{7, 37, 5}));
    EXPECT_LT(max_abs_diff(batched.mean, ref.mean), 1e-5);
    EXPECT_LT(max_abs_diff(batched.logvar, ref.logvar), 1e-5);

    // One batch per member ([E, B, in]) gives member e the result of its own rows.
    const auto per_member_obs = torch::randn({7, 11, 4}, gen);
    const auto per_member_act = torch::randn({7, 11, 2}, gen);
    const auto scaled = model.scale_inputs(torch::cat({per_member_obs, per_member_act}, 2));
    const auto own = model.forward_scaled(scaled);
    for (int e = 0; e < 7; ++e) {
      const auto r = per_member_forward(model, per_member_obs[e], per_member_act[e]);
      EXPECT_LT(max_abs_diff(own.mean[e], r.mean[e]), 1e-5) << "member " << e;
    }
  }
}

TEST(GaussianEnsemble, RowsThroughTheirOwnMemberMatchTheFullPrediction) {
  auto gen = nn::make_generator(6);
  for (int chunk : {0, 7}) {
    auto cfg = small_config();
    cfg.inference_chunk = chunk;
    GaussianEnsemble model({3, 2, 0.0}, cfg, gen);
    const auto obs = torch::randn({50, 3}, gen);
    const auto act = torch::randn({50, 2}, gen);
    // Every member, a few members only (the rest absent), and a single member.
    for (const auto& pool : {std::vector<std::int64_t>{0, 1, 2, 3, 4, 5, 6}, {2, 5}, {4}}) {
      const auto pick = torch::randint(static_cast<std::int64_t>(pool.size()), {50}, gen, torch::kLong);
      const auto member = torch::tensor(pool, torch::kLong).index_select(0, pick);
      torch::NoGradGuard no_grad;
      const auto rows = model.predict_rows(obs, act, member);
      const auto all = model.predict_all(obs, act);
      const auto idx = member.view({1, 50, 1}).expand({1, 50, 4});
      EXPECT_LT(max_abs_diff(rows.mean, all.mean.gather(0, idx).squeeze(0)), 1e-5);
      EXPECT_LT(max_abs_diff(rows.logvar, all.logvar.gather(0, idx).squeeze(0)), 1e-5);
    }
  }
}

TEST(GaussianEnsemble, PaddedGroupWidthIsAPowerOfTwoUpTo32AndAMultipleOf32Beyond) {
  for (std::int64_t rows = 1; rows <= 5000; ++rows) {
    const std::int64_t w = padded_group_width(rows);
    ASSERT_GE(w, rows) << rows;
    if (rows <= 32) {
      EXPECT_EQ(w & (w - 1), 0) << rows;  // a power of two
      EXPECT_LT(w, 2 * rows) << rows;     // the smallest one
    } else {
      EXPECT_EQ(w % 32, 0) << rows;
      EXPECT_LT(w - rows, 32) << rows;
    }
  }
  EXPECT_EQ(padded_group_width(3), 4);
  EXPECT_EQ(padded_group_width(33), 64);
  EXPECT_EQ(padded_group_width(1640), 1664);
}

// MBPO's rollouts draw one elite per row, so the largest member group changes size with every
// draw. The fused layers build one plan per batch size: the padded width keeps the sizes few.
TEST(GaussianEnsemble, EliteDrawsReuseTheFusedPlansOfAFewPaddedWidths) {
  if (!nn::fused_inference_enabled()) GTEST_SKIP() << "fused layers are off on this CPU or backend";
  auto gen = nn::make_generator(11);
  GaussianEnsemble model({3, 2, 0.0}, small_config(), gen);
  const auto obs = torch::randn({600, 3}, gen);
  const auto act = torch::randn({600, 2}, gen);
  torch::NoGradGuard no_grad;
  std::set<std::int64_t> widths;  // the padded widths the 40 draws need, computed independently
  for (int call = 0; call < 40; ++call) {
    const auto s = model.sample_elite_gaussian(obs, act, gen);
    const auto counts = torch::bincount(s.member, {}, model.members());
    widths.insert(padded_group_width(counts.max().item<std::int64_t>()));
  }
  // Each elite builds one plan per padded width it ran at: at most elites x widths, where one
  // plan per call and member (the unpadded sizes) would be 200.
  EXPECT_LE(static_cast<std::size_t>(model.fused_plans_built()), widths.size() * model.n_elites());
  EXPECT_LE(widths.size(), 4u);
}

// --- (6) soft log-variance bounds ---------------------------------------------------------

TEST(GaussianEnsemble, SoftBoundsKeepLogVarianceInsideAndFollowTheFormula) {
  auto gen = nn::make_generator(7);
  GaussianEnsemble model({2, 1, 0.0}, small_config(), gen);
  const std::vector<double> raw_values{-1e30, -1e6, -100.0, -12.0, -10.0, -9.0, -3.0, 0.0, 0.4, 0.5, 0.6, 3.0, 100.0, 1e6, 1e30};
  auto raw = torch::tensor(raw_values, torch::kFloat32).view({-1, 1}).expand({-1, 3}).contiguous();
  const auto lv = model.bound_logvar(raw);
  // The lower softplus lifts the upper limit by softplus(min - max) = log1p(e^-10.5) = 2.75e-5:
  // the formula's range is [min, max + 2.75e-5], not exactly [min, max].
  const double top = 0.5 + std::log1p(std::exp(-10.5));
  for (std::size_t i = 0; i < raw_values.size(); ++i) {
    for (int j = 0; j < 3; ++j) {
      const double got = lv[static_cast<std::int64_t>(i)][j].item<double>();
      EXPECT_GE(got, -10.0) << raw_values[i];
      EXPECT_LE(got, top + 1e-6) << raw_values[i];
      // float32 arithmetic on values of magnitude <= 10.5
      EXPECT_NEAR(got, bounded(static_cast<double>(static_cast<float>(raw_values[i])), 0.5, -10.0), 2e-5)
          << raw_values[i];
    }
  }
  // Saturation far outside; at raw 0 the upper softplus gives 0.5 - softplus(0.5) = -0.474077,
  // which the lower one lifts by log1p(exp(-(-0.474077 + 10))) = 7.3e-5.
  EXPECT_NEAR(lv[0][0].item<double>(), -10.0, 1e-6);
  EXPECT_NEAR(lv[14][0].item<double>(), top, 1e-6);
  const double upper = 0.5 - std::log1p(std::exp(0.5));
  EXPECT_NEAR(lv[7][0].item<double>(), upper + std::log1p(std::exp(-(upper + 10.0))), 2e-6);
  // In between, the bounds barely act: raw -3 stays within 0.03 of itself.
  EXPECT_NEAR(lv[6][0].item<double>(), -3.0, 0.03);
}

// --- the loss ------------------------------------------------------------------------------

TEST(GaussianEnsemble, TrainingLossIsGaussianNllPerMemberSummedPlusWeightDecay) {
  auto gen = nn::make_generator(8);
  for (bool learnable : {false, true}) {
    auto cfg = small_config({8, 8});
    cfg.weight_decay = {1e-2, 2e-2, 3e-2};
    cfg.learnable_bounds = learnable;
    GaussianEnsemble model({2, 1, 0.0}, cfg, gen);
    const auto obs = torch::randn({7, 9, 2}, gen);
    const auto act = torch::randn({7, 9, 1}, gen);
    const auto targets = torch::randn({7, 9, 3}, gen);
    const double loss =
        model.training_loss(model.scale_inputs(torch::cat({obs, act}, 2)), targets).item<double>();
    double expected = 0.0;
    for (int e = 0; e < 7; ++e) {
      const auto r = per_member_forward(model, obs[e], act[e]);
      const auto y = targets[e].to(torch::kFloat64);
      double nll = 0.0, lv_sum = 0.0;
      for (int b = 0; b < 9; ++b)
        for (int d = 0; d < 3; ++d) {
          const double mu = r.mean[e][b][d].item<double>(), lv = r.logvar[e][b][d].item<double>();
          nll += std::pow(mu - y[b][d].item<double>(), 2) * std::exp(-lv);
          lv_sum += lv;
        }
      expected += nll / 27.0 + lv_sum / 27.0;
    }
    for (int l = 0; l < 3; ++l)
      expected += cfg.weight_decay[l] * model.weights()[l].to(torch::kFloat64).pow(2).sum().item<double>() / 2.0;
    if (learnable) expected += 0.01 * (3 * 0.5 - 3 * -10.0);
    EXPECT_NEAR(loss, expected, 1e-4 * std::abs(expected)) << "learnable " << learnable;
  }
}

// --- input scaler --------------------------------------------------------------------------

TEST(GaussianEnsemble, InputScalerUsesPopulationStdAndOneForConstantColumns) {
  auto gen = nn::make_generator(9);
  GaussianEnsemble model({2, 1, 0.0}, small_config(), gen);
  // Columns: {1, 2, 3, 4} -> mean 2.5, population std sqrt(1.25); constant 7 -> std 1.
  const auto inputs = torch::tensor({1.f, 7.f, 0.f, 2.f, 7.f, 0.f, 3.f, 7.f, 0.f, 4.f, 7.f, 1e-14f}).view({4, 3});
  model.fit_input_scaler(inputs);
  EXPECT_NEAR(model.input_mean()[0].item<double>(), 2.5, 1e-6);
  EXPECT_NEAR(model.input_std()[0].item<double>(), std::sqrt(1.25), 1e-6);
  EXPECT_NEAR(model.input_mean()[1].item<double>(), 7.0, 1e-6);
  EXPECT_EQ(model.input_std()[1].item<double>(), 1.0);
  EXPECT_EQ(model.input_std()[2].item<double>(), 1.0);  // std 4.3e-15 < 1e-12
}

// --- (7) MBPO sampling and the deterministic forms ---------------------------------------

// Zero weights, so every member outputs its biases whatever the input: Δs mean 100 e, reward
// mean -100 e, raw log-variance log((0.5 + 0.25 e)^2) for both.
void make_members_constant(GaussianEnsemble& model) {
  torch::NoGradGuard no_grad;
  for (const auto& w : model.weights()) w.zero_();
  const auto& out = model.biases().back();  // [E, 1, 4]: means (r, Δs), raw log-variances (r, Δs)
  for (int e = 0; e < model.members(); ++e) {
    const double raw = 2.0 * std::log(0.5 + 0.25 * e);
    out[e][0][0] = -100.0 * e;
    out[e][0][1] = 100.0 * e;
    out[e][0][2] = raw;
    out[e][0][3] = raw;
  }
}

TEST(GaussianEnsemble, SamplingDrawsOnlyElitesUniformlyWithTheirOwnVariance) {
  auto gen = nn::make_generator(10);
  auto cfg = small_config({8});
  cfg.elites = 3;
  GaussianEnsemble three({1, 1, 0.0}, cfg, gen);
  make_members_constant(three);
  const std::vector<std::int64_t> elites{1, 4, 6};
  three.set_elites(elites);
  const std::int64_t n = 30000;
  const auto obs = torch::randn({n, 1}, gen);
  const auto act = torch::randn({n, 1}, gen);
  auto sample_gen = nn::make_generator(11);
  torch::NoGradGuard no_grad;
  const auto s = three.sample_elite_gaussian(obs, act, sample_gen);
  const auto delta = (s.next_obs - obs).squeeze(1).to(torch::kFloat64);
  const auto reward = s.reward.squeeze(1).to(torch::kFloat64);
  // Member noise sd <= 2, so the member is readable from the draw.
  EXPECT_TRUE(torch::equal(torch::round(delta / 100.0).to(torch::kLong), s.member));
  for (std::int64_t e = 0; e < 7; ++e) {
    const auto rows = (s.member == e);
    const double count = rows.sum().item<double>();
    if (std::find(elites.begin(), elites.end(), e) == elites.end()) {
      EXPECT_EQ(count, 0.0) << "non-elite member " << e << " was used";
      continue;
    }
    // Uniform choice among 3 elites: binomial(n, 1/3), sd sqrt(n p (1 - p)) = 81.6; 5 sd.
    EXPECT_NEAR(count, n / 3.0, 5.0 * std::sqrt(n * (1.0 / 3.0) * (2.0 / 3.0))) << e;
    const double var = std::exp(bounded(2.0 * std::log(0.5 + 0.25 * e), 0.5, -10.0));
    for (const auto& [draw, centre] : {std::pair{delta, 100.0 * e}, std::pair{reward, -100.0 * e}}) {
      const auto x = draw.masked_select(rows) - centre;
      // Sample mean: sd sqrt(var / n_e); sample variance: relative sd sqrt(2 / (n_e - 1)); 5 sd.
      EXPECT_NEAR(x.mean().item<double>(), 0.0, 5.0 * std::sqrt(var / count)) << e;
      EXPECT_NEAR(x.var().item<double>() / var, 1.0, 5.0 * std::sqrt(2.0 / (count - 1.0))) << e;
    }
  }
  // The deterministic per-row form returns exactly one elite's mean per row.
  const auto det = three.random_elite_mean(obs, act, sample_gen);
  EXPECT_TRUE(torch::allclose((det.next_obs - obs).squeeze(1), 100.0 * det.member.to(torch::kFloat32), 0.0, 1e-3));
  EXPECT_TRUE(torch::allclose(det.reward.squeeze(1), -100.0 * det.member.to(torch::kFloat32), 0.0, 1e-3));
  for (auto e : {0, 2, 3, 5}) EXPECT_EQ((det.member == e).sum().item<std::int64_t>(), 0);
  // The elite average: (100 + 400 + 600) / 3.
  const auto avg = three.mean_of_elites(obs.slice(0, 0, 4), act.slice(0, 0, 4));
  EXPECT_TRUE(torch::allclose(avg.next_obs - obs.slice(0, 0, 4), torch::full({4, 1}, 1100.0 / 3.0), 0.0, 1e-3));
}

TEST(GaussianEnsemble, StepSamplesWithAGeneratorAndAveragesElitesWithout) {
  auto gen = nn::make_generator(12);
  GaussianEnsemble model({3, 2, 0.0}, small_config(), gen);
  const auto obs = torch::randn({20, 3}, gen);
  const auto act = torch::randn({20, 2}, gen);
  model.set_elites({6, 0, 2, 3, 5});
  auto g1 = nn::make_generator(99), g2 = nn::make_generator(99);
  const auto stepped = model.step(model.init(obs, c10::nullopt), act, g1).obs;
  EXPECT_TRUE(torch::equal(stepped, model.sample_elite_gaussian(obs, act, g2).next_obs));
  // Without a generator: s + the average of the elite means, differentiable.
  const auto det = model.step(model.init(obs, c10::nullopt), act, c10::nullopt).obs;
  EXPECT_TRUE(det.requires_grad());
  const auto all = per_member_forward(model, obs, act);
  const auto elite_mean = all.mean.index_select(0, torch::tensor({6, 0, 2, 3, 5})).mean(0);  // [B, 4]
  EXPECT_LT(max_abs_diff(det, obs.to(torch::kFloat64) + elite_mean.slice(1, 1)), 1e-5);
  EXPECT_LT(max_abs_diff(model.mean_of_elites(obs, act).reward, elite_mean.slice(1, 0, 1)), 1e-5);
  det.sum().backward();
  EXPECT_TRUE(model.weights()[0].grad().defined());
  EXPECT_GT(model.weights()[0].grad().abs().sum().item<double>(), 0.0);
  // A 4-step rollout is obs0 then 3 model steps.
  const auto path = model.rollout(obs, act.unsqueeze(1).expand({20, 3, 2}), 4, c10::nullopt);
  EXPECT_EQ(path.sizes(), (std::vector<std::int64_t>{20, 4, 3}));
}

// --- checkpoint ----------------------------------------------------------------------------

TEST(GaussianEnsemble, CheckpointRoundTripsBitForBit) {
  for (bool learnable : {false, true}) {
    auto cfg = small_config();
    cfg.learnable_bounds = learnable;
    auto gen_a = nn::make_generator(20), gen_b = nn::make_generator(21);
    GaussianEnsemble saved({3, 2, 0.0}, cfg, gen_a);
    const auto obs = torch::randn({15, 3}, gen_a) * 2.0;
    const auto act = torch::randn({15, 2}, gen_a);
    saved.fit_input_scaler(torch::cat({obs, act}, 1) + 0.5);
    saved.set_elites({6, 4, 2, 1, 0});
    std::stringstream stream;
    {
      torch::serialize::OutputArchive archive;
      saved.save(archive);
      archive.save_to(stream);
    }
    GaussianEnsemble loaded({3, 2, 0.0}, cfg, gen_b);
    torch::NoGradGuard no_grad;
    ASSERT_FALSE(torch::equal(loaded.predict_all(obs, act).mean, saved.predict_all(obs, act).mean));
    {
      torch::serialize::InputArchive archive;
      archive.load_from(stream);
      loaded.load(archive);
    }
    EXPECT_EQ(loaded.elites(), saved.elites());
    EXPECT_TRUE(torch::equal(loaded.input_mean(), saved.input_mean()));
    EXPECT_TRUE(torch::equal(loaded.input_std(), saved.input_std()));
    EXPECT_TRUE(torch::equal(loaded.predict_all(obs, act).mean, saved.predict_all(obs, act).mean));
    EXPECT_TRUE(torch::equal(loaded.predict_all(obs, act).logvar, saved.predict_all(obs, act).logvar));
    EXPECT_TRUE(torch::equal(loaded.mean_of_elites(obs, act).next_obs, saved.mean_of_elites(obs, act).next_obs));
    auto g1 = nn::make_generator(5), g2 = nn::make_generator(5);
    EXPECT_TRUE(torch::equal(loaded.sample_elite_gaussian(obs, act, g1).next_obs,
                             saved.sample_elite_gaussian(obs, act, g2).next_obs));
  }
}

// --- config validation ---------------------------------------------------------------------

TEST(GaussianEnsemble, ConfigValidationNamesTheField) {
  auto expect_bad = [](EnsembleConfig c, const std::string& field) {
    try {
      c.validate("model.ens");
      ADD_FAILURE() << "accepted a bad " << field;
    } catch (const BadInput& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  EnsembleConfig c;
  EXPECT_NO_THROW(c.validate("model.ens"));
  c.elites = 8;
  expect_bad(c, "model.ens.elites");
  c = {};
  c.weight_decay = {1e-4};
  expect_bad(c, "model.ens.weight_decay");
  c = {};
  c.min_logvar = 1.0;
  expect_bad(c, "model.ens.max_logvar");
  try {  // an activation outside the list is refused when the config is read
    c = {};
    ConfigReader::read(YAML::Load("{activation: swish}"), "model.ens", c);
    ADD_FAILURE() << "swish was read";
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("field 'model.ens.activation' = swish: must be one of none, relu, leaky_relu, tanh, silu"),
              std::string::npos) << e.what();
  }
  EnsembleFitConfig f;
  EXPECT_NO_THROW(f.validate("fit"));
  f.holdout_ratio = 0.0;
  EXPECT_THROW(f.validate("fit"), BadInput);
}

// --- (4) the stopping rule -----------------------------------------------------------------

TEST(EnsembleStopper, StopsAfterExactlySixEpochsWithoutAOnePercentGain) {
  EnsembleStopper stopper(3, 0.01, 5);
  EXPECT_FALSE(stopper.update({1.0, 2.0, 3.0}));  // every member improves on 1e10
  EXPECT_EQ(stopper.stall(), 0);
  // 0.995 is a 0.5% gain for member 0: not an improvement, and its best stays 1.0.
  const std::vector<std::vector<double>> flat{{0.995, 2.0, 3.0}, {1.0, 1.99, 3.0}, {0.991, 2.0, 2.98},
                                              {1.0, 2.5, 3.0},   {0.999, 2.0, 3.0}};
  for (std::size_t i = 0; i < flat.size(); ++i) {
    EXPECT_FALSE(stopper.update(flat[i])) << "epoch " << i + 2;
    EXPECT_EQ(stopper.stall(), static_cast<int>(i) + 1);
  }
  EXPECT_EQ(stopper.best()[0], 1.0);
  // A 2% gain by one member resets the counter and becomes its best.
  EXPECT_FALSE(stopper.update({1.0, 1.96, 3.0}));
  EXPECT_EQ(stopper.stall(), 0);
  EXPECT_EQ(stopper.best()[1], 1.96);
  EXPECT_EQ(stopper.improved(), (std::vector<bool>{false, true, false}));
  // Then six epochs with no gain: the sixth (counter 6 > 5) stops, not before.
  for (int i = 1; i <= 5; ++i) EXPECT_FALSE(stopper.update({1.0, 1.95, 3.0})) << i;
  EXPECT_TRUE(stopper.update({1.0, 1.95, 3.0}));
  EXPECT_EQ(stopper.stall(), 6);
}

TEST(EnsembleStopper, NanNeverImprovesAndLowestMembersSortsItLast) {
  EnsembleStopper stopper(2, 0.01, 0);
  EXPECT_FALSE(stopper.update({1.0, std::nan("")}));  // member 0 improves
  EXPECT_TRUE(stopper.update({std::nan(""), std::nan("")}));
  EXPECT_EQ(train::lowest_members({0.3, std::nan(""), 0.1, 0.2, 0.1}, 4), (std::vector<std::int64_t>{2, 4, 3, 0}));
}

// --- fitting -------------------------------------------------------------------------------

// Transitions of a 2-D state, 1-D action system with a reward, for fitting tests.
EnsembleData toy_data(std::int64_t n, at::Generator& gen, double noise = 1.0) {
  const auto obs = torch::rand({n, 2}, gen) * 4.0 - 2.0;
  const auto act = torch::rand({n, 1}, gen) * 2.0 - 1.0;
  const auto next =
      obs + 0.1 * torch::cat({torch::sin(obs.slice(1, 1)), act}, 1) + 0.01 * noise * torch::randn({n, 2}, gen);
  const auto reward = -obs.pow(2).sum(1) + 0.05 * noise * torch::randn({n}, gen);
  return make_ensemble_data(obs, act, reward, next);
}

TEST(EnsembleFit, MakeDataStacksStateThenActionAndRewardThenDelta) {
  const auto obs = torch::tensor({1.f, 2.f}).view({1, 2});
  const auto act = torch::tensor({3.f}).view({1, 1});
  const auto data = make_ensemble_data(obs, act, torch::tensor({5.f}), torch::tensor({1.5f, 1.f}).view({1, 2}));
  EXPECT_TRUE(torch::equal(data.inputs, torch::tensor({1.f, 2.f, 3.f}).view({1, 3})));
  EXPECT_TRUE(torch::equal(data.targets, torch::tensor({5.f, 0.5f, -1.f}).view({1, 3})));
}

// (3) elites = the lowest holdout MSE, checked against an MSE computed here.
TEST(EnsembleFit, ElitesAreTheLowestHoldoutMembersAndTheScalerComesFromTrain) {
  auto gen = nn::make_generator(30);
  GaussianEnsemble model({2, 1, 0.0}, small_config(), gen);
  const auto train_set = toy_data(600, gen);
  const auto holdout = toy_data(300, gen);
  EnsembleFitConfig cfg;
  cfg.batch = 64;
  cfg.max_epochs = 3;
  EnsembleTrainer trainer(model, cfg);
  MetricsLog metrics;
  const auto report = trainer.fit_split(train_set, holdout, gen, &metrics, "ens", 100);
  EXPECT_EQ(report.epochs, 3);
  EXPECT_EQ(report.stop_reason, "max_epochs");
  EXPECT_EQ(report.updates, 3 * 10);  // ceil(600 / 64) = 10 batches, the last partial
  EXPECT_NEAR(model.input_mean()[0].item<double>(), train_set.inputs.select(1, 0).mean().item<double>(), 1e-5);
  EXPECT_NEAR(model.input_std()[2].item<double>(), train_set.inputs.select(1, 2).std(false).item<double>(), 1e-5);

  torch::NoGradGuard no_grad;
  const auto ref = per_member_forward(model, holdout.inputs.slice(1, 0, 2), holdout.inputs.slice(1, 2));
  std::vector<double> mse;
  for (int e = 0; e < 7; ++e)
    mse.push_back((ref.mean[e] - holdout.targets.to(torch::kFloat64)).pow(2).mean().item<double>());
  for (int e = 0; e < 7; ++e) EXPECT_NEAR(report.holdout_mse[e], mse[e], 1e-5 * mse[e]) << e;
  std::vector<std::int64_t> order{0, 1, 2, 3, 4, 5, 6};
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return mse[a] < mse[b]; });
  const std::vector<std::int64_t> expected(order.begin(), order.begin() + 5);
  EXPECT_EQ(model.elites(), expected);
  EXPECT_EQ(report.elites, expected);
  // The elites' mean holdout MSE is logged at step_offset + epoch.
  double elite_mse = 0.0;
  for (auto e : expected) elite_mse += mse[e] / 5.0;
  EXPECT_NEAR(metrics.last("ens", "holdout_mse"), elite_mse, 1e-5 * elite_mse);
  EXPECT_EQ(metrics.rows().back().step, 102);
  EXPECT_EQ(metrics.rows().size(), 6u);
}

TEST(EnsembleFit, StopsSevenEpochsInWhenNoGainCanCount) {
  // Epoch 1 improves on 1e10; with a 99.9% threshold no later epoch can, so the rule stops
  // after epochs 2..7 (six stalls).
  auto gen = nn::make_generator(31);
  GaussianEnsemble model({2, 1, 0.0}, small_config({8}), gen);
  EnsembleFitConfig cfg;
  cfg.batch = 128;
  cfg.improvement_threshold = 0.999;
  EnsembleTrainer trainer(model, cfg);
  const auto report = trainer.fit(toy_data(500, gen), gen);
  EXPECT_EQ(report.epochs, 7);
  EXPECT_EQ(report.stop_reason, "stall");
  EXPECT_EQ(report.n_holdout, 100);
  EXPECT_EQ(report.n_train, 400);
}

TEST(EnsembleFit, DefaultRuleTrainsUntilStallAndLowersTheHoldoutError) {
  auto gen = nn::make_generator(32);
  GaussianEnsemble model({2, 1, 0.0}, small_config(), gen);
  EnsembleFitConfig cfg;
  cfg.batch = 128;
  EnsembleTrainer trainer(model, cfg);
  const auto data = toy_data(1500, gen, 10.0);  // noisy, so the holdout error plateaus early
  MetricsLog metrics;
  const auto report = trainer.fit(data, gen, &metrics);
  EXPECT_EQ(report.stop_reason, "stall");
  EXPECT_GE(report.epochs, 7);
  const double first = metrics.rows()[1].value, last = metrics.last("ensemble", "holdout_mse");
  EXPECT_LT(last, 0.5 * first);
  // A second call continues from the trained model (and its optimizer): the first epoch's
  // error is already near the last one.
  MetricsLog again;
  trainer.fit(data, gen, &again);
  EXPECT_LT(again.rows()[1].value, 0.5 * first);
}

TEST(EnsembleFit, RestoreBestPutsBackEachMembersBestWeights) {
  auto gen = nn::make_generator(33);
  GaussianEnsemble model({2, 1, 0.0}, small_config({16}), gen);
  const auto train_set = toy_data(400, gen), holdout = toy_data(200, gen);
  EnsembleFitConfig cfg;
  cfg.batch = 64;
  cfg.max_epochs = 12;
  cfg.lr = 3e-2;  // large steps, so later epochs are often worse than the best
  cfg.restore_best = true;
  EnsembleTrainer trainer(model, cfg);
  const auto report = trainer.fit_split(train_set, holdout, gen);
  torch::NoGradGuard no_grad;
  const auto mse = model.holdout_mse(model.scale_inputs(holdout.inputs), holdout.targets);
  for (int e = 0; e < 7; ++e) EXPECT_NEAR(mse[e].item<double>(), report.holdout_mse[e], 1e-6 * report.holdout_mse[e]);
  EXPECT_EQ(report.elites, train::lowest_members(report.holdout_mse, 5));
}

TEST(EnsembleFit, FreezingAllButTheOutputLayerTrainsOnlyThatLayer) {
  auto gen = nn::make_generator(34);
  GaussianEnsemble model({4, 1, 0.0}, EnsembleConfig{}, gen);
  model.freeze_except_output_layer();
  EXPECT_EQ(nn::count_parameters(model), 7 * (200 * 10 + 10));
  const auto hidden_before = model.weights()[2].clone();
  const auto out_before = model.weights()[4].clone();
  EnsembleFitConfig cfg;
  cfg.max_epochs = 1;
  EnsembleTrainer trainer(model, cfg);
  const auto obs = torch::randn({500, 4}, gen);
  const auto act = torch::randn({500, 1}, gen);
  trainer.fit(make_ensemble_data(obs, act, obs.sum(1), obs * 1.01), gen);
  EXPECT_TRUE(torch::equal(model.weights()[2], hidden_before));
  EXPECT_FALSE(torch::equal(model.weights()[4], out_before));
}

TEST(EnsembleFit, NanLossIsAClearError) {
  auto gen = nn::make_generator(35);
  GaussianEnsemble model({2, 1, 0.0}, small_config({8}), gen);
  auto data = toy_data(100, gen);
  data.targets[3][0] = std::nanf("");
  EnsembleFitConfig cfg;
  cfg.max_epochs = 1;
  EnsembleTrainer trainer(model, cfg);
  EXPECT_THROW(trainer.fit_split(data, toy_data(20, gen), gen), Error);
}

// MBPO resumes mid-run: the model and the trainer's Adam state restored, the next fit matches.
TEST(EnsembleFit, ModelAndOptimizerCheckpointResumesTheSameTraining) {
  auto gen = nn::make_generator(22);
  const auto data = toy_data(300, gen);
  EnsembleFitConfig cfg;
  cfg.batch = 64;
  cfg.max_epochs = 2;
  GaussianEnsemble first({2, 1, 0.0}, small_config({16}), gen);
  EnsembleTrainer first_trainer(first, cfg);
  first_trainer.fit(data, gen);
  nn::Checkpoint saved;
  saved.add("model", first);
  saved.add("optimizer", first_trainer.optimizer());
  const std::string bytes = saved.to_bytes();

  auto other = nn::make_generator(23);
  GaussianEnsemble second({2, 1, 0.0}, small_config({16}), other);
  EnsembleTrainer second_trainer(second, cfg);
  second_trainer.fit(toy_data(300, other), other);  // different weights and Adam moments
  nn::Checkpoint restored;
  restored.add("model", second);
  restored.add("optimizer", second_trainer.optimizer());
  restored.from_bytes(bytes);

  auto g1 = nn::make_generator(24), g2 = nn::make_generator(24);
  first_trainer.fit(data, g1);
  second_trainer.fit(data, g2);
  for (int l = 0; l < first.n_layers(); ++l) EXPECT_TRUE(torch::equal(first.weights()[l], second.weights()[l])) << l;
  EXPECT_EQ(first.elites(), second.elites());
}

// --- (2) heteroscedastic noise is learnt ---------------------------------------------------

// y = sin(x) + sigma(x) eps with sigma(x) = 0.05 + 0.1 x^2 (0.05 .. 0.45) on x ~ U(-2, 2), in
// the Δs head of a 1-D state (action constant 0, so its scaler std is replaced by 1); reward
// = 0.5 x + 0.1 eps'. Bound: with 4,000 training points the net's variance estimate at x
// pools roughly 200 neighbours (a smoothing width of ~0.2), so sampling alone gives a relative
// sd of sqrt(2 / 200) = 10% on the variance and 5% on sigma; 25% leaves room for 5 such sd
// at the worst of the grid points, checked inside [-1.8, 1.8] where neighbours exist on both
// sides. The mean's error from the same pooling has sd sigma / sqrt(200) = 0.07 sigma: bound
// 0.5 sigma(x). Observed over seeds 40..45: worst sd error 0.08-0.15, mean error <= 0.21 sigma.
void learns_heteroscedastic_noise(bool manual_gradients) {
  auto gen = nn::make_generator(40);
  const std::int64_t n = 5000;
  const auto x = torch::rand({n, 1}, gen) * 4.0 - 2.0;
  const auto sigma = [](const torch::Tensor& v) { return 0.05 + 0.1 * v.pow(2); };
  const auto y = torch::sin(x) + sigma(x) * torch::randn({n, 1}, gen);
  const auto reward = 0.5 * x + 0.1 * torch::randn({n, 1}, gen);
  const auto act = torch::zeros({n, 1});
  GaussianEnsemble model({1, 1, 0.0}, small_config({32, 32}), gen);
  EnsembleFitConfig fit;
  fit.batch = 256;
  fit.lr = 3e-3;
  fit.max_stall = 1000;  // train for the epoch cap: the stopping rule looks at the means only
  fit.max_epochs = 100;
  fit.manual_gradients = manual_gradients;
  EnsembleTrainer trainer(model, fit);
  trainer.fit(make_ensemble_data(x, act, reward, x + y), gen);

  torch::NoGradGuard no_grad;
  const auto grid = torch::linspace(-1.8, 1.8, 37).view({-1, 1});
  const auto pred = model.predict_all(grid, torch::zeros({37, 1}));
  const auto elite_var = pred.logvar.exp().index_select(0, model.elite_index()).mean(0);  // [37, 2]
  const auto rel = (elite_var.select(1, 1).sqrt() / sigma(grid).squeeze(1) - 1.0).abs();
  const double worst = rel.max().item<double>();
  const auto reward_rel = (elite_var.select(1, 0).sqrt() / 0.1 - 1.0).abs().max().item<double>();
  std::printf("[ heteroscedastic ] max relative error of the predicted sd: delta %.3f, reward %.3f\n", worst,
              reward_rel);
  EXPECT_LT(worst, 0.25);
  EXPECT_LT(reward_rel, 0.25);
  const auto mean = pred.mean.index_select(0, model.elite_index()).mean(0).select(1, 1);
  const auto mean_rel = ((mean - torch::sin(grid).squeeze(1)).abs() / sigma(grid).squeeze(1)).max().item<double>();
  EXPECT_LT(mean_rel, 0.5);
}

TEST(GaussianEnsemble, LearnsHeteroscedasticNoiseWithinQuarter) { learns_heteroscedastic_noise(false); }
TEST(GaussianEnsemble, LearnsHeteroscedasticNoiseWithinQuarterWithManualGradients) { learns_heteroscedastic_noise(true); }

// The backward pass written out against autograd's, at a small size and at MBPO's (4 x 200).
TEST(GaussianEnsemble, ManualGradientsMatchAutograd) {
  for (const auto& hidden : {std::vector<int>{32, 32}, std::vector<int>{200, 200, 200, 200}}) {
    auto gen = nn::make_generator(12);
    auto cfg = small_config(hidden);
    cfg.weight_decay.assign(hidden.size() + 1, 1e-3);  // large enough to matter in the gradient
    GaussianEnsemble model({5, 2, 0.0}, cfg, gen);
    // Larger biases than the init's zeros, so that the soft bounds bend.
    for (auto& b : model.biases()) {
      torch::NoGradGuard no_grad;
      b.normal_(0.0, 0.5, gen);
    }
    const auto x = torch::randn({7, 64, 7}, gen);
    const auto y = torch::randn({7, 64, 6}, gen) * 2.0;
    ASSERT_TRUE(model.manual_gradients_supported());
    for (auto& p : model.parameters()) p.mutable_grad() = torch::Tensor();
    const auto loss = model.training_loss(x, y);
    loss.backward();
    std::vector<torch::Tensor> autograd;
    for (const auto& p : model.parameters()) autograd.push_back(p.grad().clone());
    const auto manual_loss = model.loss_and_gradients(x, y);
    EXPECT_NEAR(manual_loss.item<double>(), loss.item<double>(), 1e-5 * std::abs(loss.item<double>()));
    const auto params = model.parameters();
    ASSERT_EQ(params.size(), autograd.size());
    for (std::size_t i = 0; i < params.size(); ++i) {
      const double scale = autograd[i].abs().max().item<double>();
      ASSERT_GT(scale, 0.0) << i;
      EXPECT_LT(max_abs_diff(params[i].grad(), autograd[i]), 1e-4 * scale) << "parameter " << i << ", hidden "
                                                                            << hidden.size();
    }
  }
  // What it does not cover, it says.
  auto gen = nn::make_generator(13);
  auto relu = small_config();
  relu.activation = nn::Activation::relu;
  EXPECT_FALSE(GaussianEnsemble({3, 1, 0.0}, relu, gen).manual_gradients_supported());
  GaussianEnsemble frozen({3, 1, 0.0}, small_config(), gen);
  frozen.freeze_except_output_layer();
  EXPECT_FALSE(frozen.manual_gradients_supported());
}

}  // namespace
}  // namespace ndrl::dynamics
