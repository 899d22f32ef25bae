#include "ndrl/dynamics/latent_ode.hpp"

#include <torch/torch.h>

#include <cmath>

#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/nn/fused.hpp"

namespace ndrl::dynamics {

void LatentOdeConfig::validate(const std::string& prefix) const {
  require(latent_dim >= 1, join_field(prefix, "latent_dim"), latent_dim, "must be >= 1");
  require(encoder_hidden >= 1, join_field(prefix, "encoder_hidden"), encoder_hidden, "must be >= 1");
  require(head_hidden >= 1, join_field(prefix, "head_hidden"), head_hidden, "must be >= 1");
  require(field_width >= 1, join_field(prefix, "field_width"), field_width, "must be >= 1");
  require(field_hidden >= 1, join_field(prefix, "field_hidden"), field_hidden, "must be >= 1");
  require(kl_weight >= 0.0 && std::isfinite(kl_weight), join_field(prefix, "kl_weight"), kl_weight,
          "must be finite and >= 0");
  require(substeps >= 1 && substeps <= 1000, join_field(prefix, "substeps"), substeps, "must be in [1, 1000]");
}

LatentOde::LatentOde(ModelDims dims, const LatentOdeConfig& config)
    : TransitionModel(dims),
      config_(config),
      solver_(config.solver),
      fused_transform_(std::make_shared<nn::FusedMlp>()),
      fused_emission_(std::make_shared<nn::FusedMlp>()) {
  config_.validate("model.lode");
  const int S = dims.obs_dim, A = dims.act_dim, L = config_.latent_dim;
  encoder_ = register_module(
      "encoder", torch::nn::GRU(torch::nn::GRUOptions(A + S, config_.encoder_hidden).num_layers(1).batch_first(true)));
  head_ = register_module("head", nn::Mlp(nn::MlpSpec::uniform(config_.encoder_hidden, 2 * L, config_.head_hidden, 1,
                                                               nn::Activation::tanh)));
  transform_ = register_module("transform", torch::nn::Linear(A + L + S, L));
  field_ = register_module(
      "field", nn::Mlp(nn::MlpSpec::uniform(L, L, config_.field_width, config_.field_hidden,
                                            config_.field_activation)));
  emission_ = register_module("emission", torch::nn::Linear(L, S));
}

std::pair<at::Tensor, at::Tensor> LatentOde::encode(const at::Tensor& obs, const at::Tensor& actions) {
  const auto T = obs.size(1);
  if (T < 2) throw Error(ExitCode::failure, "latent ODE encoder: windows need >= 2 states, got " + std::to_string(T));
  // [B, T-1, A+S]: the last observation of a window is not encoded (§11 item 5).
  const auto inputs = torch::cat({actions.slice(1, 0, T - 1), obs.slice(1, 0, T - 1)}, -1);
  const auto h = std::get<1>(encoder_->forward(inputs)).select(0, -1);  // [B, H], the last layer's final state
  const auto stats = head_->forward(h);                                 // [B, 2L]
  const auto L = config_.latent_dim;
  return {stats.slice(-1, 0, L), stats.slice(-1, L, 2 * L)};
}

at::Tensor LatentOde::transition(const at::Tensor& action, const at::Tensor& latent, const at::Tensor& obs) {
  const auto z_tilde = nn::linear(*fused_transform_, transform_, torch::cat({action, latent, obs}, -1));
  return ode_integrate(
      solver_, [&](const at::Tensor& z) { return field_->forward(z); }, z_tilde, dims().dt_s, config_.substeps);
}

at::Tensor LatentOde::emit(const at::Tensor& latent) { return nn::linear(*fused_emission_, emission_, latent); }

ModelState LatentOde::init(const at::Tensor& obs, c10::optional<at::Generator> gen) {
  const std::vector<std::int64_t> shape{obs.size(0), config_.latent_dim};
  return {obs, gen ? at::normal(0.0, 1.0, shape, gen, obs.options()) : torch::zeros(shape, obs.options())};
}

namespace {
void require_latent(const ModelState& state, const char* where) {
  if (!state.latent.defined())
    throw Error(ExitCode::failure, std::string(where) + ": the state carries no latent; start it with init()");
}
}  // namespace

ModelState LatentOde::step(const ModelState& state, const at::Tensor& action, c10::optional<at::Generator>) {
  require_latent(state, "latent ODE step");
  auto z = transition(action, state.latent, state.obs);
  return {emit(z), z};
}

ModelState LatentOde::filter(const ModelState& state, const at::Tensor& real_obs, const at::Tensor& action) {
  require_latent(state, "latent ODE filter");
  return {real_obs, transition(action, state.latent, state.obs)};
}

}  // namespace ndrl::dynamics
