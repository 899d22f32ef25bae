// Experiment `cartpole-policy-in-model` (the paper's Fig. 3c): SAC trained inside each learned
// model (N-ODE, N-SDE, Gaussian ensemble) with the real reset distribution, reward and
// termination rules (envs-and-cartpole.md §1.1.6, §7), and the model-free oracle trained in the
// real env; every policy evaluated in the real stochastic env.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "ndrl/agents/sac.hpp"
#include "ndrl/agents/sac_cartpole_loop.hpp"
#include "ndrl/experiments/fit_model.hpp"

namespace ndrl::experiments {

// Where a policy trains: oracle (the real env), ode, sde, ens (inside that learned model).
enum class PolicyEnv { oracle, ode, sde, ens };
inline constexpr std::array<std::pair<PolicyEnv, const char*>, 4> enum_names(PolicyEnv) {
  return {{{PolicyEnv::oracle, "oracle"}, {PolicyEnv::ode, "ode"}, {PolicyEnv::sde, "sde"}, {PolicyEnv::ens, "ens"}}};
}
// How the ensemble env steps: gaussian (a draw from a random elite's Gaussian) or mean (the
// elites' average).
enum class EnsembleStep { gaussian, mean };
inline constexpr std::array<std::pair<EnsembleStep, const char*>, 2> enum_names(EnsembleStep) {
  return {{{EnsembleStep::gaussian, "gaussian"}, {EnsembleStep::mean, "mean"}}};
}

struct CartpolePolicyInModelConfig {
  std::string experiment = "cartpole-policy-in-model";
  train::FitModelConfig fit;  // the models' data and training, at the top level of the YAML
  std::vector<PolicyEnv> policies{PolicyEnv::oracle, PolicyEnv::ode, PolicyEnv::sde, PolicyEnv::ens};
  // A cartpole-transition run directory whose trained models to reuse ("" = train them here).
  std::string models_from;
  // The authors' code trains its "ens" policy in the real env (D12).
  EnsembleStep ensemble_sampling = EnsembleStep::gaussian;
  agents::SacConfig sac = agents::SacConfig::cartpole();
  agents::SacCartPoleLoopConfig loop;

  template <class V>
  void fields(V& v) {
    v("experiment", experiment);
    fit.fields(v);
    v("policies", policies);
    v("models_from", models_from);
    v("ensemble_sampling", ensemble_sampling);
    v("sac", sac);
    v("loop", loop);
  }
  void validate() const;
};

CartpolePolicyInModelConfig resolve_cartpole_policy_in_model_config(const YAML::Node& yaml);

// Writes into `out`: config.yaml, log.txt, metrics.csv (model training and SAC monitoring),
// checkpoints/ (models and one SAC agent per policy, each saved when done, so a rerun resumes
// after the last finished policy), returns.csv (policy,episode,return,length,seed: the final
// evaluation in the real env) and summary.csv (policy, mean, std, episodes, env_steps).
void run_cartpole_policy_in_model(const CartpolePolicyInModelConfig& config, const std::filesystem::path& out);

}  // namespace ndrl::experiments
