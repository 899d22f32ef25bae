#include "ndrl/dynamics/latent_sde.hpp"

#include <torch/torch.h>

#include <cmath>
#include <limits>

#include "ndrl/core/config.hpp"
#include "ndrl/nn/fused.hpp"
#include "ndrl/nn/init.hpp"

namespace ndrl::dynamics {

void LatentSdeConfig::validate(const std::string& prefix) const {
  require(width >= 1, join_field(prefix, "width"), width, "must be >= 1");
  require(n_hidden >= 1, join_field(prefix, "n_hidden"), n_hidden, "must be >= 1");
}

LatentSde::LatentSde(std::shared_ptr<LatentOde> drift, const LatentSdeConfig& config)
    : SdeModel(drift->dims()),
      config_(config),
      drift_(std::move(drift)),
      fused_emission_(std::make_shared<nn::FusedMlp>()) {
  config_.validate("model.lsde");
  const int S = dims().obs_dim, A = dims().act_dim, L = drift_->latent_dim();
  register_module("drift", drift_);
  diffusion_ = register_module(
      "diffusion", nn::Mlp(nn::MlpSpec::uniform(A + S + L, L, config_.width, config_.n_hidden,
                                                config_.activation)));
  emission_ = register_module("emission", torch::nn::Linear(L, S));
  add_generator_part(diffusion_.ptr());
  add_generator_part(emission_.ptr());
  register_clip_bounds();
}

ModelState LatentSde::init(const at::Tensor& obs, c10::optional<at::Generator> gen) { return drift_->init(obs, gen); }

at::Tensor LatentSde::diffusion(const at::Tensor& action, const at::Tensor& obs, const at::Tensor& latent) {
  return diffusion_->forward(torch::cat({action, obs, latent}, -1));
}

at::Tensor LatentSde::emit(const at::Tensor& latent) { return nn::linear(*fused_emission_, emission_, latent); }

ModelState LatentSde::step(const ModelState& state, const at::Tensor& action, c10::optional<at::Generator> gen) {
  if (!state.latent.defined())
    throw Error(ExitCode::failure, "latent SDE step: the state carries no latent; start it with init()");
  const auto& z = state.latent;
  auto z_next = drift_->transition(action, z, state.obs);
  if (gen) {
    const auto batch = z.size(0);
    const auto eps = config_.noise == SdeNoise::scalar ? at::normal(0.0, 1.0, {batch, 1}, gen, z.options())  // [B, 1]
                                               : at::normal(0.0, 1.0, z.sizes(), gen, z.options());  // [B, L]
    z_next = z_next + diffusion(action, state.obs, z) * (std::sqrt(dims().dt_s) * eps);
  }
  auto s = emit(z_next);
  if (config_.clip) s = clip(s);
  return {s, z_next};
}

ModelState LatentSde::filter(const ModelState& state, const at::Tensor& real_obs, const at::Tensor& action) {
  return drift_->filter(state, real_obs, action);
}

}  // namespace ndrl::dynamics
