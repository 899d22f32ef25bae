#include <gtest/gtest.h>
#include <torch/torch.h>

#include "ndrl/agents/batch_evaluation.hpp"
#include "ndrl/envs/registry.hpp"

namespace ndrl::agents {
namespace {

// A fixed linear feedback law (no network: the same numbers at any batch size).
at::Tensor feedback(const at::Tensor& s) {
  const auto w = torch::tensor({0.3f, 0.5f, 4.0f, 1.2f});
  return (s * w).sum(1, true).clamp(-1.0, 1.0);
}

std::unique_ptr<envs::Env> episode_env(int e) { return envs::make_env("stoch-cartpole", 1000 + e); }

}  // namespace

// Batched episodes give exactly the episodes run one at a time, each in its own env.
TEST(BatchEvaluation, EqualsEpisodesRunOneByOne) {
  const auto all = evaluate_batched(feedback, episode_env, 40, 0, 0);
  const auto chunked = evaluate_batched(feedback, episode_env, 40, 0, 7);
  std::vector<double> returns;
  for (int e = 0; e < 40; ++e) {
    auto env = episode_env(e);
    auto obs = env->reset();
    double ret = 0.0;
    while (true) {
      const auto a = feedback(torch::from_blob(obs.data(), {1, 4}, torch::kFloat));
      const auto r = env->step({a.item<float>()});
      ret += r.reward;
      obs = r.obs;
      if (r.terminated || r.truncated) break;
    }
    returns.push_back(ret);
  }
  EXPECT_EQ(all.returns, returns);
  EXPECT_EQ(chunked.returns, returns);
  ASSERT_EQ(all.lengths.size(), 40u);
  EXPECT_EQ(all.lengths[3], static_cast<int>(returns[3]));  // CartPole: one reward per step
  // The cart-force noise (std 12) ends episodes at different times: rows leave the batch.
  EXPECT_GT(all.std_return, 0.0);
}

TEST(BatchEvaluation, SummaryIsMeanAndPopulationStd) {
  PolicyEvaluation e;
  e.returns = {1.0, 2.0, 3.0, 10.0};
  e.lengths = {1, 2, 3, 10};
  summarise(e);
  EXPECT_DOUBLE_EQ(e.mean_return, 4.0);
  EXPECT_DOUBLE_EQ(e.std_return, std::sqrt((9.0 + 4.0 + 1.0 + 36.0) / 4.0));
  EXPECT_DOUBLE_EQ(e.mean_length, 4.0);
}

TEST(BatchEvaluation, MaxStepsCapsEveryEpisode) {
  const auto e = evaluate_batched(feedback, episode_env, 5, 3);
  for (int len : e.lengths) EXPECT_LE(len, 3);
}

}  // namespace ndrl::agents
