// The transition models of one fit and how they are trained: the data sizes and optimizer
// settings of the paper's two protocols (CartPole, MuJoCo), the one factory that builds the
// configured model with its optimizers and critic (FittedModels), and the per-step checkpoints
// that let a killed fit resume.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <torch/optim/adam.h>

#include "ndrl/core/metrics.hpp"
#include "ndrl/dynamics/critic.hpp"
#include "ndrl/dynamics/gaussian_ensemble.hpp"
#include "ndrl/dynamics/latent_ode.hpp"
#include "ndrl/dynamics/latent_sde.hpp"
#include "ndrl/dynamics/neural_ode.hpp"
#include "ndrl/dynamics/neural_sde.hpp"
#include "ndrl/envs/env.hpp"
#include "ndrl/nn/checkpoint.hpp"
#include "ndrl/nn/resume.hpp"
#include "ndrl/train/ensemble_fit.hpp"
#include "ndrl/train/fit.hpp"
#include "ndrl/train/wgan.hpp"

namespace ndrl::train {

// How much random-policy data each protocol collects.
struct DataConfig {
  int window = 20;  // states per window: CartPole 20, MuJoCo 10
  // CartPole (envs-and-cartpole.md §3.2, §4, §5): one window per episode.
  int train_windows = 25600;
  int val_windows = 12800;
  int gan_windows = 60000;
  // MuJoCo (mujoco-pipeline.md §1, §2.3): warm-up steps cut into windows.
  int warmup_train_steps = 1500;
  int warmup_val_steps = 1000;
  // The ensemble's transitions from one continuous random-policy sampler (CartPole 512,000 as
  // envs-and-cartpole.md §6; MuJoCo 5,000, MBPO's exploration budget).
  int ensemble_transitions = 512000;

  template <class V>
  void fields(V& v) {
    v("window", window);
    v("train_windows", train_windows);
    v("val_windows", val_windows);
    v("gan_windows", gan_windows);
    v("warmup_train_steps", warmup_train_steps);
    v("warmup_val_steps", warmup_val_steps);
    v("ensemble_transitions", ensemble_transitions);
  }
  void validate(const std::string& prefix) const;
};

struct OptimConfig {
  double lr = 1e-3;
  double weight_decay = 1e-3;  // coupled L2 (Adam's weight_decay), not AdamW

  template <class V>
  void fields(V& v) {
    v("lr", lr);
    v("weight_decay", weight_decay);
  }
  void validate(const std::string& prefix) const;
};

// Which transition model a fit builds (the config key `model`).
enum class ModelKind { ode, sde, lode, lsde, ens };
inline constexpr std::array<std::pair<ModelKind, const char*>, 5> enum_names(ModelKind) {
  return {{{ModelKind::ode, "ode"},
           {ModelKind::sde, "sde"},
           {ModelKind::lode, "lode"},
           {ModelKind::lsde, "lsde"},
           {ModelKind::ens, "ens"}}};
}
// The kinds trained as a WGAN (a drift first, then the diffusion against a critic).
inline bool trained_as_gan(ModelKind k) { return k == ModelKind::sde || k == ModelKind::lsde; }

// Whose data and schedule a fit follows (the config key `protocol`).
enum class FitProtocol { cartpole, mujoco };
inline constexpr std::array<std::pair<FitProtocol, const char*>, 2> enum_names(FitProtocol) {
  return {{{FitProtocol::cartpole, "cartpole"}, {FitProtocol::mujoco, "mujoco"}}};
}

struct FitModelConfig {
  std::string env = "stoch-cartpole";
  YAML::Node env_options;  // the env's own keys (e.g. fluid_density), checked by the env
  ModelKind model = ModelKind::ode;
  FitProtocol protocol = FitProtocol::cartpole;  // data and schedule of the paper's two experiments
  std::uint64_t seed = 0;
  int max_updates = 0;  // cap on every training phase's updates (0: the paper's budget)
  DataConfig data;
  dynamics::NeuralOdeConfig ode;
  OptimConfig ode_optim;
  FitConfig ode_fit;
  dynamics::NeuralSdeConfig sde;
  dynamics::CriticConfig critic;
  WganConfig wgan;
  dynamics::LatentOdeConfig lode;
  dynamics::LatentSdeConfig lsde;
  dynamics::EnsembleConfig ens;
  EnsembleFitConfig ens_fit;

  template <class V>
  void fields(V& v) {
    v("env", env);
    v("env_options", env_options);
    v("model", model);
    v("protocol", protocol);
    v("seed", seed);
    v("max_updates", max_updates);
    v("data", data);
    v("ode", ode);
    v("ode_optim", ode_optim);
    v("ode_fit", ode_fit);
    v("sde", sde);
    v("critic", critic);
    v("wgan", wgan);
    v("lode", lode);
    v("lsde", lsde);
    v("ens", ens);
    v("ens_fit", ens_fit);
  }
  void validate() const;
};

// The paper's defaults for an env: the CartPole sizes and schedules, or the MuJoCo ones.
FitModelConfig fit_model_defaults(const std::string& env, const YAML::Node& env_options);

// The models of one fit, their optimizers and critic, held together because one checkpoint
// covers them all. Built (and initialised from config.seed) for an env spec; fit() collects the
// protocol's data from `env` and trains.
class FittedModels {
 public:
  FittedModels(const FitModelConfig& config, const envs::EnvSpec& spec);
  ~FittedModels();
  // With `resume_file` the long fits in it (the N-ODE / L-ODE epochs, the ensemble's epochs)
  // save their state there every few minutes and a rerun continues from it (FitResume);
  // the caller removes the file once the final checkpoint is written.
  void fit(envs::Env& env, MetricsLog& metrics, const std::filesystem::path& resume_file = {});
  // One training round on raw windows under `stats` (mujoco-pipeline.md §3.6): the ODE round
  // (early stopping with patience max(15 - epoch, 3) when ode_fit.early_stopping), then for
  // SDE kinds the GAN round (wgan.iterations at epoch 0, wgan.later_iterations later) on
  // `gan_raw`, or on random batches of the training windows when it is empty. Models and
  // optimizers persist across rounds (continual training); metrics steps count model epochs
  // and GAN iterations over all rounds.
  void train_round(const WindowSet& train_raw, const WindowSet& val_raw, const WindowSet& gan_raw,
                   const nn::Standardizer& stats, int epoch, MetricsLog& metrics, at::Generator& gen,
                   FitResume* resume = nullptr);
  nn::Checkpoint& checkpoint() { return checkpoint_; }
  // The ensemble's trainer (model ens), whose Adam state persists across MBPO's refits.
  EnsembleTrainer& ensemble_trainer() { return *ens_trainer_; }
  std::int64_t model_epochs() const { return model_epochs_; }
  std::int64_t gan_iterations() const { return gan_iterations_; }
  // For a resumed run: the counters its checkpoint recorded.
  void set_progress(std::int64_t model_epochs, std::int64_t gan_iterations) {
    model_epochs_ = model_epochs;
    gan_iterations_ = gan_iterations;
  }

  // The configured model: what a run plans with, rolls out, samples and saves.
  dynamics::TransitionModel& model() const { return *top; }
  // The fitted model of class M: the configured one, or the drift it holds (an N-SDE holds its
  // N-ODE, an L-SDE its L-ODE); e.g. get<dynamics::NeuralOde>() of an N-SDE fit is its drift.
  // Error naming the configured kind when this fit holds no M.
  template <class M>
  std::shared_ptr<M> get() const {
    for (const auto& part : parts())
      if (auto typed = std::dynamic_pointer_cast<M>(part)) return typed;
    throw_missing_part();
  }

 private:
  // The configured model first, then every other model it holds.
  std::vector<std::shared_ptr<dynamics::TransitionModel>> parts() const;
  [[noreturn]] void throw_missing_part() const;

  // The models the configured kind needs: sde holds ode as its drift, lsde holds lode.
  std::shared_ptr<dynamics::NeuralOde> ode;
  std::shared_ptr<dynamics::NeuralSde> sde;
  std::shared_ptr<dynamics::LatentOde> lode;
  std::shared_ptr<dynamics::LatentSde> lsde;
  std::shared_ptr<dynamics::GaussianEnsemble> ens;
  std::shared_ptr<dynamics::TransitionModel> top;  // the configured model

  void fit_gan(dynamics::TransitionModel& model, const WindowSet& train_w, const WindowSet& gan_w,
               int iterations, MetricsLog& metrics, at::Generator& gen);

  FitModelConfig config_;
  envs::EnvSpec spec_;
  std::unique_ptr<torch::optim::Adam> ode_opt_, g_opt_, d_opt_;
  std::unique_ptr<dynamics::WganCritic> critic_;
  std::unique_ptr<EnsembleTrainer> ens_trainer_;
  nn::Checkpoint checkpoint_;
  std::int64_t model_epochs_ = 0, gan_iterations_ = 0;
};

// Loads `models` from step `step` of `steps` when it is done (and takes the metrics log saved
// in it); otherwise fits them on `env` (a killed fit continues from its ".partial" save), adds
// their training metrics to `metrics` and saves the step with the log (nn/resume.hpp), so a
// rerun resumes after every finished fit. With another_run, `steps` is another run's (models
// reused from it): a missing step is BadInput, and the metrics, that run's, are not taken.
void fit_or_load(FittedModels& models, envs::Env& env, const nn::ResumeDir& steps, const std::string& step,
                 MetricsLog& metrics, const std::filesystem::path& metrics_file, bool another_run = false);

}  // namespace ndrl::train
