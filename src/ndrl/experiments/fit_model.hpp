// `ndrl fit-model`: collect random-policy data from an env, train one transition model the way
// the paper's code trains it, and write its losses and checkpoint into a run directory.
// `ndrl sample`: roll a trained model from real reset states and write the paths.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "ndrl/train/fitted_models.hpp"

namespace ndrl::experiments {

// Every experiment takes an env as a name or as a map {name: NAME, <env option>: value, ...}
// (so that `env.fluid_density=1` is an override); the map's options join `env_options`. The
// same holds for `target_env` beside `target_env_options`. Returns `yaml` with the maps
// expanded; a map without a name is BadInput.
YAML::Node expand_env_maps(const YAML::Node& yaml);

// The env keys, which choose the protocol's defaults, read typed before the rest of the config
// (which reads them again): `default_env` when the config names none.
struct EnvKeys {
  std::string env;
  YAML::Node env_options;

  template <class V>
  void fields(V& v) {
    v("env", env);
    v("env_options", env_options);
  }
};
EnvKeys read_env_keys(const YAML::Node& yaml, const std::string& default_env);

// BadInput "field 'env' = hopper-gauss-wind: must be a CartPole env (<experiment>; ...)" for the
// CartPole experiments, checked before any field whose defaults depend on the env.
void require_cartpole_env(const train::FitModelConfig& fit, const std::string& experiment);

// The defaults of the paper's protocol for `env` (CartPole sizes and schedules, or MuJoCo's),
// then `overrides` (a YAML map of train::FitModelConfig keys) on top.
train::FitModelConfig resolve_fit_model_config(const YAML::Node& overrides);

// Trains into `run_dir` (config.yaml, metrics.csv, log.txt, checkpoints/model.pt).
void run_fit_model(const train::FitModelConfig& config, const std::filesystem::path& run_dir);
// Where `ndrl fit-model` puts a run without --out: runs/fit-<model>-<env>-<seed>.
std::filesystem::path default_fit_model_dir(const train::FitModelConfig& config);

struct SampleOptions {
  int episodes = 10;
  int horizon = 20;
  std::uint64_t seed = 0;
  std::filesystem::path actions_csv;  // empty: uniform random actions
  std::filesystem::path out;
};

// Loads the model of a fit-model run and, for each episode, resets the real env, then rolls
// the model (sampling its noise) and the real env under the same actions from that state.
// Writes `source,episode,t,obs_*,action_*` rows (source = model or real; action = the action
// taken at t, empty on the last row).
void run_sample(const std::filesystem::path& run_dir, const SampleOptions& options);

}  // namespace ndrl::experiments
