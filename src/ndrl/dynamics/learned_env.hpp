// An env whose dynamics are a learned transition model (envs-and-cartpole.md §1.1.6): it
// resets from the real env's reset distribution, steps through the model in raw units (the
// model's standardizer applied around it, its noise sampled from the env's own seeded stream),
// and takes reward, termination and truncation from the task functions and the real spec.
#pragma once

#include <ATen/core/Generator.h>

#include <memory>

#include "ndrl/dynamics/transition_model.hpp"
#include "ndrl/envs/env.hpp"
#include "ndrl/envs/task_fns.hpp"

namespace ndrl::dynamics {

class LearnedEnv final : public envs::Env {
 public:
  // sample = false steps the model deterministically (drift only / means).
  LearnedEnv(std::unique_ptr<envs::Env> real, std::shared_ptr<TransitionModel> model, envs::TaskOptions task,
             bool sample, std::uint64_t seed);

  const envs::EnvSpec& spec() const override { return spec_; }
  envs::Obs reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  envs::StepResult step(const envs::Action& action) override;
  int elapsed_steps() const override { return steps_; }

 private:
  std::unique_ptr<envs::Env> real_;
  std::shared_ptr<TransitionModel> model_;
  envs::TaskFns task_;
  envs::EnvSpec spec_;
  bool sample_;
  at::Generator gen_;
  nn::Standardizer scale_;
  ModelState state_;
  at::Tensor obs_;  // [1, S] raw
  int steps_ = 0;
};

}  // namespace ndrl::dynamics
