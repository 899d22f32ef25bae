// MBPO (Janner et al., 2019) as the paper's code runs it (mujoco-pipeline.md §9): short
// rollouts of a Gaussian ensemble from real states, a model pool, and SAC trained on mostly
// model data.
#pragma once

#include <ATen/core/Generator.h>

#include <cstdint>
#include <string>

#include "ndrl/agents/replay_buffer.hpp"
#include "ndrl/agents/sac.hpp"
#include "ndrl/core/rng.hpp"
#include "ndrl/dynamics/transition_model.hpp"
#include "ndrl/envs/task_fns.hpp"

namespace ndrl::agents {

struct MbpoConfig {
  int exploration_steps = 5000;   // untrained actor's samples before epoch 0 (not counted)
  int retrain_every = 250;        // real steps between ensemble fits and rollouts
  int rollout_batch = 100000;     // start states per rollout, with replacement from the env pool
  // Rollout horizon h(i) = int(min(max(1 + (i - e_min) / (e_max - e_min) (h_max - 1), 1), h_max)):
  // the code's defaults give 1; the paper's hopper schedule is e_min 20, e_max 100, h_max 15.
  int horizon_min_epoch = 20;
  int horizon_max_epoch = 150;
  int max_horizon = 1;
  double real_ratio = 0.05;       // int(128 x 0.05) = 6 real rows per batch
  int updates_per_step = 20;
  int min_pool = 1000;            // env-pool size before any update
  double update_throttle = 5.0;   // skip a step's updates once this epoch's exceed 5 x counted real steps
  std::int64_t env_pool_capacity = 1000000;
  int retain_epochs = 1;          // model pool = h x rollout_batch x (epoch_length / retrain_every) x this
  bool truncation_is_terminal = true;  // the code's env pool stores done = terminated or truncated (quirk)
  // Termination of the rollouts in POMDP variants (spec §9.3 and difference 21): never, as the
  // code runs it (no rollout row of a no-pos or no-vel env ever ends), or observable: the env's
  // rules on whichever of z, the angle and the state range are observed (all of them in no-vel,
  // the state range's velocities alone in no-pos). Envs with every dimension observed terminate
  // by the env's rules either way.
  envs::PomdpTermination pomdp_termination = envs::PomdpTermination::never;

  template <class V>
  void fields(V& v) {
    v("exploration_steps", exploration_steps);
    v("retrain_every", retrain_every);
    v("rollout_batch", rollout_batch);
    v("horizon_min_epoch", horizon_min_epoch);
    v("horizon_max_epoch", horizon_max_epoch);
    v("max_horizon", max_horizon);
    v("real_ratio", real_ratio);
    v("updates_per_step", updates_per_step);
    v("min_pool", min_pool);
    v("update_throttle", update_throttle);
    v("env_pool_capacity", env_pool_capacity);
    v("retain_epochs", retain_epochs);
    v("truncation_is_terminal", truncation_is_terminal);
    v("pomdp_termination", pomdp_termination);
  }
  void validate(const std::string& prefix) const;
};

// h(i) for the 0-based epoch i.
int rollout_horizon(const MbpoConfig& config, int epoch);
// Model-pool capacity at horizon h.
std::int64_t model_pool_capacity(const MbpoConfig& config, int horizon, int epoch_length);

struct RolloutReport {
  std::int64_t transitions = 0;  // pushed into the model pool
  int steps = 0;                 // rollout steps taken (fewer than h once every row terminated)
};

// From `rollout_batch` env-pool states drawn with replacement: per step a stochastic actor
// action, the model's sampled step to (r, s') (the ensemble: one elite's Gaussian draw),
// termination by `task` on s'; every row is pushed and only the non-terminated ones go on.
// Draws: rows from `rng`, actor and model noise from `gen`. The model must predict reward and
// not be latent (BadInput otherwise).
RolloutReport rollout_model(dynamics::TransitionModel& model, Sac& agent, const ReplayBuffer& env_pool,
                            ReplayBuffer& model_pool, const envs::TaskFns& task, int horizon, int rollout_batch,
                            at::Generator& gen, Rng& rng);

// int(batch x real_ratio) real rows without replacement and the rest model rows with
// replacement (all real ones while the model pool is empty).
ReplayBatch mixed_batch(const ReplayBuffer& env_pool, const ReplayBuffer& model_pool, int batch, double real_ratio,
                        Rng& rng);

}  // namespace ndrl::agents
