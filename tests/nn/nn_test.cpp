#include <gtest/gtest.h>
#include <torch/torch.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/nn/checkpoint.hpp"
#include "ndrl/nn/init.hpp"
#include "ndrl/nn/mlp.hpp"
#include "ndrl/nn/normalizer.hpp"
#include "ndrl/nn/squashed_gaussian.hpp"

namespace ndrl::nn {
namespace fs = std::filesystem;

TEST(Mlp, StructureAndParameterCountMatchTheAuthorsMlp) {
  // MLP(5, 4, 100, 4): 5 -> 100 -> 100 -> 100 -> 100 -> 4 (the CartPole drift).
  Mlp mlp(MlpSpec::uniform(5, 4, 100, 4, Activation::leaky_relu));
  EXPECT_EQ(mlp->layers().size(), 5u);
  EXPECT_EQ(count_parameters(*mlp), 5 * 100 + 100 + 3 * (100 * 100 + 100) + 100 * 4 + 4);
  EXPECT_EQ(mlp->forward(torch::zeros({7, 5})).sizes(), (std::vector<std::int64_t>{7, 4}));
}

TEST(Mlp, ForwardEqualsTheLayersWrittenOut) {
  MlpSpec spec = MlpSpec::uniform(3, 2, 8, 2, Activation::leaky_relu, Activation::tanh);
  spec.layer_norm = true;
  Mlp mlp(spec);
  auto gen = make_generator(1);
  init_default(*mlp, gen);
  const auto x = torch::randn({4, 3});
  auto h = x;
  for (int i = 0; i < 2; ++i) {
    const auto& l = mlp->layers()[static_cast<std::size_t>(i)];
    h = torch::leaky_relu(torch::layer_norm(torch::linear(h, l->weight, l->bias), {8}), 0.2);
  }
  const auto& out = mlp->layers()[2];
  const auto expected = torch::tanh(torch::linear(h, out->weight, out->bias));
  EXPECT_TRUE(torch::allclose(mlp->forward(x), expected, 1e-6, 1e-6));
  // The in-place path (no gradient recorded) gives the same values.
  torch::NoGradGuard no_grad;
  EXPECT_TRUE(torch::allclose(mlp->forward(x), expected, 1e-6, 1e-6));
}

// Without gradients a tanh MLP runs on folded sigmoid weights; it must equal the tanh layers
// written out (double precision reference), for 3-D inputs too, and follow weight updates.
TEST(Mlp, NoGradTanhMlpEqualsTheTanhLayersAndFollowsWeightChanges) {
  Mlp mlp(MlpSpec::uniform(5, 3, 32, 2, Activation::tanh));
  auto gen = make_generator(2);
  init_default(*mlp, gen);
  auto reference = [&](const torch::Tensor& x) {
    auto h = x.to(torch::kDouble);
    for (std::size_t i = 0; i < 3; ++i) {
      const auto& l = mlp->layers()[i];
      h = torch::linear(h, l->weight.to(torch::kDouble), l->bias.to(torch::kDouble));
      if (i < 2) h = torch::tanh(h);
    }
    return h;
  };
  const auto x = torch::randn({6, 4, 5}, gen) * 3.0;
  // Float rounding only: within 1e-6 of the output's scale (about 17 float ulps).
  auto max_error = [&](const torch::Tensor& got) {
    const auto ref = reference(x);
    return (got.to(torch::kDouble) - ref).abs().max().item<double>() / std::max(1.0, ref.abs().max().item<double>());
  };
  {
    torch::NoGradGuard no_grad;
    const auto y = mlp->forward(x);
    EXPECT_EQ(y.sizes(), (std::vector<std::int64_t>{6, 4, 3}));
    EXPECT_LT(max_error(y), 1e-6);
  }
  // Training changes the weights in place: the next no-grad forward uses the new ones.
  torch::optim::SGD opt(mlp->parameters(), torch::optim::SGDOptions(0.5));
  opt.zero_grad();
  mlp->forward(x).pow(2).sum().backward();
  opt.step();
  torch::NoGradGuard no_grad;
  EXPECT_LT(max_error(mlp->forward(x)), 1e-6);
  // and so does a load (copy into the parameters).
  Mlp other(MlpSpec::uniform(5, 3, 32, 2, Activation::tanh));
  init_default(*other, gen);
  copy_state(*mlp, *other);
  EXPECT_LT(max_error(mlp->forward(x)), 1e-6);
}

TEST(Init, DefaultIsUniformWithinOneOverSqrtFanIn) {
  Mlp mlp(MlpSpec::uniform(400, 10, 300, 1, Activation::relu));
  auto gen = make_generator(2);
  init_default(*mlp, gen);
  const auto& w = mlp->layers()[0]->weight;  // fan_in 400: U(-0.05, 0.05), variance 0.05^2 / 3
  EXPECT_LE(w.abs().max().item<double>(), 0.05);
  EXPECT_NEAR(w.var().item<double>(), 0.0025 / 3, 0.0025 / 3 * 0.02);
  auto gen_again = make_generator(2);
  Mlp same(MlpSpec::uniform(400, 10, 300, 1, Activation::relu));
  init_default(*same, gen_again);
  EXPECT_TRUE(torch::equal(same->layers()[0]->weight, w));  // seeded: reproducible
}

TEST(Init, XavierBoundsAndZeroBias) {
  Mlp mlp(MlpSpec::uniform(12, 3, 256, 2, Activation::relu));
  auto gen = make_generator(3);
  init_xavier(*mlp, gen);
  const double bound = std::sqrt(6.0 / (12 + 256));
  EXPECT_LE(mlp->layers()[0]->weight.abs().max().item<double>(), bound);
  EXPECT_GT(mlp->layers()[0]->weight.abs().max().item<double>(), 0.9 * bound);
  EXPECT_EQ(mlp->layers()[0]->bias.abs().sum().item<double>(), 0.0);
}

TEST(RunningNormalizer, WelfordEqualsTwoPassPopulationStatistics) {
  RunningNormalizer norm(3);
  const auto data = torch::randn({500, 3}) * torch::tensor({1.0f, 10.0f, 0.01f}) + 5.0f;
  for (int i = 0; i < 500; ++i) norm.push(data[i].contiguous().data_ptr<float>());
  EXPECT_EQ(norm.count(), 500);
  EXPECT_TRUE(torch::allclose(norm.mean(), data.to(torch::kDouble).mean(0).to(torch::kFloat), 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(norm.std(), data.to(torch::kDouble).std(0, /*unbiased=*/false).to(torch::kFloat), 1e-5, 1e-7));
}

TEST(RunningNormalizer, FirstSampleSetsTheMeanWithZeroStd) {
  RunningNormalizer norm(2);
  norm.push(std::vector<float>{3.0f, -1.0f});
  EXPECT_TRUE(torch::equal(norm.mean(), torch::tensor({3.0f, -1.0f})));
  EXPECT_TRUE(torch::equal(norm.std(), torch::zeros({2})));
  norm.push(std::vector<float>{5.0f, -1.0f});
  EXPECT_TRUE(torch::allclose(norm.std(), torch::tensor({1.0f, 0.0f})));  // population std of {3, 5}
}

TEST(Standardizer, FitUsesTheRequestedDenominator) {
  const auto rows = torch::tensor({{1.0f, 10.0f}, {3.0f, 30.0f}});  // obs dim 1, action dim 1
  const auto unbiased = Standardizer::fit(rows, 1, true);
  EXPECT_FLOAT_EQ(unbiased.obs_std.item<float>(), std::sqrt(2.0f));
  EXPECT_FLOAT_EQ(unbiased.act_mean.item<float>(), 20.0f);
  EXPECT_FLOAT_EQ(Standardizer::fit(rows, 1, false).obs_std.item<float>(), 1.0f);
  const auto x = torch::tensor({{7.0f}});
  EXPECT_TRUE(torch::allclose(unbiased.obs_from_model(unbiased.obs_to_model(x)), x));
}

TEST(SquashedGaussian, LogProbEqualsTheChangeOfVariablesFormula) {
  auto gen = make_generator(5);
  const auto mean = torch::tensor({{0.3f, -1.2f}});
  const auto log_std = torch::tensor({{-0.5f, 0.2f}});
  auto gen_copy = make_generator(5);
  const auto s = squashed_gaussian_sample(mean, log_std, gen, 1.0, 0.0);
  const auto eps = at::normal(0.0, 1.0, {1, 2}, gen_copy, mean.options());
  double expected = 0.0;
  for (int j = 0; j < 2; ++j) {
    const double mu = mean[0][j].item<double>(), sd = std::exp(log_std[0][j].item<double>());
    const double u = mu + sd * eps[0][j].item<double>();
    expected += -0.5 * ((u - mu) / sd) * ((u - mu) / sd) - std::log(sd) - 0.5 * std::log(2 * M_PI) -
                std::log(1 - std::tanh(u) * std::tanh(u) + 1e-6);
    EXPECT_NEAR(s.action[0][j].item<double>(), std::tanh(u), 1e-6);
    EXPECT_NEAR(s.mean_action[0][j].item<double>(), std::tanh(mu), 1e-6);
  }
  EXPECT_NEAR(s.log_prob.item<double>(), expected, 1e-4);
  EXPECT_EQ(s.log_prob.sizes(), (std::vector<std::int64_t>{1, 1}));
}

TEST(Checkpoint, RoundTripsModulesOptimizersAndTensorsBitForBit) {
  Mlp a(MlpSpec::uniform(3, 2, 16, 2, Activation::tanh));
  torch::optim::Adam opt_a(a->parameters(), torch::optim::AdamOptions(1e-3));
  const auto x = torch::randn({5, 3});
  for (int i = 0; i < 3; ++i) {
    opt_a.zero_grad();
    a->forward(x).square().mean().backward();
    opt_a.step();
  }
  at::Tensor extra = torch::randn({4});
  Checkpoint save;
  save.add("net", *a);
  save.add("opt", opt_a);
  save.add("extra", extra);
  const std::string bytes = save.to_bytes();

  Mlp b(MlpSpec::uniform(3, 2, 16, 2, Activation::tanh));
  torch::optim::Adam opt_b(b->parameters(), torch::optim::AdamOptions(1e-3));
  at::Tensor extra_b;
  Checkpoint load;
  load.add("net", *b);
  load.add("opt", opt_b);
  load.add("extra", extra_b);
  load.from_bytes(bytes);
  EXPECT_TRUE(torch::equal(a->forward(x), b->forward(x)));
  EXPECT_TRUE(torch::equal(extra, extra_b));
  // Same optimizer moments: one more identical step keeps the two networks identical.
  opt_a.zero_grad();
  a->forward(x).square().mean().backward();
  opt_a.step();
  opt_b.zero_grad();
  b->forward(x).square().mean().backward();
  opt_b.step();
  EXPECT_TRUE(torch::equal(a->forward(x), b->forward(x)));

  EXPECT_THROW(load.from_bytes(bytes.substr(0, bytes.size() / 2), "half.pt"), BadInput);
}

// save and load stream the file: the file holds exactly the bytes to_bytes() makes, load reads
// them back as from_bytes does, and a truncated or missing file is BadInput.
TEST(Checkpoint, SaveAndLoadStreamTheBytesToBytesMakes) {
  at::Tensor big = torch::randn({300000, 7}), small = torch::arange(5, torch::kLong);
  std::int64_t count = 42;
  Checkpoint save;
  save.add("big", big);
  save.add("small", small);
  save.add("count", count);
  const auto dir = fs::temp_directory_path() / ("ndrl-ckpt-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const auto path = dir / "state.pt";
  save.save(path);
  EXPECT_EQ(read_file(path), save.to_bytes());

  at::Tensor big_b, small_b;
  std::int64_t count_b = 0;
  Checkpoint load;
  load.add("big", big_b);
  load.add("small", small_b);
  load.add("count", count_b);
  load.load(path);
  EXPECT_TRUE(torch::equal(big, big_b));
  EXPECT_TRUE(torch::equal(small, small_b));
  EXPECT_EQ(count_b, 42);

  const std::string bytes = read_file(path);
  write_file_atomic(path, bytes.substr(0, bytes.size() / 2));
  EXPECT_THROW(load.load(path), BadInput);
  EXPECT_THROW(load.load(dir / "missing.pt"), BadInput);
  fs::remove_all(dir);
}

// The metrics a run's step saves in its checkpoint: read back bit for bit, and absent (so the
// caller falls back) from a file written before they were saved.
TEST(Checkpoint, MetricsAreOptionalAndReadBackExactly) {
  MetricsLog log;
  log.add(0, "ode", "train_loss", 0.1 + 0.2);
  log.add(7, "sac-sde.train", "episode_return", -1e-300);
  at::Tensor weights = torch::randn({3});
  Checkpoint with;
  with.add("weights", weights);
  MetricsTensors saved(log);
  saved.add_to(with, "metrics.");
  Checkpoint without;
  without.add("weights", weights);

  at::Tensor w;
  Checkpoint load;
  load.add("weights", w);
  MetricsTensors read;
  read.add_to(load, "metrics.", /*optional=*/true);
  load.from_bytes(without.to_bytes());
  EXPECT_FALSE(read.present());
  load.from_bytes(with.to_bytes());
  ASSERT_TRUE(read.present());
  const MetricsLog back = read.log("test");
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.rows()[i].step, log.rows()[i].step);
    EXPECT_EQ(back.rows()[i].phase, log.rows()[i].phase);
    EXPECT_EQ(back.rows()[i].metric, log.rows()[i].metric);
    EXPECT_EQ(back.rows()[i].value, log.rows()[i].value);
  }
  EXPECT_TRUE(torch::equal(w, weights));
}

}  // namespace ndrl::nn
