// Fitting a model on windows, one pass over the training set per model epoch, with a
// validation loss after each and early stopping (mujoco-pipeline.md §3.6; the CartPole ODE of
// envs-and-cartpole.md §4 is the same loop with a fixed number of epochs).
#pragma once

#include <ATen/core/Generator.h>
#include <torch/nn/module.h>
#include <torch/optim/optimizer.h>

#include <functional>
#include <string>
#include <vector>

#include "ndrl/core/metrics.hpp"
#include "ndrl/dynamics/transition_model.hpp"
#include "ndrl/train/fit_resume.hpp"
#include "ndrl/train/windows.hpp"

namespace ndrl::train {

struct FitConfig {
  int batch = 128;
  int max_epochs = 500;
  int val_every = 1;          // validation every n model epochs (CartPole: 50)
  bool early_stopping = true; // CartPole ODE: false (a fixed 500 epochs)
  bool restore_best = false;  // a true best-weights restore; false = the authors' no-op (last weights)
  int max_updates = 0;        // stop after this many optimizer steps (0: no cap)

  template <class V>
  void fields(V& v) {
    v("max_updates", max_updates);
    v("batch", batch);
    v("max_epochs", max_epochs);
    v("val_every", val_every);
    v("early_stopping", early_stopping);
    v("restore_best", restore_best);
  }
  void validate(const std::string& prefix) const;
};

struct FitReport {
  int epochs = 0;
  int updates = 0;
  double best_val = 0.0;
  double last_train = 0.0;
  double last_val = 0.0;
  std::string stop_reason;  // "patience", "max_epochs", "max_updates"
};

// The loss of one batch of (normalised) windows; `logged` is what the metrics record (e.g. the
// reconstruction term of an ELBO).
struct BatchLoss {
  at::Tensor loss;
  double logged = 0.0;
};
using LossFn = std::function<BatchLoss(const WindowSet& batch, bool training)>;

// Shuffles `train` every epoch, takes batches in order (the last one may be partial), one
// optimizer step per batch; the validation loss is the mean over validation batches (in
// order) of the batch loss, computed without gradients. Metrics go to `metrics` under
// `phase` (train_loss, val_loss) at step `step_offset + epoch`. With `resume` the fit saves its
// state after epochs (see FitResume; `resume`'s owner must hold `model` and `optimizer`) and,
// when the file holds a save of `phase`, continues from it, or returns the saved report at once
// when that fit had finished.
FitReport fit_windows(torch::nn::Module& model, torch::optim::Optimizer& optimizer, const LossFn& loss,
                      const WindowSet& train, const WindowSet& val, const FitConfig& config, int patience,
                      at::Generator& gen, MetricsLog* metrics, const std::string& phase, std::int64_t step_offset = 0,
                      FitResume* resume = nullptr);

// The N-ODE loss: free-running rollout from o_0 under the window's actions, mean squared error
// over every state including t = 0 (which contributes zero).
LossFn rollout_mse_loss(dynamics::TransitionModel& model);

}  // namespace ndrl::train
