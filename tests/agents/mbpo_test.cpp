#include <gtest/gtest.h>
#include <torch/torch.h>

#include "ndrl/agents/mbpo.hpp"
#include "ndrl/dynamics/gaussian_ensemble.hpp"
#include "ndrl/envs/registry.hpp"
#include "ndrl/nn/init.hpp"

namespace ndrl::agents {
namespace {

ReplayBuffer filled(std::int64_t capacity, std::int64_t n, int S, int A) {
  ReplayBuffer b(capacity, S, A);
  const auto idx = torch::arange(n, torch::kFloat).unsqueeze(1);  // row i holds the value i
  b.push_batch(idx.expand({n, S}), idx.expand({n, A}), idx.squeeze(1), idx.expand({n, S}) + 0.5,
               torch::zeros({n}, torch::kBool));
  return b;
}

}  // namespace

// mujoco-pipeline.md §9.2: the code's defaults give horizon 1 everywhere; the paper's hopper
// schedule (e_min 20, e_max 100, h_max 15) reaches int(14.825) = 14 at epoch 99.
TEST(Mbpo, RolloutHorizonScheduleAndPoolCapacity) {
  MbpoConfig c;
  for (int i : {0, 20, 99}) EXPECT_EQ(rollout_horizon(c, i), 1);
  c.horizon_max_epoch = 100;
  c.max_horizon = 15;
  EXPECT_EQ(rollout_horizon(c, 0), 1);
  EXPECT_EQ(rollout_horizon(c, 20), 1);
  EXPECT_EQ(rollout_horizon(c, 21), 1);   // 1.175
  EXPECT_EQ(rollout_horizon(c, 60), 8);   // 1 + 40/80 * 14 = 8
  EXPECT_EQ(rollout_horizon(c, 99), 14);
  EXPECT_EQ(rollout_horizon(c, 150), 15);
  EXPECT_EQ(model_pool_capacity(MbpoConfig{}, 1, 5000), 2000000);
  EXPECT_EQ(model_pool_capacity(MbpoConfig{}, 3, 5000), 6000000);
}

TEST(Mbpo, MixedBatchIsSixRealAndTheRestModelRows) {
  const auto env_pool = filled(100, 50, 2, 1);
  ReplayBuffer model_pool = filled(1000, 300, 2, 1);
  Rng rng(1);
  const auto b = mixed_batch(env_pool, model_pool, 128, 0.05, rng);
  ASSERT_EQ(b.obs.size(0), 128);
  EXPECT_LT(b.obs.slice(0, 0, 6).max().item<float>(), 50.0f);  // the first 6 come from the env pool
  const auto real = b.obs.slice(0, 0, 6).select(1, 0);
  EXPECT_EQ(std::get<0>(at::_unique(real)).numel(), 6);  // without replacement
  const ReplayBuffer empty(10, 2, 1);
  EXPECT_EQ(mixed_batch(env_pool, empty, 128, 0.05, rng).obs.size(0), 6);  // no model data yet
}

TEST(ReplayBuffer, PushBatchWrapsAndResizedKeepsTheNewestInOrder) {
  ReplayBuffer b = filled(8, 11, 1, 1);  // rows 0..10 into 8 slots: 3..10 remain
  EXPECT_EQ(b.size(), 8);
  const auto r = b.resized(5);  // newest five: 6..10, oldest first
  std::vector<std::int64_t> pos{0, 1, 2, 3, 4};
  const auto rows = r.rows(pos).obs.squeeze(1);
  EXPECT_TRUE(torch::equal(rows, torch::tensor({6.0f, 7.0f, 8.0f, 9.0f, 10.0f})));
  EXPECT_TRUE(torch::equal(r.rows(pos).next_obs.squeeze(1), rows + 0.5));
  const auto grown = b.resized(20);
  EXPECT_EQ(grown.size(), 8);
  EXPECT_FLOAT_EQ(grown.rows({0}).obs.item<float>(), 3.0f);
}

// resized copies in blocks of 65,536 rows: a wrapped ring of 200,000 keeps every row, in order,
// across the block boundaries, growing and shrinking.
TEST(ReplayBuffer, ResizedKeepsOrderAcrossItsCopyBlocks) {
  const ReplayBuffer b = filled(200000, 300000, 1, 1);  // 100,000..299,999 remain, wrapped
  const auto all_rows = [](const ReplayBuffer& r) {
    std::vector<std::int64_t> pos(static_cast<std::size_t>(r.size()));
    for (std::size_t i = 0; i < pos.size(); ++i) pos[i] = static_cast<std::int64_t>(i);
    return r.rows(pos);
  };
  const auto grown = b.resized(250000);
  ASSERT_EQ(grown.size(), 200000);
  const auto g = all_rows(grown);
  EXPECT_TRUE(torch::equal(g.obs.squeeze(1), torch::arange(100000, 300000, torch::kFloat)));
  EXPECT_TRUE(torch::equal(g.next_obs.squeeze(1), g.obs.squeeze(1) + 0.5));
  EXPECT_TRUE(torch::equal(g.mask, torch::ones({200000, 1})));
  const auto shrunk = b.resized(70000);
  ASSERT_EQ(shrunk.size(), 70000);
  EXPECT_TRUE(torch::equal(all_rows(shrunk).action.squeeze(1), torch::arange(230000, 300000, torch::kFloat)));
}

// Every rollout row is stored; on swimmer (never terminates) all of them go on for h steps.
TEST(Mbpo, RolloutPushesEveryRowAndStopsTerminatedOnes) {
  for (const std::string env_name : {"swimmer-stiff", "hopper-gauss-wind"}) {
    auto env = envs::make_env(env_name, 0);
    const auto& spec = env->spec();
    auto gen = nn::make_generator(2);
    dynamics::GaussianEnsemble model({spec.obs_dim, spec.act_dim, spec.dt_s}, dynamics::EnsembleConfig{}, gen);
    Sac agent(SacDims::from_env(spec), SacConfig::mujoco(spec.family), 3);
    ReplayBuffer env_pool(1000, spec.obs_dim, spec.act_dim);
    Rng rng(4);
    auto o = env->reset();
    for (int t = 0; t < 200; ++t) {
      const auto a = envs::uniform_action(spec, rng);
      const auto r = env->step(a);
      env_pool.push(o, a, r.reward, r.obs, r.terminated);
      o = r.terminated || r.truncated ? env->reset() : r.obs;
    }
    ReplayBuffer model_pool(10000, spec.obs_dim, spec.act_dim);
    const envs::TaskFns task(spec, envs::TaskOptions{});
    const auto report = rollout_model(model, agent, env_pool, model_pool, task, 3, 500, gen, rng);
    EXPECT_EQ(report.transitions, model_pool.size());
    if (env_name == "swimmer-stiff") {
      EXPECT_EQ(report.transitions, 1500);
    } else {  // an untrained model predicts unhealthy hoppers: rows drop out
      EXPECT_GE(report.transitions, 500);
      EXPECT_LE(report.transitions, 1500);
      const auto masks = model_pool.rows({0, 1, 2}).mask;
      EXPECT_TRUE(((masks == 0) | (masks == 1)).all().item<bool>());
    }
  }
}

}  // namespace ndrl::agents
