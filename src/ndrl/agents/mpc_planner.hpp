// The MPC planner of the paper's Algorithm 1 (mujoco-pipeline.md §5): K candidate rollouts of
// H steps through a learned transition model, actions sampled from the SAC actor, the planning
// reward summed with discount gamma and a terminal value min(Q1, Q2) of the online critic; the
// executed action is the first action of the best candidate.
#pragma once

#include <ATen/core/Generator.h>
#include <ATen/core/Tensor.h>

#include <string>

#include "ndrl/dynamics/transition_model.hpp"
#include "ndrl/envs/env.hpp"
#include "ndrl/envs/task_fns.hpp"
#include "ndrl/nn/fused.hpp"
#include "ndrl/nn/normalizer.hpp"

namespace ndrl::agents {

class Sac;

// The action a_H the terminal value is taken at (MpcConfig::terminal_action).
enum class TerminalAction { code, sample, mean };
inline constexpr std::array<std::pair<TerminalAction, const char*>, 3> enum_names(TerminalAction) {
  return {{{TerminalAction::code, "code"}, {TerminalAction::sample, "sample"}, {TerminalAction::mean, "mean"}}};
}

struct MpcConfig {
  int population = 1700;  // K (swimmer 1000)
  int horizon = 10;       // H
  double gamma = 0.99;
  // faithful: the env's reward formula applied to the predicted NORMALISED observations, the
  //   forward term read from feature 0 whatever it is (the code's quirk, spec §5 and §11 item 8);
  // corrected: the predicted observations mapped back to raw units, the forward term from x or,
  //   where x is hidden, the observed x-velocity (envs::TaskOptions reward_feature corrected).
  envs::RewardFeature reward = envs::RewardFeature::faithful;
  // The action a_H the terminal value is taken at (spec §11 item 7):
  //   code   - a sample from pi for latent models (lode, lsde), pi's mean for the others;
  //   sample - always a sample (the paper); mean - always the mean.
  TerminalAction terminal_action = TerminalAction::code;
  // The candidate rollouts' matrix products (nn/fused.hpp): f32, or bf16 weights and activations
  // with float32 accumulation (CPUs with AVX512_BF16 only). Training stays float32.
  nn::Precision precision = nn::Precision::f32;
  // With precision bf16: also plan each step in f32 on a copy of the generator (the same draws)
  // and count how often the two pick the same candidate and the f32 value lost by bf16's pick
  // (MpcPlanner::comparison). The executed plan and its draws are those of bf16 alone.
  bool compare_f32 = false;

  template <class V>
  void fields(V& v) {
    v("population", population);
    v("horizon", horizon);
    v("gamma", gamma);
    v("reward", reward);
    v("terminal_action", terminal_action);
    v("precision", precision);
    v("compare_f32", compare_f32);
  }
  void validate(const std::string& prefix) const;
};

struct PlanResult {
  at::Tensor action;         // [1, A] the executed action A[k*, 0], raw units
  double best_value = 0.0;   // G[k*]
  double mean_value = 0.0;   // mean_k G[k]
  std::int64_t best = 0;     // k*
};

// bf16 against f32 on the same plan inputs and draws (MpcConfig::compare_f32).
struct PrecisionComparison {
  std::int64_t plans = 0;
  std::int64_t same_choice = 0;  // plans where bf16's k* is f32's k*
  double value_lost = 0.0;       // sum over plans of G_f32[k*_f32] - G_f32[k*_bf16] (>= 0)
};

class MpcPlanner {
 public:
  // `spec` gives the reward formula (family, dt, which features are observed) and the sizes.
  MpcPlanner(const MpcConfig& config, const envs::EnvSpec& spec);

  // `state`: the model state at the real step, batch 1 (obs [1, S] in model coordinates; for
  // lode/lsde, latent [1, L] = the filtered z_t). `stats`: the model's standardizer (model <->
  // raw units, for the corrected reward and the model's action coordinates). Every draw (actor
  // samples, SDE noise) comes from `gen`, in the order: per step the actor's [K, A] normals, then
  // the model's noise; then the terminal action's normals when it is sampled. On N > 1 LibTorch
  // threads the population is split into N contiguous parts run in parallel, each drawing in that
  // order from its own generator seeded by N draws from `gen`. Runs under c10::InferenceMode; the
  // returned action is an ordinary tensor.
  PlanResult plan(dynamics::TransitionModel& model, const dynamics::ModelState& state, Sac& agent,
                  const nn::Standardizer& stats, at::Generator& gen);

  const MpcConfig& config() const { return config_; }
  // Totals since the last reset (compare_f32 only).
  const PrecisionComparison& comparison() const { return comparison_; }
  void reset_comparison() { comparison_ = {}; }

 private:
  bool samples_terminal_action(const dynamics::TransitionModel& model) const;
  PlanResult run(dynamics::TransitionModel& model, const dynamics::ModelState& state, Sac& agent,
                 const nn::Standardizer& stats, at::Generator& gen, nn::Precision precision);
  // Candidates [begin, end): their first actions, rewards and returns into the members' rows.
  void rollout(dynamics::TransitionModel& model, const dynamics::ModelState& state, Sac& agent,
               const nn::Standardizer& stats, at::Generator& gen, std::int64_t begin, std::int64_t end);

  MpcConfig config_;
  envs::TaskFns task_;
  at::Tensor rewards_;    // [K, H] r[k, h], refilled by every plan
  at::Tensor discounts_;  // [H] gamma^h
  at::Tensor returns_;    // [K] G[k]
  at::Tensor first_actions_;  // [K, A] A[k, 0]
  nn::Precision precision_;
  PrecisionComparison comparison_;
};

}  // namespace ndrl::agents
