#include "ndrl/dynamics/critic.hpp"

#include <torch/torch.h>

#include "ndrl/core/config.hpp"

namespace ndrl::dynamics {

void CriticConfig::validate(const std::string& prefix) const {
  require(!hidden.empty(), join_field(prefix, "hidden"), "[]", "must list at least one hidden width");
  for (int w : hidden) require(w >= 1, join_field(prefix, "hidden"), w, "widths must be >= 1");
}

WganCriticImpl::WganCriticImpl(int obs_dim, int act_dim, int window, const CriticConfig& config) : config_(config) {
  config_.validate("model.critic");
  nn::MlpSpec spec;
  spec.in = window * (obs_dim + (config.include_actions ? act_dim : 0));
  spec.out = 1;
  spec.hidden = config.hidden;
  spec.activation = config.activation;
  spec.layer_norm = config.layer_norm;
  spec.output_activation = config.tanh_output ? nn::Activation::tanh : nn::Activation::none;
  net_ = register_module("net", nn::Mlp(spec));
}

at::Tensor WganCriticImpl::forward(const at::Tensor& obs, const at::Tensor& actions) {
  const auto batch = obs.size(0);
  auto flat = obs.transpose(1, 2).reshape({batch, -1});  // [B, S * T], feature-major
  if (config_.include_actions) flat = torch::cat({actions.transpose(1, 2).reshape({batch, -1}), flat}, 1);
  return net_->forward(flat);
}

at::Tensor gradient_penalty(WganCritic& critic, const at::Tensor& real, const at::Tensor& fake,
                            const at::Tensor& actions, const at::Tensor& eps, double weight) {
  const auto mix = eps.view({-1, 1, 1});
  auto x_hat = (mix * real + (1 - mix) * fake).detach().requires_grad_(true);
  const auto score = critic->forward(x_hat, actions);
  const auto grad = torch::autograd::grad({score.sum()}, {x_hat}, {}, /*retain_graph=*/true, /*create_graph=*/true)[0];
  const auto norm = grad.reshape({grad.size(0), -1}).norm(2, 1);
  return weight * (norm - 1).square().mean();
}

}  // namespace ndrl::dynamics
