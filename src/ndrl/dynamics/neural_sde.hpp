// N-SDE: the N-ODE's drift (frozen while the diffusion trains) plus a learned diffusion,
// integrated by Euler-Maruyama (envs-and-cartpole.md §5, mujoco-pipeline.md §3.2):
//   s' = clip(s + dt f(a, s) + g(a, s) sqrt(dt) eps),  eps scalar per sample (or diagonal).
#pragma once

#include "ndrl/nn/mlp.hpp"

#include <memory>
#include <string>

#include "ndrl/dynamics/neural_ode.hpp"
#include "ndrl/dynamics/sde_model.hpp"

namespace ndrl::dynamics {

struct NeuralSdeConfig {
  int width = 100;
  int n_hidden = 2;
  nn::Activation activation = nn::Activation::tanh;  // MuJoCo 2 x 100 Tanh; the CartPole preset 2 x 32 LeakyReLU
  SdeNoise noise = SdeNoise::scalar;  // scalar: one Brownian motion per sample; diagonal: one per dim
  bool clip = true;                 // clamp to the normalised training data's range (MuJoCo code)
  bool projection = false;          // the paper's Eq. 10 output MLP s_bar = P(s_hat) (absent in the code)
  int projection_width = 100;
  int substeps = 1;

  template <class V>
  void fields(V& v) {
    v("width", width);
    v("n_hidden", n_hidden);
    v("activation", activation);
    v("noise", noise);
    v("clip", clip);
    v("projection", projection);
    v("projection_width", projection_width);
    v("substeps", substeps);
  }
  void validate(const std::string& prefix) const;
};

class NeuralSde : public SdeModel {
 public:
  NeuralSde(std::shared_ptr<NeuralOde> drift, const NeuralSdeConfig& config);
  std::string kind() const override { return "sde"; }

  ModelState step(const ModelState& state, const at::Tensor& action, c10::optional<at::Generator> gen) override;

  at::Tensor diffusion(const at::Tensor& action, const at::Tensor& obs);
  // Its generator parts (SdeModel: what the GAN trains, clip bounds): the diffusion, then the
  // projection when there is one.
  std::shared_ptr<NeuralOde> drift_model() const { return drift_; }
  const NeuralSdeConfig& config() const { return config_; }

 private:
  NeuralSdeConfig config_;
  std::shared_ptr<NeuralOde> drift_;
  nn::Mlp diffusion_{nullptr};
  nn::Mlp projection_{nullptr};
};

}  // namespace ndrl::dynamics
