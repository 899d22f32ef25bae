// Experiment `mujoco-planning` (the paper's Section 3.2, Algorithm 1, Section 4.3, Fig. 5;
// mujoco-pipeline.md §1-§8): SAC with MPC over a learned N-ODE, N-SDE, L-ODE or L-SDE,
// interleaved with continual model training, or the model-free SAC, on a stochastic MuJoCo env.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

#include "ndrl/agents/mbpo.hpp"
#include "ndrl/agents/mpc_planner.hpp"
#include "ndrl/agents/sac.hpp"
#include "ndrl/experiments/fit_model.hpp"

namespace ndrl::experiments {

struct MujocoPlanningConfig {
  std::string experiment = "mujoco-planning";
  // sac (model-free, the code's `mf`), ode, sde, lode, lsde (MPC over that model), mbpo.
  std::string method = "lsde";
  FitModelConfig fit;  // env, env_options, seed and the model settings (mujoco protocol)
  std::string threads = "auto";  // LibTorch intra-op threads of this run ("auto": the --threads flag)
  int epochs = 100;
  int epoch_length = 5000;  // counted env steps per epoch
  int max_episode_steps = 1000;
  double val_ratio = 0.1;  // share of training episodes whose windows go to validation
  int model_buffer_capacity = 100000;  // windows, train and validation each
  int eval_episodes = 25;
  agents::MpcConfig planning;
  agents::SacConfig sac;
  agents::MbpoConfig mbpo;

  template <class V>
  void fields(V& v) {
    v("experiment", experiment);
    v("method", method);
    v("env", fit.env);
    v("env_options", fit.env_options);
    v("seed", fit.seed);
    v("threads", threads);
    v("epochs", epochs);
    v("epoch_length", epoch_length);
    v("max_episode_steps", max_episode_steps);
    v("warmup_train_steps", fit.data.warmup_train_steps);
    v("warmup_val_steps", fit.data.warmup_val_steps);
    v("window", fit.data.window);
    v("val_ratio", val_ratio);
    v("model_buffer_capacity", model_buffer_capacity);
    v("eval_episodes", eval_episodes);
    v("planning", planning);
    v("sac", sac);
    v("max_updates", fit.max_updates);
    v("ode", fit.ode);
    v("ode_optim", fit.ode_optim);
    v("ode_fit", fit.ode_fit);
    v("sde", fit.sde);
    v("critic", fit.critic);
    v("wgan", fit.wgan);
    v("lode", fit.lode);
    v("lsde", fit.lsde);
    v("mbpo", mbpo);
    v("ens", fit.ens);
    v("ens_fit", fit.ens_fit);
  }
  void validate() const;
  bool planning_model() const { return method != "sac" && method != "mbpo"; }
};

// The env's and method's defaults (K = 1000 for swimmer, 1700 otherwise; SAC alpha 0.2 or
// 0.25, MBPO 0.2 everywhere as the code runs it), then the YAML. `env` is an env name or a map {name: NAME, <env option>: value, ...}, so
// `env.fluid_density=1` is an override.
MujocoPlanningConfig resolve_mujoco_planning_config(const YAML::Node& yaml);

// The energy distance between samples x [N, D] and y [M, D] in the sqrt form of
// core/stats energy_distance (which it equals for D = 1): sqrt(2 E|X - Y| - E|X - X'| - E|Y - Y'|)
// with Euclidean norms and V-statistic means.
double energy_distance(const at::Tensor& x, const at::Tensor& y);

// Writes into `out`: config.yaml, log.txt, metrics.csv, eval.csv
// (env_steps,episode,return,length,seed: every evaluation episode), for model-based methods
// predictions.csv (Appendix B: up to 200 validation windows predicted by the latest model next to
// the real ones at 20, 60 and 100% of the window, normalised units, with their energy distance)
// and checkpoints/ (the state
// after the warm-up and after every epoch: models, optimizers, SAC, running statistics,
// buffers and counters, with a manifest). Every random stream of an epoch is derived from
// (seed, epoch), so a run killed at any moment and started again continues from its last
// checkpoint and ends with the same numbers as an uninterrupted run.
void run_mujoco_planning(const MujocoPlanningConfig& config, const std::filesystem::path& out);

}  // namespace ndrl::experiments
