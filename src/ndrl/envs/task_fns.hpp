// Batched reward and termination functions on tensors, for planners and MBPO
// (envs-and-cartpole.md §1.7, mujoco-pipeline.md §5 and §9.3). Shapes: obs and next_obs
// [..., S], act [..., A]; results [...] (reward float32, terminated bool).
#pragma once

#include <ATen/core/Tensor.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "ndrl/envs/env.hpp"
#include "ndrl/envs/task_facts.hpp"

namespace ndrl::envs {

// How the forward-progress term is read from observations (TaskOptions::reward_feature).
enum class RewardFeature { faithful, corrected };
inline constexpr std::array<std::pair<RewardFeature, const char*>, 2> enum_names(RewardFeature) {
  return {{{RewardFeature::faithful, "faithful"}, {RewardFeature::corrected, "corrected"}}};
}
// Termination in POMDP variants (TaskOptions::pomdp_termination).
enum class PomdpTermination { never, observable };
inline constexpr std::array<std::pair<PomdpTermination, const char*>, 2> enum_names(PomdpTermination) {
  return {{{PomdpTermination::never, "never"}, {PomdpTermination::observable, "observable"}}};
}

struct TaskOptions {
  // How the forward-progress term is read from observations:
  //  faithful  - (next[0] - obs[0]) / dt on observation feature 0, whatever it is (the authors'
  //              code; in no-pos variants feature 0 is an angle, spec §5 quirk);
  //  corrected - x when it is observed; otherwise the observed forward velocity, averaged over
  //              the step as (v_t + v_{t+1}) / 2.
  RewardFeature reward_feature = RewardFeature::faithful;
  // Termination in POMDP variants:
  //  never      - they never terminate (the authors' MBPO, spec §9.3);
  //  observable - the env's rules on whichever of their inputs are observed.
  PomdpTermination pomdp_termination = PomdpTermination::never;

  template <class V>
  void fields(V& v) {
    v("reward_feature", reward_feature);
    v("pomdp_termination", pomdp_termination);
  }
};

class TaskFns {
 public:
  TaskFns(EnvSpec spec, TaskOptions options);

  at::Tensor reward(const at::Tensor& obs, const at::Tensor& act, const at::Tensor& next_obs) const;
  at::Tensor terminated(const at::Tensor& next_obs) const;

  const EnvSpec& spec() const { return spec_; }

 private:
  at::Tensor feature(const at::Tensor& obs, int full_index) const;

  EnvSpec spec_;
  TaskOptions options_;
  const TaskFacts* facts_ = nullptr;  // MuJoCo families; nullptr for CartPole
};

}  // namespace ndrl::envs
