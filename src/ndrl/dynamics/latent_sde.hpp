// L-SDE: the L-ODE's latent step as drift (frozen while the GAN trains), a learned latent
// diffusion and a new emission trained by WGAN-GP only (mujoco-pipeline.md §3.4, §4):
//   z' = F(a, z, s) + g([a; s; z]) sqrt(dt) eps,  eps scalar per sample (or diagonal),
//   s' = clip(E_sigma(z')).
// Filtering is the L-ODE's deterministic filter: no diffusion, no E_sigma (§11 item 16).
#pragma once

#include "ndrl/nn/mlp.hpp"

#include <torch/nn/modules/linear.h>

#include <memory>
#include <string>
#include <vector>

#include "ndrl/dynamics/latent_ode.hpp"
#include "ndrl/dynamics/sde_model.hpp"

namespace ndrl::dynamics {

struct LatentSdeConfig {
  int width = 100;  // g: n_hidden layers of `width`, Tanh, output L (any sign)
  int n_hidden = 2;
  nn::Activation activation = nn::Activation::tanh;
  SdeNoise noise = SdeNoise::scalar;  // scalar: one Brownian motion per sample shared by all L dims; diagonal
  bool clip = true;              // clamp s' to the normalised training data's range

  template <class V>
  void fields(V& v) {
    v("width", width);
    v("n_hidden", n_hidden);
    v("activation", activation);
    v("noise", noise);
    v("clip", clip);
  }
  void validate(const std::string& prefix) const;
};

class LatentSde : public SdeModel {
 public:
  LatentSde(std::shared_ptr<LatentOde> drift, const LatentSdeConfig& config);
  std::string kind() const override { return "lsde"; }
  bool latent() const override { return true; }

  // The drift's prior start {obs, z0}.
  ModelState init(const at::Tensor& obs, c10::optional<at::Generator> gen) override;
  // With `gen` the diffusion is sampled; without it z' = F(a, z, s). Either way s' = clip(E_sigma(z')).
  ModelState step(const ModelState& state, const at::Tensor& action, c10::optional<at::Generator> gen) override;
  // The L-ODE's deterministic filter, unchanged.
  ModelState filter(const ModelState& state, const at::Tensor& real_obs, const at::Tensor& action) override;

  // g(a, s, z) -> [B, L].
  at::Tensor diffusion(const at::Tensor& action, const at::Tensor& obs, const at::Tensor& latent);
  // E_sigma(z) -> [B, S], unclipped.
  at::Tensor emit(const at::Tensor& latent);
  // Its generator parts (SdeModel: what the GAN trains, clip bounds): g, then E_sigma.

  std::shared_ptr<LatentOde> drift_model() const { return drift_; }
  const LatentSdeConfig& config() const { return config_; }

 private:
  LatentSdeConfig config_;
  std::shared_ptr<LatentOde> drift_;
  nn::Mlp diffusion_{nullptr};
  torch::nn::Linear emission_{nullptr};
  std::shared_ptr<nn::FusedMlp> fused_emission_;  // E_sigma without gradients (nn/fused.hpp)
};

}  // namespace ndrl::dynamics
