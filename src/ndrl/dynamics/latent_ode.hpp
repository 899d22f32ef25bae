// L-ODE: a latent ODE with a GRU encoder (mujoco-pipeline.md §3.3, §4).
//
//   encoder   h = GRU([a_i; o_i], i = 0..T-2), final hidden state (training only)
//   head      (mu, logvar) = Linear(H -> 25) Tanh Linear(25 -> 2L) (h)
//   step F    z~ = Transform([a; z; s])  (one Linear, action, latent, observation)
//             z' = z~ + solve(f_z, z~, dt)  (one 3/8-rule RK4 step by default)
//   emission  s' = E(z')  (one Linear)
//
// Online and in rollouts the latent starts from the prior z0 ~ N(0, I); filtering advances it
// with F fed the real observation (§4). The encoder is used by the ELBO only (train/elbo.hpp).
#pragma once

#include <torch/nn/modules/linear.h>
#include <torch/nn/modules/rnn.h>

#include <string>
#include <utility>

#include "ndrl/dynamics/solvers.hpp"
#include "ndrl/dynamics/transition_model.hpp"
#include "ndrl/nn/mlp.hpp"

namespace ndrl::dynamics {

struct LatentOdeConfig {
  int latent_dim = 128;         // L
  int encoder_hidden = 128;     // GRU hidden size
  int head_hidden = 25;         // posterior head's hidden width
  int field_width = 128;        // f_z: n_hidden layers of this width, Tanh
  int field_hidden = 2;
  nn::Activation field_activation = nn::Activation::tanh;
  double kl_weight = 0.99;      // ELBO: MSE_mean + kl_weight * KL_sum (no annealing)
  Solver solver = Solver::rk4_38;  // the code's fixed-grid RK4; the paper says euler (§11 item 2)
  int substeps = 1;             // integrator steps of f_z per env step

  template <class V>
  void fields(V& v) {
    v("latent_dim", latent_dim);
    v("encoder_hidden", encoder_hidden);
    v("head_hidden", head_hidden);
    v("field_width", field_width);
    v("field_hidden", field_hidden);
    v("field_activation", field_activation);
    v("kl_weight", kl_weight);
    v("solver", solver);
    v("substeps", substeps);
  }
  void validate(const std::string& prefix) const;
};

class LatentOde : public TransitionModel {
 public:
  LatentOde(ModelDims dims, const LatentOdeConfig& config);
  std::string kind() const override { return "lode"; }
  bool latent() const override { return true; }
  int latent_dim() const { return config_.latent_dim; }

  // The posterior q(z0 | window) from obs [B, T, S] and actions [B, T, A]: the GRU reads
  // (a_i, o_i) for i = 0..T-2. Returns (mu, logvar), each [B, L].
  std::pair<at::Tensor, at::Tensor> encode(const at::Tensor& obs, const at::Tensor& actions);
  // The latent step F(a, z, s) -> z' [B, L].
  at::Tensor transition(const at::Tensor& action, const at::Tensor& latent, const at::Tensor& obs);
  // The emission E(z) -> s [B, S].
  at::Tensor emit(const at::Tensor& latent);

  // {obs, z0}: z0 ~ N(0, I) from `gen`, zeros without one.
  ModelState init(const at::Tensor& obs, c10::optional<at::Generator> gen) override;
  // {E(z'), z'} with z' = F(a, z, s) and s the state's (own or real) observation; the step is
  // deterministic, so `gen` is not used.
  ModelState step(const ModelState& state, const at::Tensor& action, c10::optional<at::Generator> gen) override;
  // {real_obs, F(a, z, s)}: s is the state's observation, the real one when the state came
  // from init() or an earlier filter().
  ModelState filter(const ModelState& state, const at::Tensor& real_obs, const at::Tensor& action) override;

  const LatentOdeConfig& config() const { return config_; }

 private:
  LatentOdeConfig config_;
  Solver solver_;
  torch::nn::GRU encoder_{nullptr};
  nn::Mlp head_{nullptr};
  torch::nn::Linear transform_{nullptr};
  nn::Mlp field_{nullptr};
  torch::nn::Linear emission_{nullptr};
  // Without gradients: the transform and the emission as fused, packed layers (nn/fused.hpp).
  std::shared_ptr<nn::FusedMlp> fused_transform_, fused_emission_;
};

}  // namespace ndrl::dynamics
