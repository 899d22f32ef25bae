#include "ndrl/dynamics/learned_env.hpp"

#include <torch/torch.h>

#include "ndrl/core/rng.hpp"
#include "ndrl/nn/init.hpp"

namespace ndrl::dynamics {

LearnedEnv::LearnedEnv(std::unique_ptr<envs::Env> real, std::shared_ptr<TransitionModel> model, envs::TaskOptions task,
                       bool sample, std::uint64_t seed)
    : real_(std::move(real)),
      model_(std::move(model)),
      task_(real_->spec(), std::move(task)),
      spec_(real_->spec()),
      sample_(sample),
      gen_(nn::make_generator(Rng::derive(seed, "learned_env.noise").next_u64())),
      scale_(model_->standardizer()) {
  spec_.name = "learned:" + spec_.name;
  real_->reset(seed);
}

envs::Obs LearnedEnv::reset(std::optional<std::uint64_t> seed) {
  if (seed) gen_ = nn::make_generator(Rng::derive(*seed, "learned_env.noise").next_u64());
  envs::Obs obs = real_->reset(seed);
  torch::NoGradGuard no_grad;
  obs_ = torch::tensor(obs).view({1, -1});
  state_ = model_->init(scale_.obs_to_model(obs_), gen_);
  steps_ = 0;
  return obs;
}

envs::StepResult LearnedEnv::step(const envs::Action& action) {
  torch::NoGradGuard no_grad;
  const auto act = torch::tensor(action).view({1, -1});
  state_ = model_->step(state_, scale_.act_to_model(act), sample_ ? c10::optional<at::Generator>(gen_) : c10::nullopt);
  const auto next = scale_.obs_from_model(state_.obs);
  envs::StepResult r;
  r.reward = task_.reward(obs_, act, next).item<double>();
  r.terminated = task_.terminated(next).item<bool>();
  ++steps_;
  r.truncated = steps_ >= spec_.max_episode_steps;
  const auto flat = next.contiguous();
  r.obs.assign(flat.data_ptr<float>(), flat.data_ptr<float>() + flat.numel());
  obs_ = next;
  return r;
}

}  // namespace ndrl::dynamics
