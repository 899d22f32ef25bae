#include "ndrl/agents/mpc_planner.hpp"

#include <torch/torch.h>

#include <ATen/Parallel.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "ndrl/agents/sac.hpp"
#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/nn/fused.hpp"
#include "ndrl/nn/init.hpp"

namespace ndrl::agents {

void MpcConfig::validate(const std::string& prefix) const {
  // Far above the paper's K = 1700, H = 10; each candidate step keeps about 1,000 floats of
  // activations alive (a 256-wide net's layers), which bounds what fits in memory.
  require(population >= 1 && population <= 1'000'000, join_field(prefix, "population"), population, "must be in [1, 1000000]");
  require(horizon >= 1 && horizon <= 1000, join_field(prefix, "horizon"), horizon, "must be in [1, 1000]");
  require_fits_in_memory(join_field(prefix, "population"), std::to_string(population),
                         4096.0 * population * (horizon + 1));
  require(gamma >= 0.0 && gamma <= 1.0, join_field(prefix, "gamma"), gamma, "must be in [0, 1]");
  nn::require_precision_supported(precision, join_field(prefix, "precision"));
}

namespace {
// Checked before the task functions are built, so that a bad value is named as a planning field.
const MpcConfig& validated(const MpcConfig& config) {
  config.validate("planning");
  return config;
}

envs::TaskOptions task_options(const MpcConfig& config) {
  envs::TaskOptions options;
  options.reward_feature = config.reward;
  return options;
}
}  // namespace

MpcPlanner::MpcPlanner(const MpcConfig& config, const envs::EnvSpec& spec)
    : config_(validated(config)),
      task_(spec, task_options(config)),
      precision_(config_.precision) {
  const std::int64_t K = config_.population, H = config_.horizon;
  rewards_ = torch::empty({K, H});   // [K, H]
  first_actions_ = torch::empty({K, spec.act_dim});  // [K, A]
  returns_ = torch::empty({K});      // [K]
  discounts_ = torch::empty({H});    // [H]
  for (std::int64_t h = 0; h < H; ++h) discounts_[h] = std::pow(config_.gamma, static_cast<double>(h));
}

bool MpcPlanner::samples_terminal_action(const dynamics::TransitionModel& model) const {
  if (config_.terminal_action == TerminalAction::code) return model.latent();
  return config_.terminal_action == TerminalAction::sample;
}

PlanResult MpcPlanner::plan(dynamics::TransitionModel& model, const dynamics::ModelState& state, Sac& agent,
                            const nn::Standardizer& stats, at::Generator& gen) {
  if (!(config_.compare_f32 && precision_ == nn::Precision::bf16)) return run(model, state, agent, stats, gen, precision_);
  at::Generator copy = gen.clone();
  const PlanResult f32 = run(model, state, agent, stats, copy, nn::Precision::f32);
  at::Tensor f32_returns;
  {
    c10::InferenceMode inference;
    f32_returns = returns_.clone();
  }
  PlanResult result = run(model, state, agent, stats, gen, precision_);
  ++comparison_.plans;
  if (result.best == f32.best) ++comparison_.same_choice;
  comparison_.value_lost += f32.best_value - f32_returns[result.best].item<double>();
  return result;
}

PlanResult MpcPlanner::run(dynamics::TransitionModel& model, const dynamics::ModelState& state, Sac& agent,
                           const nn::Standardizer& stats, at::Generator& gen, nn::Precision precision) {
  const auto& spec = task_.spec();
  const std::int64_t K = config_.population, S = spec.obs_dim;
  if (state.obs.dim() != 2 || state.obs.size(0) != 1 || state.obs.size(1) != S)
    throw Error(ExitCode::failure, "MPC planner: the start observation must be [1, " + std::to_string(S) + "], got " +
                                       c10::str(state.obs.sizes()));
  if (model.dims().obs_dim != S || model.dims().act_dim != spec.act_dim)
    throw Error(ExitCode::failure, "MPC planner: the model's sizes do not match env " + spec.name);
  PlanResult result;
  {
    c10::InferenceMode inference;
    // No weight changes during a plan; the fused layers check theirs once, at `precision`.
    nn::InferenceScope scope(precision);
    const auto workers = static_cast<int>(std::min<std::int64_t>(at::get_num_threads(), K));
    if (workers <= 1) {
      rollout(model, state, agent, stats, gen, 0, K);
    } else {
      // The population split across the threads, one generator each, seeded from `gen`: the draws
      // depend on the thread count (as every result may), never on the scheduling.
      const at::Tensor seeds = at::randint(std::numeric_limits<std::int64_t>::max(), {workers}, gen, at::kLong);
      std::vector<at::Generator> gens;
      for (int w = 0; w < workers; ++w) gens.push_back(nn::make_generator(static_cast<std::uint64_t>(seeds[w].item<std::int64_t>())));
      const std::uint64_t scope_id = nn::InferenceScope::id();
      at::parallel_for(0, workers, 1, [&](std::int64_t begin, std::int64_t end) {
        c10::InferenceMode worker_inference;
        nn::InferenceScope worker_scope(precision, scope_id);
        for (std::int64_t w = begin; w < end; ++w)
          rollout(model, state, agent, stats, gens[static_cast<std::size_t>(w)], K * w / workers, K * (w + 1) / workers);
      });
    }
    const std::int64_t best = returns_.argmax().item<std::int64_t>();
    result.best = best;
    result.action = first_actions_.slice(0, best, best + 1);
    result.best_value = returns_[best].item<double>();
    result.mean_value = returns_.mean().item<double>();
  }
  // A normal tensor (not an inference tensor), which the caller may use anywhere.
  result.action = result.action.clone();
  return result;
}

void MpcPlanner::rollout(dynamics::TransitionModel& model, const dynamics::ModelState& state, Sac& agent,
                         const nn::Standardizer& stats, at::Generator& gen, std::int64_t begin, std::int64_t end) {
  const std::int64_t n = end - begin, H = config_.horizon, S = task_.spec().obs_dim;
  const bool corrected = config_.reward == envs::RewardFeature::corrected;
  at::Tensor rewards = rewards_.narrow(0, begin, n);  // [n, H]
  // Every candidate starts from (o_t, z_t): broadcast views, no copies.
  dynamics::ModelState s{state.obs.expand({n, S}),  // [n, S]
                         state.latent.defined() ? state.latent.expand({n, state.latent.size(1)}) : at::Tensor()};
  // The reward's observations: model coordinates (faithful) or raw units (corrected).
  at::Tensor reward_obs = corrected ? stats.obs_from_model(s.obs) : s.obs;  // [n, S]
  for (std::int64_t h = 0; h < H; ++h) {
    const at::Tensor actions = agent.act(s.obs, ActMode::stochastic, gen);  // [n, A], raw units
    if (h == 0) first_actions_.narrow(0, begin, n).copy_(actions);
    // No termination checks in imagination (spec §5): every candidate runs all H steps.
    dynamics::ModelState next = model.step(s, stats.act_to_model(actions), gen);
    at::Tensor next_reward_obs = corrected ? stats.obs_from_model(next.obs) : next.obs;
    rewards.select(1, h).copy_(task_.reward(reward_obs, actions, next_reward_obs));
    s = std::move(next);
    reward_obs = std::move(next_reward_obs);
  }
  const at::Tensor terminal_actions = samples_terminal_action(model) ? agent.act(s.obs, ActMode::stochastic, gen)
                                                                      : agent.act(s.obs, ActMode::deterministic);  // [n, A]
  const at::Tensor terminal_value = agent.q_min(s.obs, terminal_actions).view({n});                              // [n]
  // G[k] = sum_h gamma^h r[k, h] + gamma^H min(Q1, Q2)(S[k, H], a_H).
  at::Tensor returns = returns_.narrow(0, begin, n);
  at::addmv_out(returns, terminal_value, rewards, discounts_, std::pow(config_.gamma, static_cast<double>(H)), 1.0);
}

}  // namespace ndrl::agents
