#include "ndrl/dynamics/neural_ode.hpp"

#include <torch/torch.h>

#include "ndrl/core/config.hpp"

namespace ndrl::dynamics {

void NeuralOdeConfig::validate(const std::string& prefix) const {
  require(width >= 1, join_field(prefix, "width"), width, "must be >= 1");
  require(n_hidden >= 1, join_field(prefix, "n_hidden"), n_hidden, "must be >= 1");
  nn::parse_activation(activation, join_field(prefix, "activation"));
  parse_solver(solver, join_field(prefix, "solver"));
  require(substeps >= 1 && substeps <= 1000, join_field(prefix, "substeps"), substeps, "must be in [1, 1000]");
}

NeuralOde::NeuralOde(ModelDims dims, const NeuralOdeConfig& config)
    : TransitionModel(dims), config_(config), solver_(parse_solver(config.solver, "model.ode.solver")) {
  config_.validate("model.ode");
  field_ = register_module(
      "field", nn::Mlp(nn::MlpSpec::uniform(dims.act_dim + dims.obs_dim, dims.obs_dim, config.width, config.n_hidden,
                                            nn::parse_activation(config.activation, "model.ode.activation"))));
}

at::Tensor NeuralOde::drift(const at::Tensor& action, const at::Tensor& obs) {
  return field_->forward(torch::cat({action, obs}, -1));
}

at::Tensor NeuralOde::next(const at::Tensor& obs, const at::Tensor& action) {
  return ode_integrate(
      solver_, [&](const at::Tensor& y) { return drift(action, y); }, obs, dims().dt_s, config_.substeps);
}

ModelState NeuralOde::step(const ModelState& state, const at::Tensor& action, c10::optional<at::Generator>) {
  return {next(state.obs, action), {}};
}

}  // namespace ndrl::dynamics
