// The TransitionModel contract (dynamics/transition_model.hpp), checked the same way for all five
// models: step shapes, the capabilities the callers ask (latent, stochastic, predicts reward) against what the
// model does, determinism under a fixed generator, a checkpoint round trip, and filter against
// step.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <functional>
#include <memory>
#include <sstream>
#include <string>

#include "ndrl/dynamics/gaussian_ensemble.hpp"
#include "ndrl/dynamics/latent_ode.hpp"
#include "ndrl/dynamics/latent_sde.hpp"
#include "ndrl/dynamics/neural_ode.hpp"
#include "ndrl/dynamics/neural_sde.hpp"
#include "ndrl/nn/init.hpp"

namespace ndrl::dynamics {
namespace {

constexpr int kObs = 5, kAct = 2, kBatch = 7;
const ModelDims kDims{kObs, kAct, 0.05};

std::shared_ptr<NeuralOde> make_ode(std::uint64_t seed) {
  NeuralOdeConfig c;
  c.width = 16;
  auto m = std::make_shared<NeuralOde>(kDims, c);
  auto gen = nn::make_generator(seed);
  nn::init_default(*m, gen);
  return m;
}

std::shared_ptr<LatentOde> make_lode(std::uint64_t seed) {
  LatentOdeConfig c;
  c.latent_dim = 6;
  c.encoder_hidden = 8;
  c.field_width = 16;
  auto m = std::make_shared<LatentOde>(kDims, c);
  auto gen = nn::make_generator(seed);
  nn::init_default(*m, gen);
  return m;
}

// An SDE model over its drift model, its generator part (diffusion, emission) initialised from
// seed + 1.
template <class Sde, class Drift, class Config>
std::shared_ptr<TransitionModel> sde_over(std::shared_ptr<Drift> drift, Config config, std::uint64_t seed) {
  config.width = 16;
  auto m = std::make_shared<Sde>(std::move(drift), config);
  auto gen = nn::make_generator(seed + 1);
  m->init_generator(gen);
  return m;
}

// Each model, built from `seed`, and what it promises.
struct Kind {
  std::string name;
  std::function<std::shared_ptr<TransitionModel>(std::uint64_t)> make;
  bool latent, stochastic, predicts_reward;
};

std::vector<Kind> kinds() {
  return {
      {"ode", [](std::uint64_t s) { return std::static_pointer_cast<TransitionModel>(make_ode(s)); }, false, false, false},
      {"sde", [](std::uint64_t s) { return sde_over<NeuralSde>(make_ode(s), NeuralSdeConfig{}, s); }, false, true, false},
      {"lode", [](std::uint64_t s) { return std::static_pointer_cast<TransitionModel>(make_lode(s)); }, true, false, false},
      {"lsde", [](std::uint64_t s) { return sde_over<LatentSde>(make_lode(s), LatentSdeConfig{}, s); }, true, true, false},
      {"ens",
       [](std::uint64_t s) {
         EnsembleConfig c;
         c.members = 3;
         c.elites = 2;
         c.hidden = {16, 16};
         c.weight_decay = {1e-4, 1e-4, 1e-4};
         auto gen = nn::make_generator(s);
         return std::static_pointer_cast<TransitionModel>(std::make_shared<GaussianEnsemble>(kDims, c, gen));
       },
       false, true, true},
  };
}

class ModelContract : public ::testing::TestWithParam<Kind> {
 protected:
  ModelContract() {
    auto gen = nn::make_generator(99);
    obs_ = at::normal(0.0, 1.0, {kBatch, kObs}, gen);
    act_ = at::rand({kBatch, kAct}, gen) * 2 - 1;
  }
  at::Tensor obs_, act_;
};

TEST_P(ModelContract, StepShapesAndCapabilities) {
  torch::NoGradGuard no_grad;
  const Kind& k = GetParam();
  auto model = k.make(1);
  EXPECT_EQ(model->kind(), k.name);
  EXPECT_EQ(model->latent(), k.latent);
  EXPECT_EQ(model->stochastic(), k.stochastic);
  auto g = nn::make_generator(2);
  const ModelState s0 = model->init(obs_, g);
  EXPECT_EQ(s0.latent.defined(), k.latent);
  const ModelState s1 = model->step(s0, act_, g);
  EXPECT_EQ(s1.obs.sizes(), (std::vector<std::int64_t>{kBatch, kObs}));
  EXPECT_TRUE(torch::isfinite(s1.obs).all().item<bool>());
  EXPECT_EQ(model->predicts_reward(), k.predicts_reward);
  EXPECT_EQ(s1.reward.defined(), k.predicts_reward);
  if (k.predicts_reward) EXPECT_EQ(s1.reward.sizes(), (std::vector<std::int64_t>{kBatch, 1}));
  if (k.latent) EXPECT_EQ(s1.latent.size(0), kBatch);
  // Stochastic: two generators give two next states; otherwise the generator changes nothing.
  auto g1 = nn::make_generator(3), g2 = nn::make_generator(4);
  const auto a = model->step(s0, act_, g1).obs, b = model->step(s0, act_, g2).obs;
  EXPECT_EQ(!torch::equal(a, b), k.stochastic);
  if (!k.stochastic) EXPECT_TRUE(torch::equal(a, model->step(s0, act_, c10::nullopt).obs));
}

TEST_P(ModelContract, SameGeneratorSameRollout) {
  torch::NoGradGuard no_grad;
  auto model = GetParam().make(5);
  const auto actions = at::rand({kBatch, 4, kAct}, nn::make_generator(6)) * 2 - 1;
  auto g1 = nn::make_generator(7), g2 = nn::make_generator(7);
  const auto r1 = model->rollout(obs_, actions, 5, g1), r2 = model->rollout(obs_, actions, 5, g2);
  EXPECT_EQ(r1.sizes(), (std::vector<std::int64_t>{kBatch, 5, kObs}));
  EXPECT_TRUE(torch::equal(r1, r2));
}

TEST_P(ModelContract, CheckpointRoundTripGivesTheSameSteps) {
  const Kind& k = GetParam();
  auto model = k.make(8);
  auto s = nn::Standardizer::identity(kObs, kAct);
  s.obs_mean = torch::arange(kObs, torch::kFloat) * 0.1;
  model->set_standardizer(s);
  std::stringstream stream;
  {
    torch::serialize::OutputArchive archive;
    model->save(archive);
    archive.save_to(stream);
  }
  auto fresh = k.make(9);
  {
    torch::serialize::InputArchive archive;
    archive.load_from(stream);
    fresh->load(archive);
  }
  torch::NoGradGuard no_grad;
  EXPECT_TRUE(torch::equal(fresh->standardizer().obs_mean, s.obs_mean));
  auto g1 = nn::make_generator(10), g2 = nn::make_generator(10);
  const auto a = model->step(model->init(obs_, g1), act_, g1).obs;
  const auto b = fresh->step(fresh->init(obs_, g2), act_, g2).obs;
  EXPECT_TRUE(torch::equal(a, b));
  // The test can fail: the other seed's model steps elsewhere.
  auto other = k.make(9);
  auto g3 = nn::make_generator(10);
  EXPECT_FALSE(torch::equal(a, other->step(other->init(obs_, g3), act_, g3).obs));
}

// filter(state, o', a): the state after a real step under `a` that showed o'. Latent models
// advance their latent as the deterministic step does; every model then holds o'.
TEST_P(ModelContract, FilterIsTheDeterministicStepHoldingTheRealObservation) {
  torch::NoGradGuard no_grad;
  const Kind& k = GetParam();
  auto model = k.make(11);
  auto g = nn::make_generator(12);
  ModelState state = model->init(obs_, g);
  const auto real = obs_ + 0.5;
  const ModelState filtered = model->filter(state, real, act_);
  EXPECT_TRUE(torch::equal(filtered.obs, real));
  if (k.latent) {
    const ModelState stepped = model->step(state, act_, c10::nullopt);
    EXPECT_TRUE(torch::equal(filtered.latent, stepped.latent));
    // The test can fail: the latent moved.
    EXPECT_FALSE(torch::equal(filtered.latent, state.latent));
  } else {
    EXPECT_FALSE(filtered.latent.defined());
  }
}

INSTANTIATE_TEST_SUITE_P(AllModels, ModelContract, ::testing::ValuesIn(kinds()),
                         [](const ::testing::TestParamInfo<Kind>& info) { return info.param.name; });

}  // namespace
}  // namespace ndrl::dynamics
