#include "ndrl/envs/task_fns.hpp"

#include <torch/torch.h>

#include <cmath>

#include "ndrl/core/config.hpp"
#include "ndrl/envs/cartpole.hpp"

namespace ndrl::envs {

TaskFns::TaskFns(EnvSpec spec, TaskOptions options) : spec_(std::move(spec)), options_(std::move(options)) {
  facts_ = mujoco_task_facts(spec_.family);
  if (!facts_ && spec_.family != Family::cartpole) {
    throw Error(ExitCode::failure, std::string("no task functions for env family '") + family_name(spec_.family) + "'");
  }
}

at::Tensor TaskFns::feature(const at::Tensor& obs, int full_index) const {
  const int i = spec_.obs_index_of(full_index);
  return i < 0 ? at::Tensor() : obs.select(-1, i);
}

at::Tensor TaskFns::reward(const at::Tensor& obs, const at::Tensor& act, const at::Tensor& next_obs) const {
  if (spec_.family == Family::cartpole) return torch::ones(next_obs.sizes().slice(0, next_obs.dim() - 1), next_obs.options());
  torch::Tensor forward;  // [...]
  const at::Tensor x0 = feature(obs, 0);
  if (options_.reward_feature == RewardFeature::faithful) {
    forward = (next_obs.select(-1, 0) - obs.select(-1, 0)) / spec_.dt_s;
  } else if (x0.defined()) {
    forward = (feature(next_obs, 0) - x0) / spec_.dt_s;
  } else {
    const int vx = facts_->x_velocity_index();
    forward = 0.5 * (feature(obs, vx) + feature(next_obs, vx));
  }
  if (facts_->forward_reward_weight != 1.0) forward = facts_->forward_reward_weight * forward;
  return forward + facts_->healthy_reward - facts_->ctrl_cost_weight * act.square().sum(-1);
}

at::Tensor TaskFns::terminated(const at::Tensor& next_obs) const {
  const auto batch = next_obs.sizes().slice(0, next_obs.dim() - 1);
  if (spec_.family == Family::cartpole) {
    const auto x = next_obs.select(-1, 0);
    const auto theta = next_obs.select(-1, 2);
    const double xt = CartPoleConstants::x_threshold, tt = CartPoleConstants::theta_threshold_rad;
    return (x < -xt) | (x > xt) | (theta < -tt) | (theta > tt);
  }
  auto none = torch::zeros(batch, next_obs.options().dtype(torch::kBool));
  if (!spec_.can_terminate) return none;
  if (!spec_.masked_dims.empty() && options_.pomdp_termination == PomdpTermination::never) return none;

  auto healthy = torch::isfinite(next_obs).all(-1);
  // v inside the open range, comparing only against its finite ends.
  const auto inside = [](const at::Tensor& v, const OpenRange& r) {
    at::Tensor ok;
    if (std::isfinite(r.low)) ok = v > r.low;
    if (std::isfinite(r.high)) ok = ok.defined() ? ok & (v < r.high) : v < r.high;
    return ok;
  };
  const auto require = [&](const at::Tensor& ok) {
    if (ok.defined()) healthy = healthy & ok;
  };
  if (facts_->state_range) {
    // Every observed entry from full index 2 on (angles and velocities).
    std::vector<int64_t> rest;
    for (int i = 0; i < spec_.obs_dim; ++i)
      if (spec_.full_obs_index[static_cast<std::size_t>(i)] >= 2) rest.push_back(i);
    if (!rest.empty()) {
      const auto ok = inside(next_obs.index_select(-1, torch::tensor(rest, torch::kLong)), *facts_->state_range);
      if (ok.defined()) healthy = healthy & ok.all(-1);
    }
  }
  const at::Tensor z = feature(next_obs, 1);
  const at::Tensor angle = feature(next_obs, 2);
  if (z.defined() && facts_->z_range) require(inside(z, *facts_->z_range));
  if (angle.defined() && facts_->angle_range) require(inside(angle, *facts_->angle_range));
  return ~healthy;
}

}  // namespace ndrl::envs
