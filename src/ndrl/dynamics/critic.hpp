// The WGAN critic on flattened windows (envs-and-cartpole.md §5, mujoco-pipeline.md §3.5).
// Windows are flattened feature-major (index j * T + t), actions first when included.
#pragma once

#include <string>
#include <vector>

#include "ndrl/nn/mlp.hpp"

namespace ndrl::dynamics {

struct CriticConfig {
  std::vector<int> hidden{100, 64, 64};  // CartPole preset: 5 x 100
  nn::Activation activation = nn::Activation::tanh;       // CartPole: leaky_relu
  bool layer_norm = true;                // CartPole: false
  bool tanh_output = false;              // CartPole: true (bounded score, D8)
  bool include_actions = false;          // CartPole: true (D15); MuJoCo ignores actions

  template <class V>
  void fields(V& v) {
    v("hidden", hidden);
    v("activation", activation);
    v("layer_norm", layer_norm);
    v("tanh_output", tanh_output);
    v("include_actions", include_actions);
  }
  void validate(const std::string& prefix) const;
};

class WganCriticImpl : public torch::nn::Module {
 public:
  WganCriticImpl(int obs_dim, int act_dim, int window, const CriticConfig& config);
  // obs [B, T, S], actions [B, T, A] (ignored unless include_actions) -> scores [B, 1].
  at::Tensor forward(const at::Tensor& obs, const at::Tensor& actions);
  const CriticConfig& config() const { return config_; }

 private:
  CriticConfig config_;
  nn::Mlp net_{nullptr};
};
TORCH_MODULE(WganCritic);

// The gradient penalty of WGAN-GP: weight * mean_b (||d critic(x_hat_b) / d x_hat_b||_2 - 1)^2
// with x_hat = eps real + (1 - eps) fake, eps ~ U(0, 1) per sample, over the observation
// entries only (actions, when the critic reads them, are the real ones). The graph is kept
// (double back-propagation) so the penalty trains the critic.
at::Tensor gradient_penalty(WganCritic& critic, const at::Tensor& real, const at::Tensor& fake,
                            const at::Tensor& actions, const at::Tensor& eps, double weight);

}  // namespace ndrl::dynamics
