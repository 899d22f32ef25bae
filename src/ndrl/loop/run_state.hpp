// The MuJoCo pipeline's run state (mujoco-pipeline.md §1-§9): the experiment's config, and
// everything that changes while it runs, owned by the caller and checkpointed by name. The
// phases (loop/phases.hpp) act on it; the drivers (loop/drivers.hpp) put them in the order of
// each method's algorithm.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "ndrl/agents/mbpo.hpp"
#include "ndrl/agents/mpc_planner.hpp"
#include "ndrl/agents/replay_buffer.hpp"
#include "ndrl/agents/sac.hpp"
#include "ndrl/core/metrics.hpp"
#include "ndrl/core/run_dir.hpp"
#include "ndrl/envs/env.hpp"
#include "ndrl/envs/task_fns.hpp"
#include "ndrl/nn/normalizer.hpp"
#include "ndrl/train/fitted_models.hpp"
#include "ndrl/train/windows.hpp"

namespace ndrl::loop {

// The data keys of the MuJoCo protocol (train::DataConfig's window and warm-up steps), under
// `data.` as in every experiment.
struct DataKeys {
  train::DataConfig& data;

  template <class V>
  void fields(V& v) {
    v("window", data.window);
    v("warmup_train_steps", data.warmup_train_steps);
    v("warmup_val_steps", data.warmup_val_steps);
  }
};

// The methods of the MuJoCo experiment: the model-free SAC (the code's `mf`), MPC over a learned
// N-ODE, N-SDE, L-ODE or L-SDE (Algorithm 1), and MBPO.
enum class Method { sac, ode, sde, lode, lsde, mbpo };
inline constexpr std::array<std::pair<Method, const char*>, 6> enum_names(Method) {
  return {{{Method::sac, "sac"},
           {Method::ode, "ode"},
           {Method::sde, "sde"},
           {Method::lode, "lode"},
           {Method::lsde, "lsde"},
           {Method::mbpo, "mbpo"}}};
}
// The model a method fits: its own for the planning methods, MBPO's ensemble (sac fits none).
train::ModelKind model_of(Method method);

// The config of experiment `mujoco-planning`: SAC with MPC over a learned N-ODE, N-SDE, L-ODE or
// L-SDE (Algorithm 1), the model-free SAC, or MBPO, on a stochastic MuJoCo env.
struct MujocoPlanningConfig {
  std::string experiment = "mujoco-planning";
  Method method = Method::lsde;
  train::FitModelConfig fit;  // env, env_options, seed and the model settings (mujoco protocol)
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
    DataKeys data{fit.data};
    v("data", data);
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
  // MPC over a learned model (Algorithm 1): ode, sde, lode, lsde.
  bool planning_model() const { return method != Method::sac && method != Method::mbpo; }
  bool mbpo_method() const { return method == Method::mbpo; }
};

// The run's counters; the warm-up's steps are not counted.
struct Progress {
  int epochs_done = 0;
  std::int64_t env_steps = 0;
  std::int64_t sac_updates = 0;
  std::int64_t episodes = 0;
};

struct RunState {
  // Builds the env, buffers, agent and (for model-based methods) models of `config`, every
  // initialisation drawn from its seed.
  explicit RunState(const MujocoPlanningConfig& config);
  ~RunState();
  RunState(const RunState&) = delete;
  RunState& operator=(const RunState&) = delete;

  MujocoPlanningConfig config;
  std::uint64_t seed;
  std::unique_ptr<envs::Env> env;
  envs::EnvSpec spec;
  nn::RunningNormalizer stats;  // running observation statistics (the planners' model coordinates)
  train::WindowBuffer model_train, model_val;  // the models' windows, raw
  agents::ReplayBuffer replay;  // SAC's replay buffer; MBPO's env pool
  agents::Sac agent;
  envs::TaskFns task;  // MBPO's termination on predicted observations
  std::unique_ptr<train::FittedModels> models;  // none for the model-free SAC
  std::unique_ptr<agents::MpcPlanner> planner;  // the planning methods only
  std::unique_ptr<agents::ReplayBuffer> model_pool;  // MBPO's model rollouts, from its first epoch
  Progress progress;
  MetricsLog metrics;
  std::vector<std::string> eval_rows;  // eval.csv's rows, without the header
};

// The state's files in `dir`: metrics.csv and eval.csv, then checkpoints/state-E.pt (and
// models-E.pt) with every entry under its own name, then checkpoints/manifest.yaml naming them
// (format 2), then the previous epochs' checkpoints removed. A crash at any point leaves the
// previous manifest and its files intact.
void save_checkpoint(RunState& state, const RunDir& dir);
// Restores the state the manifest names, if there is one (false: a fresh run). Reads this
// format and the earlier one, whose counters were one positional tensor; a damaged manifest or
// checkpoint is BadInput naming it and saying to remove the checkpoints to start over.
bool restore_checkpoint(RunState& state, const RunDir& dir);
// Whether `checkpoints` holds a manifest that restore_checkpoint goes on from (RunDir::open's
// goes_on_from: the state and model files of an epoch killed before its manifest do not count).
bool holds_manifest(const std::filesystem::path& checkpoints);

}  // namespace ndrl::loop
