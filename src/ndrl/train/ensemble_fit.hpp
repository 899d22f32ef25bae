// Fitting the Gaussian ensemble (envs-and-cartpole.md §6, mujoco-pipeline.md §9.1): shuffle,
// hold out a fraction, refit the input scaler on the training split, then epochs of per-member
// permutations with one joint Adam step per batch, until no member's holdout MSE has improved
// by more than 1% for more than 5 epochs. The trainer owns the Adam state, which persists
// across calls as MBPO retrains the same model every 250 env steps.
#pragma once

#include <ATen/core/Generator.h>
#include <torch/optim/adam.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ndrl/core/metrics.hpp"
#include "ndrl/dynamics/gaussian_ensemble.hpp"
#include "ndrl/train/fit_resume.hpp"

namespace ndrl::train {

struct EnsembleFitConfig {
  double lr = 1e-3;
  int batch = 256;  // CartPole 256, MuJoCo 128
  double holdout_ratio = 0.2;
  double improvement_threshold = 0.01;  // a member improves if (best - current) / best > this
  int max_stall = 5;                    // stop once the no-improvement counter exceeds this
  int max_epochs = 0;                   // 0 = no cap (the reference)
  bool restore_best = false;            // a true restore of each member's best weights; false = reference
  // The hand-written training step: each batch's gradient from
  // GaussianEnsemble::loss_and_gradients (the backward pass written out) instead of autograd, and
  // Adam's update in one pass (fused_adam_step): faster, equal to float rounding, not bit for
  // bit; false = autograd and torch::optim::Adam::step.
  // Where the model cannot (other activations, learnable bounds, frozen layers) autograd is used.
  bool manual_gradients = false;

  template <class V>
  void fields(V& v) {
    v("lr", lr);
    v("batch", batch);
    v("holdout_ratio", holdout_ratio);
    v("improvement_threshold", improvement_threshold);
    v("max_stall", max_stall);
    v("max_epochs", max_epochs);
    v("restore_best", restore_best);
    v("manual_gradients", manual_gradients);
  }
  void validate(const std::string& prefix) const;
};

// The reference's stopping rule: per member the best holdout MSE so far (1e10 at the start of
// each fit); a member improves when (best - current) / best > threshold, which also makes
// current its new best; the stall counter resets when any member improves and grows by one
// otherwise; stop once it exceeds max_stall.
class EnsembleStopper {
 public:
  EnsembleStopper(int members, double threshold, int max_stall);
  // Returns true when training should stop after this epoch.
  bool update(const std::vector<double>& holdout_mse);
  const std::vector<bool>& improved() const { return improved_; }  // by the last update
  const std::vector<double>& best() const { return best_; }
  int stall() const { return stall_; }
  // A resumed fit puts back the state it saved.
  void restore(std::vector<double> best, int stall, std::vector<bool> improved) {
    best_ = std::move(best);
    stall_ = stall;
    improved_ = std::move(improved);
  }

 private:
  double threshold_;
  int max_stall_;
  int stall_ = 0;
  std::vector<double> best_;
  std::vector<bool> improved_;
};

// The `count` members of lowest MSE, ascending by MSE (ties by index).
std::vector<std::int64_t> lowest_members(const std::vector<double>& mse, int count);

struct EnsembleFitReport {
  int epochs = 0;
  int updates = 0;
  std::int64_t n_train = 0, n_holdout = 0;
  double last_train_loss = 0.0;      // mean over the last epoch's batches
  std::vector<double> holdout_mse;   // per member, last epoch (the restored bests with restore_best)
  std::vector<std::int64_t> elites;  // as set on the model
  std::string stop_reason;           // "stall" or "max_epochs"
};

class EnsembleTrainer {
 public:
  // Optimises the model's parameters that require gradients now (see
  // GaussianEnsemble::freeze_except_output_layer).
  EnsembleTrainer(dynamics::GaussianEnsemble& model, const EnsembleFitConfig& config);

  // Shuffles `data` with `gen`, holds out floor(N * holdout_ratio) rows (the first ones after
  // the shuffle), then fit_split.
  EnsembleFitReport fit(const dynamics::EnsembleData& data, at::Generator& gen, MetricsLog* metrics = nullptr,
                        const std::string& phase = "ensemble", std::int64_t step_offset = 0,
                        FitResume* resume = nullptr);
  // Refits the input scaler on `train`, trains until the stopping rule fires, sets the elites.
  // Metrics per epoch at step step_offset + epoch: train_loss, holdout_mse (mean over elites).
  // With `resume` (whose owner must hold the model and optimizer()) the fit saves its state
  // after epochs and continues from a save of `phase` (see FitResume).
  EnsembleFitReport fit_split(const dynamics::EnsembleData& train, const dynamics::EnsembleData& holdout,
                              at::Generator& gen, MetricsLog* metrics = nullptr, const std::string& phase = "ensemble",
                              std::int64_t step_offset = 0, FitResume* resume = nullptr);

  const EnsembleFitConfig& config() const { return config_; }
  torch::optim::Adam& optimizer() { return *optimizer_; }

 private:
  dynamics::GaussianEnsemble& model_;
  EnsembleFitConfig config_;
  std::unique_ptr<torch::optim::Adam> optimizer_;
};

}  // namespace ndrl::train
