// Experiment `cartpole-transition` (the paper's Fig. 3a-b and Appendix A): train an N-ODE, an
// N-SDE and a Gaussian ensemble on the stochastic CartPole, then compare their open-loop rollouts with real ones
// under the same initial states and action sequences, dimension by dimension.
#pragma once

#include <array>
#include <filesystem>
#include <vector>

#include "ndrl/experiments/fit_model.hpp"

namespace ndrl::experiments {

// How the ensemble predicts a step: elite_mean (the mean of a uniformly drawn elite, the code's
// det_trans for CartPole, envs-and-cartpole.md §6) or gaussian (a draw from that elite's
// Gaussian, as MBPO's rollouts).
enum class EnsemblePrediction { elite_mean, gaussian };
inline constexpr std::array<std::pair<EnsemblePrediction, const char*>, 2> enum_names(EnsemblePrediction) {
  return {{{EnsemblePrediction::elite_mean, "elite_mean"}, {EnsemblePrediction::gaussian, "gaussian"}}};
}

struct CartpoleTransitionConfig {
  std::string experiment = "cartpole-transition";
  train::FitModelConfig fit;  // its keys sit at the top level of the experiment's YAML
  int eval_windows = 200;                       // real windows compared (envs-and-cartpole.md §8)
  std::vector<int> time_indices{3, 7, 11, 15, 19};  // 16, 37, 58, 79 and 100% of the window
  int bootstrap_resamples = 1000;
  double confidence = 0.95;
  int sample_paths = 50;  // paths drawn per figure panel (the paper shows 50)
  bool ensemble = true;   // also train and compare the Gaussian ensemble
  EnsemblePrediction ensemble_sampling = EnsemblePrediction::elite_mean;

  template <class V>
  void fields(V& v) {
    v("experiment", experiment);
    fit.fields(v);
    v("eval_windows", eval_windows);
    v("time_indices", time_indices);
    v("bootstrap_resamples", bootstrap_resamples);
    v("confidence", confidence);
    v("sample_paths", sample_paths);
    v("ensemble", ensemble);
    v("ensemble_sampling", ensemble_sampling);
  }
  void validate() const;
};

CartpoleTransitionConfig resolve_cartpole_transition_config(const YAML::Node& yaml);

// Writes into `out`: config.yaml, log.txt, metrics.csv (training), checkpoints/models.pt,
// paths.csv (every real and model path, standardised units), distribution_match.csv (per model,
// dimension and time index: W1 and energy distance to the real marginal with bootstrap
// intervals). Re-running on the same directory reuses the trained models.
void run_cartpole_transition(const CartpoleTransitionConfig& config, const std::filesystem::path& out);

}  // namespace ndrl::experiments
