#include "ndrl/agents/mbpo.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>

#include "ndrl/core/config.hpp"

namespace ndrl::agents {

void MbpoConfig::validate(const std::string& prefix) const {
  require(exploration_steps >= 0, join_field(prefix, "exploration_steps"), exploration_steps, "must be >= 0");
  require(retrain_every >= 1, join_field(prefix, "retrain_every"), retrain_every, "must be >= 1");
  require(rollout_batch >= 1, join_field(prefix, "rollout_batch"), rollout_batch, "must be >= 1");
  require(horizon_max_epoch > horizon_min_epoch, join_field(prefix, "horizon_max_epoch"), horizon_max_epoch,
          "must exceed horizon_min_epoch");
  require(max_horizon >= 1, join_field(prefix, "max_horizon"), max_horizon, "must be >= 1");
  require(real_ratio >= 0 && real_ratio <= 1, join_field(prefix, "real_ratio"), real_ratio, "must be in [0, 1]");
  require(updates_per_step >= 0, join_field(prefix, "updates_per_step"), updates_per_step, "must be >= 0");
  require(min_pool >= 1, join_field(prefix, "min_pool"), min_pool, "must be >= 1");
  require(update_throttle > 0, join_field(prefix, "update_throttle"), update_throttle, "must be > 0");
  require(env_pool_capacity >= 1, join_field(prefix, "env_pool_capacity"), env_pool_capacity, "must be >= 1");
  require(retain_epochs >= 1, join_field(prefix, "retain_epochs"), retain_epochs, "must be >= 1");
}

int rollout_horizon(const MbpoConfig& c, int epoch) {
  const double h = 1.0 + static_cast<double>(epoch - c.horizon_min_epoch) / (c.horizon_max_epoch - c.horizon_min_epoch) *
                             (c.max_horizon - 1);
  return static_cast<int>(std::min(std::max(h, 1.0), static_cast<double>(c.max_horizon)));
}

std::int64_t model_pool_capacity(const MbpoConfig& c, int horizon, int epoch_length) {
  return static_cast<std::int64_t>(horizon) * c.rollout_batch * std::max(1, epoch_length / c.retrain_every) *
         c.retain_epochs;
}

RolloutReport rollout_model(dynamics::TransitionModel& model, Sac& agent, const ReplayBuffer& env_pool,
                            ReplayBuffer& model_pool, const envs::TaskFns& task, int horizon, int rollout_batch,
                            at::Generator& gen, Rng& rng) {
  if (!model.predicts_reward() || model.latent())
    throw BadInput("MBPO's rollouts need a state-space model that predicts reward (the ensemble, ens); " +
                   model.kind() + " does not");
  torch::NoGradGuard no_grad;
  RolloutReport report;
  auto obs = env_pool.sample_with_replacement(rollout_batch, rng).obs;  // [B, S]
  for (int h = 0; h < horizon && obs.size(0) > 0; ++h) {
    const auto action = agent.sample(obs, gen).action;
    const auto draw = model.step({obs, {}}, action, gen);
    const auto terminated = task.terminated(draw.obs);  // [B] bool
    model_pool.push_batch(obs, action, draw.reward, draw.obs, terminated);
    report.transitions += obs.size(0);
    ++report.steps;
    obs = draw.obs.index({terminated.logical_not()});
  }
  return report;
}

ReplayBatch mixed_batch(const ReplayBuffer& env_pool, const ReplayBuffer& model_pool, int batch, double real_ratio,
                        Rng& rng) {
  const auto n_real = static_cast<std::int64_t>(batch * real_ratio);
  if (model_pool.size() == 0) return env_pool.sample(std::max<std::int64_t>(1, n_real), rng);
  const auto model = model_pool.sample_with_replacement(batch - n_real, rng);
  if (n_real == 0) return model;
  const auto real = env_pool.sample(n_real, rng);
  return {torch::cat({real.obs, model.obs}), torch::cat({real.action, model.action}),
          torch::cat({real.reward, model.reward}), torch::cat({real.next_obs, model.next_obs}),
          torch::cat({real.mask, model.mask})};
}

}  // namespace ndrl::agents
