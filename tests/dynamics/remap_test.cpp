#include <gtest/gtest.h>
#include <torch/torch.h>

#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/dynamics/neural_ode.hpp"
#include "ndrl/nn/checkpoint.hpp"
#include "ndrl/nn/init.hpp"

namespace ndrl::dynamics {
namespace {

std::shared_ptr<NeuralOde> cartpole_ode(std::uint64_t seed) {
  NeuralOdeConfig config;
  config.n_hidden = 4;
  auto ode = std::make_shared<NeuralOde>(ModelDims{4, 1, 0.02}, config);
  auto gen = nn::make_generator(seed);
  nn::init_default(*ode, gen);
  return ode;
}

}  // namespace

// envs-and-cartpole.md §9.2: a 5 -> 64 -> 4 remap over the frozen source drift; only R trains.
TEST(Remap, OnlyTheRemapTrainsAndItHasTheSpecShape) {
  auto ode = cartpole_ode(1);
  auto gen = nn::make_generator(2);
  const auto params = ode->add_remap(RemapConfig{}, gen);
  std::int64_t n = 0;
  for (const auto& p : params) n += p.numel();
  EXPECT_EQ(n, 5 * 64 + 64 + 64 * 4 + 4);
  EXPECT_EQ(nn::count_parameters(*ode), n);  // the field is frozen
  EXPECT_TRUE(ode->has_remap());
}

// With identity-like weights the target drift starts as the source drift, so source = target
// leaves the model unchanged: R(f, a) = f for every (a, s), including negative f.
TEST(Remap, IdentityInitLeavesTheSourceDriftUnchanged) {
  auto source = cartpole_ode(3);
  auto target = std::make_shared<NeuralOde>(source->dims(), source->config());
  nn::copy_state(*target, *source);
  RemapConfig remap;
  remap.init = RemapInit::identity;
  auto gen = nn::make_generator(4);
  target->add_remap(remap, gen);
  torch::NoGradGuard no_grad;
  auto data = nn::make_generator(5);
  const auto s = torch::randn({512, 4}, data) * 3.0, a = torch::rand({512, 1}, data) * 2.0 - 1.0;
  const auto f_src = source->drift(a, s), f_tar = target->drift(a, s);
  ASSERT_GT(f_src.abs().max().item<double>(), 0.05);  // a non-trivial drift with both signs
  ASSERT_LT(f_src.min().item<double>(), 0.0);
  EXPECT_LT((f_src - f_tar).abs().max().item<double>(), 1e-6);
  EXPECT_LT((source->next(s, a) - target->next(s, a)).abs().max().item<double>(), 1e-6);

  // The default init (the code's) does change the drift.
  auto other = std::make_shared<NeuralOde>(source->dims(), source->config());
  nn::copy_state(*other, *source);
  other->add_remap(RemapConfig{}, gen);
  EXPECT_GT((source->drift(a, s) - other->drift(a, s)).abs().max().item<double>(), 1e-3);
}

TEST(Remap, IdentityInitNeedsOneHiddenLayerWideEnough) {
  RemapConfig remap;
  remap.init = RemapInit::identity;
  remap.n_hidden = 2;
  EXPECT_THROW(remap.validate("remap", 4), BadInput);
  remap.n_hidden = 1;
  remap.width = 7;
  EXPECT_THROW(remap.validate("remap", 4), BadInput);
  remap.width = 8;
  EXPECT_NO_THROW(remap.validate("remap", 4));
  EXPECT_THROW(ConfigReader::read(YAML::Load("{init: zeros}"), "remap", remap), BadInput);
}

TEST(CopyState, CopiesParametersAndBuffersAndRejectsMissingNames) {
  auto a = cartpole_ode(6), b = cartpole_ode(7);
  nn::Standardizer st = nn::Standardizer::identity(4, 1);
  st.obs_mean = torch::tensor({1.0f, 2.0f, 3.0f, 4.0f});
  a->set_standardizer(st);
  nn::copy_state(*b, *a);
  for (const auto& p : a->named_parameters()) EXPECT_TRUE(torch::equal(p.value(), b->named_parameters()[p.key()]));
  EXPECT_TRUE(torch::equal(b->standardizer().obs_mean, st.obs_mean));
  auto gen = nn::make_generator(8);
  a->add_remap(RemapConfig{}, gen);
  EXPECT_THROW(nn::copy_state(*b, *a), Error);  // b has no remap
}

}  // namespace ndrl::dynamics
