// The one interface planners, trainers and the learned-env wrapper see (design.md §3).
//
// Models work in model coordinates: observations and actions scaled by the model's
// Standardizer (CartPole: fixed dataset statistics, actions included; MuJoCo: the running
// observation statistics, actions raw). The standardizer's tensors are module buffers, so a
// checkpoint of the module carries them.
#pragma once

#include <ATen/core/Generator.h>
#include <torch/nn/module.h>

#include <optional>
#include <string>
#include <utility>

#include "ndrl/nn/normalizer.hpp"

namespace ndrl::dynamics {

struct ModelState {
  ModelState() = default;
  ModelState(at::Tensor obs_, at::Tensor latent_ = {}, at::Tensor reward_ = {})
      : obs(std::move(obs_)), latent(std::move(latent_)), reward(std::move(reward_)) {}

  at::Tensor obs;     // [B, S] model coordinates: the model's current (predicted) observation
  at::Tensor latent;  // [B, L] for latent models (and the SDE state under a projection), else undefined
  at::Tensor reward;  // [B, 1] the reward of the step that led here, from models that predict one, else undefined
};

struct ModelDims {
  int obs_dim = 0;
  int act_dim = 0;
  double dt_s = 0.0;
};

class TransitionModel : public torch::nn::Module {
 public:
  explicit TransitionModel(ModelDims dims);

  virtual std::string kind() const = 0;  // "ode", "sde", "lode", "lsde", "ens": a label (files, logs)
  // Capabilities, which callers ask instead of the kind. Latent: the state carries a latent that
  // filter() advances from real observations. Stochastic: step() samples when given a generator.
  virtual bool latent() const { return false; }
  virtual bool stochastic() const { return false; }
  // Predicts reward: step() fills ModelState::reward (MBPO's rollouts need it).
  virtual bool predicts_reward() const { return false; }
  const ModelDims& dims() const { return dims_; }

  // Start states for observations [B, S]; latent models draw z0 ~ N(0, I) from `gen` (zeros
  // without one).
  virtual ModelState init(const at::Tensor& obs, c10::optional<at::Generator> gen);
  // One env step under `action` [B, A]. With `gen` the model samples its noise (SDE
  // diffusion, ensemble member and Gaussian); without it, the deterministic step (drift only,
  // means).
  virtual ModelState step(const ModelState& state, const at::Tensor& action, c10::optional<at::Generator> gen) = 0;
  // Online filtering after a real step: latent models advance their latent with the
  // deterministic step fed the real observation (mujoco-pipeline.md §4) and then hold the real
  // observation; state-space models simply hold it.
  virtual ModelState filter(const ModelState& state, const at::Tensor& real_obs, const at::Tensor& action);

  // Open loop from obs0 [B, S] under actions [B, >= T-1, A] (a_0..a_{T-2} used):
  // [B, T, S] with obs0 at t = 0.
  at::Tensor rollout(const at::Tensor& obs0, const at::Tensor& actions, int horizon, c10::optional<at::Generator> gen);

  nn::Standardizer standardizer() const;
  void set_standardizer(const nn::Standardizer& s);

 private:
  ModelDims dims_;
  at::Tensor obs_mean_, obs_std_, act_mean_, act_std_;
};

}  // namespace ndrl::dynamics
