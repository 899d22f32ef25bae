#include "ndrl/train/windows.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "ndrl/envs/registry.hpp"
#include "ndrl/nn/init.hpp"
#include "ndrl/train/early_stopper.hpp"

namespace ndrl::train {
namespace {
Episode counting_episode(int L) {  // obs_t = [t], a_t = [100 + t]
  Episode ep;
  for (int t = 0; t <= L; ++t) ep.obs.push_back({static_cast<float>(t)});
  for (int t = 0; t < L; ++t) ep.actions.push_back({static_cast<float>(100 + t)});
  return ep;
}
}  // namespace

TEST(Windows, CutsBlocksAndAnOverlappingTail) {
  bool tail = false;
  const auto w = cut_episode(counting_episode(23), 10, &tail);  // 23 actions: blocks 0..9, 10..19, tail 13..22
  ASSERT_EQ(w.size(), 3u);
  EXPECT_TRUE(tail);
  EXPECT_EQ(w[0].first.front()[0], 0.0f);
  EXPECT_EQ(w[1].first.front()[0], 10.0f);
  EXPECT_EQ(w[1].second.back()[0], 119.0f);
  EXPECT_EQ(w[2].first.front()[0], 13.0f);
  EXPECT_EQ(w[2].first.back()[0], 22.0f);
  EXPECT_EQ(w[2].second.back()[0], 122.0f);
  EXPECT_EQ(cut_episode(counting_episode(20), 10, &tail).size(), 2u);
  EXPECT_FALSE(tail);
  EXPECT_TRUE(cut_episode(counting_episode(9), 10, &tail).empty());
}

TEST(Windows, RoutesWholeEpisodesAndTailsToTrainAsCoded) {
  WindowBuffer train(100, 10, 1, 1), val(100, 10, 1, 1);
  Rng rng(1);
  store_episode(counting_episode(23), 10, 1.0, true, train, val, rng);  // val_ratio 1: blocks to val
  EXPECT_EQ(val.size(), 2);
  EXPECT_EQ(train.size(), 1);  // the tail window always goes to train (the authors' quirk)
  store_episode(counting_episode(23), 10, 1.0, false, train, val, rng);
  EXPECT_EQ(val.size(), 5);
  store_episode(counting_episode(23), 10, 0.0, true, train, val, rng);
  EXPECT_EQ(train.size(), 4);
}

TEST(Windows, BufferIsAFifoOfFixedCapacity) {
  WindowBuffer buffer(3, 10, 1, 1);
  bool tail = false;
  for (const auto& w : cut_episode(counting_episode(50), 10, &tail)) buffer.push(w.first, w.second);
  EXPECT_EQ(buffer.size(), 3);
  const auto all = buffer.all();  // windows starting at 20, 30, 40, oldest first
  EXPECT_EQ(all.obs[0][0][0].item<float>(), 20.0f);
  EXPECT_EQ(all.obs[2][0][0].item<float>(), 40.0f);
  auto gen = nn::make_generator(1);
  const auto s = buffer.sample(2, gen);
  EXPECT_EQ(s.size(), 2);
  EXPECT_NE(s.obs[0][0][0].item<float>(), s.obs[1][0][0].item<float>());  // without replacement
}

// envs-and-cartpole.md §3.2: every window has 20 states of one episode, never the episode's
// last state, consecutive under the env's own dynamics.
TEST(Windows, CartPoleRandomWindowsFollowTheProtocol) {
  auto env = envs::make_env("det-cartpole", 3);
  Rng rng(4);
  const auto w = collect_random_windows(*env, 300, 20, rng);
  ASSERT_EQ(w.obs.sizes(), (std::vector<std::int64_t>{300, 20, 4}));
  // Only an episode of exactly 20 states is kept whole, terminal state included; its last
  // action is then the zero padding. Every other state lies inside the thresholds.
  const auto early = w.obs.slice(1, 0, 19);
  EXPECT_LE(early.select(2, 0).abs().max().item<float>(), 2.4f);
  EXPECT_LE(early.select(2, 2).abs().max().item<float>(), 0.2094396f);
  const auto last = w.obs.select(1, 19);
  const auto outside = (last.select(1, 0).abs() > 2.4f) | (last.select(1, 2).abs() > 0.2094396f);
  EXPECT_GT(outside.sum().item<int>(), 0);  // such whole episodes occur (lengths near 19 are common)
  EXPECT_EQ(w.actions.select(1, 19).select(1, 0).masked_select(outside).abs().sum().item<float>(), 0.0f);
  // Consecutive states obey x_{t+1} = x_t + 0.02 x_dot_t.
  const auto x = w.obs.select(2, 0), xd = w.obs.select(2, 1);
  const auto err = (x.slice(1, 1, 20) - x.slice(1, 0, 19) - 0.02 * xd.slice(1, 0, 19)).abs().max().item<float>();
  EXPECT_LT(err, 1e-5f);
  // Actions uniform in [-1, 1]: mean 0, std 1/sqrt(3) (spec §11: window action std 0.576 with padding).
  EXPECT_NEAR(w.actions.mean().item<float>(), 0.0f, 0.03f);
  EXPECT_NEAR(w.actions.std().item<float>(), 0.577f, 0.02f);
}

TEST(EarlyStopper, PatienceScheduleAndCounterRules) {
  EXPECT_EQ(ode_patience(0), 15);
  EXPECT_EQ(ode_patience(11), 4);
  EXPECT_EQ(ode_patience(12), 3);
  EXPECT_EQ(ode_patience(50), 3);
  EXPECT_EQ(ode_patience(0, /*one_based=*/true), 14);
  EarlyStopper s(2);
  EXPECT_FALSE(s.update(1.0));
  EXPECT_FALSE(s.update(1.0));  // equal: no change
  EXPECT_FALSE(s.update(1.5));  // counter 1
  EXPECT_FALSE(s.update(0.5));  // new best, counter reset
  EXPECT_FALSE(s.update(0.6));
  EXPECT_TRUE(s.update(0.7));
  EXPECT_DOUBLE_EQ(s.best(), 0.5);
}

}  // namespace ndrl::train
