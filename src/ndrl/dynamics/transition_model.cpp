#include "ndrl/dynamics/transition_model.hpp"

#include <torch/torch.h>

namespace ndrl::dynamics {

TransitionModel::TransitionModel(ModelDims dims) : dims_(dims) {
  const auto identity = nn::Standardizer::identity(dims.obs_dim, dims.act_dim);
  obs_mean_ = register_buffer("obs_mean", identity.obs_mean);
  obs_std_ = register_buffer("obs_std", identity.obs_std);
  act_mean_ = register_buffer("act_mean", identity.act_mean);
  act_std_ = register_buffer("act_std", identity.act_std);
}

ModelState TransitionModel::init(const at::Tensor& obs, c10::optional<at::Generator>) { return {obs, {}}; }

ModelState TransitionModel::filter(const ModelState&, const at::Tensor& real_obs, const at::Tensor&) {
  return {real_obs, {}};
}

at::Tensor TransitionModel::rollout(const at::Tensor& obs0, const at::Tensor& actions, int horizon,
                                    c10::optional<at::Generator> gen) {
  std::vector<at::Tensor> path{obs0};
  path.reserve(static_cast<std::size_t>(horizon));
  ModelState state = init(obs0, gen);
  for (int t = 0; t + 1 < horizon; ++t) {
    state = step(state, actions.select(1, t), gen);
    path.push_back(state.obs);
  }
  return torch::stack(path, 1);
}

nn::Standardizer TransitionModel::standardizer() const { return {obs_mean_, obs_std_, act_mean_, act_std_}; }

void TransitionModel::set_standardizer(const nn::Standardizer& s) {
  torch::NoGradGuard no_grad;
  obs_mean_.copy_(s.obs_mean);
  obs_std_.copy_(s.obs_std);
  act_mean_.copy_(s.act_mean);
  act_std_.copy_(s.act_std);
}

}  // namespace ndrl::dynamics
