#include "ndrl/dynamics/neural_ode.hpp"

#include <torch/torch.h>

#include "ndrl/core/config.hpp"
#include "ndrl/nn/init.hpp"

namespace ndrl::dynamics {

void NeuralOdeConfig::validate(const std::string& prefix) const {
  require(width >= 1, join_field(prefix, "width"), width, "must be >= 1");
  require(n_hidden >= 1, join_field(prefix, "n_hidden"), n_hidden, "must be >= 1");
  require(substeps >= 1 && substeps <= 1000, join_field(prefix, "substeps"), substeps, "must be in [1, 1000]");
}

NeuralOde::NeuralOde(ModelDims dims, const NeuralOdeConfig& config)
    : TransitionModel(dims), config_(config), solver_(config.solver) {
  config_.validate("model.ode");
  field_ = register_module(
      "field", nn::Mlp(nn::MlpSpec::uniform(dims.act_dim + dims.obs_dim, dims.obs_dim, config.width, config.n_hidden,
                                            config.activation)));
}

void RemapConfig::validate(const std::string& prefix, int obs_dim) const {
  require(width >= 1, join_field(prefix, "width"), width, "must be >= 1");
  require(n_hidden >= 1, join_field(prefix, "n_hidden"), n_hidden, "must be >= 1");
  const auto act = activation;
  if (init == RemapInit::identity) {
    require(n_hidden == 1, join_field(prefix, "n_hidden"), n_hidden, "must be 1 with init identity");
    require(act == nn::Activation::leaky_relu || act == nn::Activation::relu, join_field(prefix, "activation"),
            enum_name(activation), "must be leaky_relu or relu with init identity");
    require(width >= 2 * obs_dim, join_field(prefix, "width"), width, "must be >= 2 x obs dims with init identity");
  }
}

std::vector<at::Tensor> NeuralOde::add_remap(const RemapConfig& remap, at::Generator& gen) {
  const int S = dims().obs_dim, A = dims().act_dim;
  remap.validate("remap", S);
  require(!has_remap(), "remap", "twice", "a drift takes one remap");
  const auto act = remap.activation;
  remap_ = register_module("remap", nn::Mlp(nn::MlpSpec::uniform(S + A, S, remap.width, remap.n_hidden, act)));
  nn::init_default(*remap_, gen);
  if (remap.init == RemapInit::identity) {
    // With phi(x) = leaky_relu(x), phi(x) - phi(-x) = (1 + slope) x for every x: hidden unit j
    // carries +f_j, unit S + j carries -f_j, and the output recombines them.
    const double slope = act == nn::Activation::leaky_relu ? 0.2 : 0.0;
    torch::NoGradGuard no_grad;
    auto& in = remap_->layers().front();
    auto& out = remap_->layers().back();
    in->weight.zero_();
    in->bias.zero_();
    out->weight.zero_();
    out->bias.zero_();
    for (int j = 0; j < S; ++j) {
      in->weight[j][j] = 1.0;
      in->weight[S + j][j] = -1.0;
      out->weight[j][j] = 1.0 / (1.0 + slope);
      out->weight[j][S + j] = -1.0 / (1.0 + slope);
    }
  }
  for (auto& p : field_->parameters()) p.requires_grad_(false);
  return remap_->parameters();
}

at::Tensor NeuralOde::drift(const at::Tensor& action, const at::Tensor& obs) {
  auto f = field_->forward(torch::cat({action, obs}, -1));
  if (has_remap()) f = remap_->forward(torch::cat({f, action}, -1));
  return f;
}

at::Tensor NeuralOde::next(const at::Tensor& obs, const at::Tensor& action) {
  return ode_integrate(
      solver_, [&](const at::Tensor& y) { return drift(action, y); }, obs, dims().dt_s, config_.substeps);
}

ModelState NeuralOde::step(const ModelState& state, const at::Tensor& action, c10::optional<at::Generator>) {
  return {next(state.obs, action), {}};
}

}  // namespace ndrl::dynamics
