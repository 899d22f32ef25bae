// Batched reward and termination functions on tensors, for planners and MBPO
// (envs-and-cartpole.md §1.7, mujoco-pipeline.md §5 and §9.3). Shapes: obs and next_obs
// [..., S], act [..., A]; results [...] (reward float32, terminated bool).
#pragma once

#include <ATen/core/Tensor.h>

#include <string>
#include <vector>

#include "ndrl/envs/env.hpp"
#include "ndrl/envs/task_facts.hpp"

namespace ndrl::envs {

struct TaskOptions {
  // How the forward-progress term is read from observations:
  //  faithful  - (next[0] - obs[0]) / dt on observation feature 0, whatever it is (the authors'
  //              code; in no-pos variants feature 0 is an angle, spec §5 quirk);
  //  corrected - x when it is observed; otherwise the observed forward velocity, averaged over
  //              the step as (v_t + v_{t+1}) / 2.
  std::string reward_feature = "faithful";
  // Termination in POMDP variants:
  //  never      - they never terminate (the authors' MBPO, spec §9.3);
  //  observable - the env's rules on whichever of their inputs are observed.
  std::string pomdp_termination = "never";

  template <class V>
  void fields(V& v) {
    v("reward_feature", reward_feature);
    v("pomdp_termination", pomdp_termination);
  }
  void validate(const std::string& prefix) const;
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
