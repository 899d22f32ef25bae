#include "ndrl/dynamics/neural_sde.hpp"

#include <torch/torch.h>

#include <cmath>

#include "ndrl/core/config.hpp"
#include "ndrl/nn/init.hpp"

namespace ndrl::dynamics {

void NeuralSdeConfig::validate(const std::string& prefix) const {
  require(width >= 1, join_field(prefix, "width"), width, "must be >= 1");
  require(n_hidden >= 1, join_field(prefix, "n_hidden"), n_hidden, "must be >= 1");
  require(projection_width >= 1, join_field(prefix, "projection_width"), projection_width, "must be >= 1");
  require(substeps >= 1 && substeps <= 1000, join_field(prefix, "substeps"), substeps, "must be in [1, 1000]");
}

NeuralSde::NeuralSde(std::shared_ptr<NeuralOde> drift, const NeuralSdeConfig& config)
    : SdeModel(drift->dims()), config_(config), drift_(std::move(drift)) {
  config_.validate("model.sde");
  const auto& d = dims();
  register_module("drift", drift_);
  diffusion_ = register_module(
      "diffusion", nn::Mlp(nn::MlpSpec::uniform(d.act_dim + d.obs_dim, d.obs_dim, config.width, config.n_hidden,
                                                config.activation)));
  if (config_.projection)
    projection_ = register_module("projection", nn::Mlp(nn::MlpSpec::uniform(d.obs_dim, d.obs_dim, config.projection_width,
                                                                              1, nn::Activation::leaky_relu)));
  add_generator_part(diffusion_.ptr());
  if (projection_) add_generator_part(projection_.ptr());
  register_clip_bounds();
}

at::Tensor NeuralSde::diffusion(const at::Tensor& action, const at::Tensor& obs) {
  return diffusion_->forward(torch::cat({action, obs}, -1));
}

ModelState NeuralSde::step(const ModelState& state, const at::Tensor& action, c10::optional<at::Generator> gen) {
  // Under a projection the SDE's own state rides in `latent`; the emitted observation is P(s).
  at::Tensor s = state.latent.defined() ? state.latent : state.obs;
  const double h = dims().dt_s / config_.substeps;
  const auto batch = s.size(0);
  for (int i = 0; i < config_.substeps; ++i) {
    at::Tensor eps;
    if (gen) {
      eps = config_.noise == SdeNoise::scalar ? at::normal(0.0, 1.0, {batch}, gen, s.options())
                                      : at::normal(0.0, 1.0, s.sizes(), gen, s.options());
    }
    s = euler_maruyama_step([&](const at::Tensor& y) { return drift_->drift(action, y); },
                            [&](const at::Tensor& y) { return diffusion(action, y); }, s, h, eps);
  }
  if (config_.clip) s = clip(s);
  if (projection_) return {projection_->forward(s), s};
  return {s, {}};
}

}  // namespace ndrl::dynamics
