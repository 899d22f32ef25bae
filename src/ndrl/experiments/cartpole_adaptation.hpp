// Experiment `cartpole-adaptation` (the paper's Section 3.3 and Fig. 4;
// envs-and-cartpole.md §2, §9): a source SAC policy and source models trained on the CartPole
// with pole length 1, then for each target pole length an augmented target model trained on 2k
// target transitions, an inverse-dynamics model trained through it, and the adapted policy,
// evaluated against the non-adapted source policy and a SAC trained from scratch on the same
// target budget.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "ndrl/agents/inverse_dynamics.hpp"
#include "ndrl/agents/sac.hpp"
#include "ndrl/agents/sac_cartpole_loop.hpp"
#include "ndrl/dynamics/neural_ode.hpp"
#include "ndrl/experiments/fit_model.hpp"

namespace ndrl::experiments {

// What the target models see of the target env (envs-and-cartpole.md §9.2).
struct TargetDataConfig {
  int windows = 100;  // random-policy windows of `window` states: 100 x 20 = the "2k transitions"
  int window = 20;
  int val_windows = 12800;  // logged validation loss only (the code's extra set, D10)
  int ensemble_transitions = 2000;

  template <class V>
  void fields(V& v) {
    v("windows", windows);
    v("window", window);
    v("val_windows", val_windows);
    v("ensemble_transitions", ensemble_transitions);
  }
  void validate(const std::string& prefix) const;
};

// Spec §12 item 5: the augmented model on 2k target transitions against N-ODEs trained from
// scratch on the same 2k and on far more target data, all scored on the same validation windows.
struct DataEfficiencyConfig {
  bool enabled = true;
  double pole_length = 3.0;
  int large_windows = 25600;  // 25,600 x 20 = 512k transitions (the source protocol's size)

  template <class V>
  void fields(V& v) {
    v("enabled", enabled);
    v("pole_length", pole_length);
    v("large_windows", large_windows);
  }
  void validate(const std::string& prefix) const;
};

// Which pair of CartPole envs (and pole lengths) the experiment adapts between.
enum class AdaptSetting { deterministic, stochastic };
inline constexpr std::array<std::pair<AdaptSetting, const char*>, 2> enum_names(AdaptSetting) {
  return {{{AdaptSetting::deterministic, "deterministic"}, {AdaptSetting::stochastic, "stochastic"}}};
}
// The policies compared in the target env: source (non-adapted), ode, sde (drift adapted by
// WGAN-GP), ens (each through the inverse-dynamics adaptation), scratch (SAC on the target budget).
enum class AdaptPolicy { source, ode, sde, ens, scratch };
inline constexpr std::array<std::pair<AdaptPolicy, const char*>, 5> enum_names(AdaptPolicy) {
  return {{{AdaptPolicy::source, "source"},
           {AdaptPolicy::ode, "ode"},
           {AdaptPolicy::sde, "sde"},
           {AdaptPolicy::ens, "ens"},
           {AdaptPolicy::scratch, "scratch"}}};
}
// Whose statistics standardise the target models: target (recomputed on the target windows,
// the code) or source (the source model's).
enum class TargetStats { target, source };
inline constexpr std::array<std::pair<TargetStats, const char*>, 2> enum_names(TargetStats) {
  return {{{TargetStats::target, "target"}, {TargetStats::source, "source"}}};
}

struct CartpoleAdaptationConfig {
  std::string experiment = "cartpole-adaptation";
  // deterministic: source det-cartpole, target det-cartpole-varlen, L 1.0-3.2;
  // stochastic: source stoch-cartpole-f10s2 (force 10, sigma 2: the consistent choice of D3),
  // target stoch-cartpole-varlen, L 1.0-3.8. The code's own mismatch (source models and policy
  // from stoch-cartpole, force 20, sigma 12) is `env: stoch-cartpole`.
  AdaptSetting setting = AdaptSetting::deterministic;
  train::FitModelConfig fit;  // the source env and models, at the top level of the YAML (env, seed, ode, ...)
  std::string target_env;
  YAML::Node target_env_options;  // e.g. recompute_pml: true (pole_length is set per cell)
  std::vector<double> pole_lengths;
  std::vector<AdaptPolicy> policies;
  // A cartpole-adaptation run directory whose source models and policy to reuse ("" = train here).
  std::string sources_from;
  agents::SacConfig sac = agents::SacConfig::cartpole();  // the source policy and the scratch baseline
  agents::SacCartPoleLoopConfig source_loop;               // 501 episodes in the source env
  int scratch_transitions = 2001;  // target env transitions of the scratch SAC (1,968 updates)
  TargetDataConfig target_data;
  TargetStats target_stats = TargetStats::target;
  dynamics::RemapConfig remap;
  train::OptimConfig remap_optim{8e-4, 0.0};
  train::FitConfig remap_fit;
  train::WganConfig remap_wgan;
  train::EnsembleFitConfig ens_adapt_fit;
  agents::InverseDynamicsConfig inverse;
  int eval_episodes = 1000;
  DataEfficiencyConfig data_efficiency;

  template <class V>
  void fields(V& v) {
    v("experiment", experiment);
    v("setting", setting);
    fit.fields(v);
    v("target_env", target_env);
    v("target_env_options", target_env_options);
    v("pole_lengths", pole_lengths);
    v("policies", policies);
    v("sources_from", sources_from);
    v("sac", sac);
    v("source_loop", source_loop);
    v("scratch_transitions", scratch_transitions);
    v("target_data", target_data);
    v("target_stats", target_stats);
    v("remap", remap);
    v("remap_optim", remap_optim);
    v("remap_fit", remap_fit);
    v("remap_wgan", remap_wgan);
    v("ens_adapt_fit", ens_adapt_fit);
    v("inverse", inverse);
    v("eval_episodes", eval_episodes);
    v("data_efficiency", data_efficiency);
  }
  void validate() const;
};

// The setting's defaults, then the YAML on top.
CartpoleAdaptationConfig resolve_cartpole_adaptation_config(const YAML::Node& yaml);

// Writes into `out`: config.yaml, log.txt, metrics.csv, checkpoints/ (source models and
// policy; one result file per finished (pole length, policy) cell, so a rerun continues after
// the last finished cell), adaptation.csv (setting,pole_length,policy,seed,mean_return,
// std_return,episodes,mean_length) and, when enabled, data_efficiency.csv.
void run_cartpole_adaptation(const CartpoleAdaptationConfig& config, const std::filesystem::path& out);

}  // namespace ndrl::experiments
