// WGAN-GP training of a stochastic transition model's generator parts against a window critic
// (envs-and-cartpole.md §5, mujoco-pipeline.md §3.6 "GAN round").
#pragma once

#include <ATen/core/Generator.h>
#include <torch/optim/adam.h>

#include <functional>
#include <string>

#include "ndrl/core/metrics.hpp"
#include "ndrl/dynamics/critic.hpp"
#include "ndrl/dynamics/transition_model.hpp"
#include "ndrl/train/windows.hpp"

namespace ndrl::train {

struct WganConfig {
  int iterations = 5000;  // MuJoCo: 5000 in epoch 0, then `later_iterations`; CartPole 8000
  int later_iterations = 500;
  int batch = 128;        // CartPole 256
  double generator_lr = 8e-4;
  double critic_lr = 4e-5;  // CartPole 8e-5
  double beta1 = 0.0, beta2 = 0.9;
  double gp_weight = 10.0;
  int n_critic = 1;
  // > 0: the generator leaves each train_wgan call as the exponential moving average of its
  // iterates in that call (shadow = d * shadow + (1 - d) * param after every generator step,
  // from the starting weights), not as its last iterate. 0 (the code): the last iterate.
  double generator_ema = 0.0;

  template <class V>
  void fields(V& v) {
    v("iterations", iterations);
    v("later_iterations", later_iterations);
    v("batch", batch);
    v("generator_lr", generator_lr);
    v("critic_lr", critic_lr);
    v("beta1", beta1);
    v("beta2", beta2);
    v("gp_weight", gp_weight);
    v("n_critic", n_critic);
    v("generator_ema", generator_ema);
  }
  void validate(const std::string& prefix) const;
};

struct WganReport {
  int iterations = 0;
  double critic_loss = 0, generator_loss = 0, gradient_penalty = 0, w_distance = 0;  // last iteration
};

// Draws one batch of normalised real windows.
using BatchSource = std::function<WindowSet(int batch)>;

// The CartPole GAN's batches: consecutive slices of a random permutation of `windows`, drawn
// anew from `gen` once a pass is used up (the last slice of a pass may be short; a batch larger
// than the set is the whole set in a new order).
BatchSource reshuffled_batches(WindowSet windows, at::Generator& gen);
// The MuJoCo GAN's batches: `batch` windows drawn uniformly without replacement, every time.
BatchSource random_batches(WindowSet windows, at::Generator& gen);

// `iterations` iterations of: n_critic critic steps (mean D(fake) - mean D(real) + GP, fakes
// detached), then one generator step on the same batch with fresh noise (-mean D(fake)).
// Fakes are the model's rollouts from the real o_0 under the real actions. Only the
// parameters held by `generator_opt` change; freezing the drift is the caller's job. Logs
// critic_loss, generator_loss, gp and w_distance (= critic loss - GP) every `log_every`.
// `after_iteration`, when set, is called with the number of iterations done after each one
// (it sees the raw iterates; with generator_ema the average replaces them when the call ends).
WganReport train_wgan(dynamics::TransitionModel& model, dynamics::WganCritic& critic, torch::optim::Adam& generator_opt,
                      torch::optim::Adam& critic_opt, const BatchSource& source, int iterations, const WganConfig& config,
                      at::Generator& gen, MetricsLog* metrics, const std::string& phase, std::int64_t step_offset = 0,
                      int log_every = 10, const std::function<void(int)>& after_iteration = {});

}  // namespace ndrl::train
