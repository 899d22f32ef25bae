// Equation numbers refer to Haarnoja et al., "Soft Actor-Critic Algorithms and Applications"
// (arXiv:1812.05905); the clipped double-Q target is Fujimoto et al. (TD3, 2018).
#include "ndrl/agents/sac.hpp"

#include <c10/core/InferenceMode.h>

#include <torch/torch.h>

#include <cmath>

#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/envs/env.hpp"
#include "ndrl/nn/checkpoint.hpp"
#include "ndrl/nn/fused.hpp"
#include "ndrl/nn/init.hpp"

namespace ndrl::agents {

// ---- configuration --------------------------------------------------------------------------

SacConfig SacConfig::cartpole() { return SacConfig{}; }

SacConfig SacConfig::mujoco(envs::Family family) {
  require(envs::is_mujoco(family), "sac.family", envs::family_name(family), "must be swimmer, hopper or walker2d");
  SacConfig c;
  c.hidden = 256;
  c.lr = 3e-4;
  c.batch = 128;
  c.alpha = family == envs::Family::swimmer ? 0.2 : 0.25;
  c.buffer_capacity = 1000000;
  return c;
}

void SacConfig::validate(const std::string& prefix) const {
  require(hidden >= 1, join_field(prefix, "hidden"), hidden, "must be >= 1");
  require(lr > 0.0, join_field(prefix, "lr"), lr, "must be > 0");
  require(batch >= 1, join_field(prefix, "batch"), batch, "must be >= 1");
  require(gamma >= 0.0 && gamma <= 1.0, join_field(prefix, "gamma"), gamma, "must be in [0, 1]");
  require(tau > 0.0 && tau <= 1.0, join_field(prefix, "tau"), tau, "must be in (0, 1]");
  require(alpha > 0.0, join_field(prefix, "alpha"), alpha, "must be > 0 (the initial value when auto_alpha)");
  require(buffer_capacity >= batch, join_field(prefix, "buffer_capacity"), buffer_capacity, "must be >= batch");
  require(log_std_min < log_std_max, join_field(prefix, "log_std_min"), log_std_min, "must be < log_std_max");
}

SacDims SacDims::from_env(const envs::EnvSpec& spec) {
  require(spec.act_dim >= 1 && static_cast<int>(spec.act_low.size()) == spec.act_dim &&
              static_cast<int>(spec.act_high.size()) == spec.act_dim,
          "env.act_dim", spec.act_dim, "must be >= 1 with one bound per action dim");
  for (int j = 1; j < spec.act_dim; ++j)
    require(spec.act_low[j] == spec.act_low[0] && spec.act_high[j] == spec.act_high[0], "env.act_low",
            spec.name, "SAC needs the same bounds on every action dim");
  SacDims d;
  d.obs_dim = spec.obs_dim;
  d.act_dim = spec.act_dim;
  d.action_scale = (static_cast<double>(spec.act_high[0]) - spec.act_low[0]) / 2.0;
  d.action_bias = (static_cast<double>(spec.act_high[0]) + spec.act_low[0]) / 2.0;
  return d;
}

// ---- networks -------------------------------------------------------------------------------

SacActorImpl::SacActorImpl(int obs_dim, int act_dim, int hidden, double log_std_min, double log_std_max)
    : log_std_min_(log_std_min), log_std_max_(log_std_max), fused_(std::make_shared<nn::FusedMlp>()) {
  trunk_ = register_module("trunk", nn::Mlp(nn::MlpSpec::uniform(obs_dim, hidden, hidden, 1, nn::Activation::relu,
                                                                 nn::Activation::relu)));
  mean_ = register_module("mean", torch::nn::Linear(hidden, act_dim));
  log_std_ = register_module("log_std", torch::nn::Linear(hidden, act_dim));
}

SacActorImpl::Output SacActorImpl::forward(const at::Tensor& obs) {
  if (obs.dim() == 2 && nn::runs_fused(obs)) {
    const auto& trunk = trunk_->layers();
    const std::vector<nn::DenseLayer> layers{
        {trunk[0]->weight, trunk[0]->bias, nn::Activation::relu},
        {trunk[1]->weight, trunk[1]->bias, nn::Activation::relu},
        {torch::cat({mean_->weight, log_std_->weight}), torch::cat({mean_->bias, log_std_->bias}), nn::Activation::none}};
    const auto out = fused_->forward(layers, obs);  // [B, 2A]
    const std::int64_t A = mean_->weight.size(0);
    return {out.narrow(1, 0, A), torch::clamp(out.narrow(1, A, A), log_std_min_, log_std_max_)};
  }
  const auto h = trunk_->forward(obs);
  return {mean_->forward(h), torch::clamp(log_std_->forward(h), log_std_min_, log_std_max_)};
}

TwinQImpl::TwinQImpl(int obs_dim, int act_dim, int hidden)
    : fused_{std::make_shared<nn::FusedMlp>(), std::make_shared<nn::FusedMlp>()} {
  const std::vector<std::int64_t> widths{obs_dim + act_dim, hidden, hidden, 1};
  for (std::size_t l = 0; l + 1 < widths.size(); ++l) {
    weights_.push_back(register_parameter("weight" + std::to_string(l), torch::empty({2, widths[l], widths[l + 1]})));
    biases_.push_back(register_parameter("bias" + std::to_string(l), torch::zeros({2, 1, widths[l + 1]})));
  }
}

void TwinQImpl::reset_parameters(at::Generator& gen) {
  torch::NoGradGuard no_grad;
  for (std::size_t l = 0; l < weights_.size(); ++l) {
    const double fan_in = static_cast<double>(weights_[l].size(1)), fan_out = static_cast<double>(weights_[l].size(2));
    const double bound = std::sqrt(6.0 / (fan_in + fan_out));
    weights_[l].uniform_(-bound, bound, gen);
    biases_[l].zero_();
  }
}

// Inference only (InferenceMode: the planner's terminal values). SAC's targets, computed without
// gradients during training, keep LibTorch's layers, so that training follows the same float
// rounding, and hence the same trajectory, as before the critic was fused.
bool TwinQImpl::use_fused(const at::Tensor& obs) const {
  return obs.dim() == 2 && c10::InferenceMode::is_enabled() && nn::runs_fused(obs);
}

at::Tensor TwinQImpl::fused_q(int k, const at::Tensor& x) {
  std::vector<nn::DenseLayer> layers;
  const std::size_t last = weights_.size() - 1;
  for (std::size_t l = 0; l <= last; ++l)
    layers.push_back({weights_[l][k], biases_[l][k][0], l < last ? nn::Activation::relu : nn::Activation::none, true});
  return fused_[k]->forward(layers, x);  // [B, 1]
}

at::Tensor TwinQImpl::forward(const at::Tensor& obs, const at::Tensor& action) {
  const auto x = torch::cat({obs, action}, -1);  // [B, S + A]
  if (use_fused(obs)) return torch::stack({fused_q(0, x), fused_q(1, x)});
  auto h = x.unsqueeze(0).expand({2, x.size(0), x.size(1)});
  const std::size_t last = weights_.size() - 1;
  for (std::size_t l = 0; l <= last; ++l) {
    h = torch::baddbmm(biases_[l], h, weights_[l]);  // [2, B, out]
    if (l < last) h = nn::activate(h, nn::Activation::relu);
  }
  return h;
}

at::Tensor TwinQImpl::min_q(const at::Tensor& obs, const at::Tensor& action) {
  if (use_fused(obs)) {
    const auto x = torch::cat({obs, action}, -1);
    return torch::min(fused_q(0, x), fused_q(1, x));
  }
  const auto q = forward(obs, action);
  return torch::min(q[0], q[1]);
}

// ---- agent ----------------------------------------------------------------------------------

Sac::Sac(SacDims dims, const SacConfig& config, std::uint64_t init_seed) : dims_(dims), config_(config) {
  config_.validate("sac");
  require(dims_.obs_dim >= 1, "sac.obs_dim", dims_.obs_dim, "must be >= 1");
  require(dims_.act_dim >= 1, "sac.act_dim", dims_.act_dim, "must be >= 1");
  require(dims_.action_scale > 0.0, "sac.action_scale", dims_.action_scale, "must be > 0");
  actor_ = SacActor(dims_.obs_dim, dims_.act_dim, config_.hidden, config_.log_std_min, config_.log_std_max);
  critic_ = TwinQ(dims_.obs_dim, dims_.act_dim, config_.hidden);
  target_ = TwinQ(dims_.obs_dim, dims_.act_dim, config_.hidden);
  auto gen = nn::make_generator(init_seed);
  nn::init_xavier(*actor_, gen);
  critic_->reset_parameters(gen);
  {
    // The target starts as an exact copy and is never trained by gradients.
    torch::NoGradGuard no_grad;
    const auto online = critic_->parameters(), target = target_->parameters();
    for (std::size_t i = 0; i < online.size(); ++i) {
      target[i].copy_(online[i]);
      target[i].requires_grad_(false);
    }
  }
  temperature_ = std::make_shared<torch::nn::Module>();
  log_alpha_ =
      temperature_->register_parameter("log_alpha", torch::full({1}, std::log(config_.alpha)), config_.auto_alpha);
  actor_params_ = actor_->parameters();
  critic_params_ = critic_->parameters();
  actor_optim_ = std::make_unique<torch::optim::Adam>(actor_params_, torch::optim::AdamOptions(config_.lr));
  critic_optim_ = std::make_unique<torch::optim::Adam>(critic_params_, torch::optim::AdamOptions(config_.lr));
  if (config_.auto_alpha)
    alpha_optim_ =
        std::make_unique<torch::optim::Adam>(std::vector<at::Tensor>{log_alpha_}, torch::optim::AdamOptions(config_.lr));
}

double Sac::alpha() const { return config_.auto_alpha ? log_alpha_.exp().item<double>() : config_.alpha; }

at::Tensor Sac::log_alpha() const { return log_alpha_.detach().clone(); }

namespace {
void require_generator(const c10::optional<at::Generator>& gen) {
  if (!gen.has_value())
    throw Error(ExitCode::failure, "SAC: a stochastic action needs an explicit seeded generator");
}
}  // namespace

nn::SquashedSample Sac::sample(const at::Tensor& obs, c10::optional<at::Generator> gen) {
  require_generator(gen);
  const auto out = actor_->forward(obs);
  return nn::squashed_gaussian_sample(out.mean, out.log_std, gen, dims_.action_scale, dims_.action_bias);
}

at::Tensor Sac::act(const at::Tensor& obs, ActMode mode, c10::optional<at::Generator> gen) {
  torch::NoGradGuard no_grad;
  if (mode == ActMode::stochastic) {
    require_generator(gen);
    const auto out = actor_->forward(obs);
    return nn::squashed_gaussian_action(out.mean, out.log_std, gen, dims_.action_scale, dims_.action_bias);
  }
  return torch::tanh(actor_->forward(obs).mean) * dims_.action_scale + dims_.action_bias;
}

at::Tensor Sac::q_min(const at::Tensor& obs, const at::Tensor& action) {
  torch::NoGradGuard no_grad;
  return critic_->min_q(obs, action);
}

namespace {

// One optimiser step on `loss` with respect to `params` alone: any other parameter the loss
// reaches (the critics, from the actor loss) gets no gradient, and nothing accumulates.
void descend(const at::Tensor& loss, const std::vector<at::Tensor>& params, torch::optim::Optimizer& optimizer) {
  const auto grads = torch::autograd::grad({loss}, params);
  for (std::size_t i = 0; i < params.size(); ++i) params[i].mutable_grad() = grads[i];
  optimizer.step();
}

double checked(double value, const char* what) {
  if (!std::isfinite(value))
    throw Error(ExitCode::failure, std::string("SAC update: the ") + what + " is " + std::to_string(value) +
                                       " (diverged; try a lower sac.lr or check the rewards and observations)");
  return value;
}

}  // namespace

SacLosses Sac::update(const ReplayBatch& batch, at::Generator& gen) {
  SacLosses out;
  const double alpha = this->alpha();
  out.alpha = alpha;

  // Soft Bellman backup (Eqs. 2-3) with the clipped double-Q target:
  //   y = r + mask * gamma * (min_k Q'_k(s', a') - alpha log pi(a'|s')),  a' ~ pi(.|s'),
  // a constant for the critic step (no gradient).
  at::Tensor y;  // [B, 1]
  {
    torch::NoGradGuard no_grad;
    const auto next = sample(batch.next_obs, gen);
    const auto soft_value = target_->min_q(batch.next_obs, next.action) - alpha * next.log_prob;
    y = batch.reward + batch.mask * config_.gamma * soft_value;
  }

  // Soft Q loss J_Q (Eq. 5), one term per network: MSE(Q1(s, a), y) + MSE(Q2(s, a), y).
  const auto q = critic_->forward(batch.obs, batch.action);  // [2, B, 1]
  const auto q_losses = (q - y).square().mean({1, 2});      // [2]
  const auto critic_loss = q_losses.sum();
  {
    const auto per_net = q_losses.detach().to(torch::kDouble);
    out.q1_loss = per_net[0].item<double>();
    out.q2_loss = per_net[1].item<double>();
    out.critic_loss = checked(out.q1_loss + out.q2_loss, "critic loss");
  }
  descend(critic_loss, critic_params_, *critic_optim_);

  // Policy loss J_pi (Eq. 9) with the reparameterised a~ = f(eps; s) (Eq. 8) and the tanh
  // change of variables (Appendix C, Eq. 21, inside nn::squashed_gaussian_sample), against the
  // just-updated critics: mean(alpha log pi(a~|s) - min_k Q_k(s, a~)).
  const auto pi = sample(batch.obs, gen);
  const auto q_pi = critic_->min_q(batch.obs, pi.action);  // [B, 1]
  const auto actor_loss = (alpha * pi.log_prob - q_pi).mean();
  out.actor_loss = checked(actor_loss.item<double>(), "actor loss");
  out.entropy = -pi.log_prob.detach().mean().item<double>();
  out.q_mean = q_pi.detach().mean().item<double>();
  descend(actor_loss, actor_params_, *actor_optim_);

  // Temperature loss J(alpha) (Eq. 18) on log alpha: -mean(log_alpha (log pi(a~|s) + H_target)).
  if (config_.auto_alpha) {
    const auto alpha_loss = -(log_alpha_ * (pi.log_prob.detach() + target_entropy())).mean();
    out.alpha_loss = checked(alpha_loss.item<double>(), "temperature loss");
    descend(alpha_loss, {log_alpha_}, *alpha_optim_);
  }

  soft_update();
  return out;
}

void Sac::soft_update() {
  torch::NoGradGuard no_grad;
  const auto online = critic_->parameters(), target = target_->parameters();
  const double tau = config_.tau;
  for (std::size_t i = 0; i < online.size(); ++i) target[i].mul_(1.0 - tau).add_(online[i] * tau);
}

void Sac::add_to(nn::Checkpoint& checkpoint, const std::string& prefix) {
  checkpoint.add(prefix + ".actor", *actor_);
  checkpoint.add(prefix + ".critic", *critic_);
  checkpoint.add(prefix + ".target_critic", *target_);
  checkpoint.add(prefix + ".temperature", *temperature_);
  checkpoint.add(prefix + ".actor_optimizer", *actor_optim_);
  checkpoint.add(prefix + ".critic_optimizer", *critic_optim_);
  if (alpha_optim_) checkpoint.add(prefix + ".alpha_optimizer", *alpha_optim_);
}

void Sac::save(const std::filesystem::path& path) {
  nn::Checkpoint checkpoint;
  add_to(checkpoint, "sac");
  checkpoint.save(path);
}

void Sac::load(const std::filesystem::path& path) {
  // LibTorch restores a parameter of another shape without complaint, so the bytes go into a
  // scratch agent of this agent's sizes first; only a checkpoint that fits reaches this one.
  const std::string bytes = read_file(path);
  Sac probe(dims_, config_, 0);
  probe.load_bytes(bytes, path.string());
  const auto fits = [](const std::vector<at::Tensor>& got, const std::vector<at::Tensor>& want) {
    if (got.size() != want.size()) return false;
    for (std::size_t i = 0; i < got.size(); ++i)
      if (got[i].sizes() != want[i].sizes()) return false;
    return true;
  };
  if (!fits(probe.actor_->parameters(), actor_->parameters()) ||
      !fits(probe.critic_->parameters(), critic_->parameters()) ||
      !fits(probe.target_->parameters(), target_->parameters()) || probe.log_alpha_.sizes() != log_alpha_.sizes())
    throw BadInput("checkpoint '" + path.string() + "' holds a SAC agent of other sizes than obs " +
                   std::to_string(dims_.obs_dim) + ", action " + std::to_string(dims_.act_dim) + ", hidden " +
                   std::to_string(config_.hidden));
  load_bytes(bytes, path.string());
}

void Sac::load_bytes(const std::string& bytes, const std::string& source) {
  nn::Checkpoint checkpoint;
  add_to(checkpoint, "sac");
  checkpoint.from_bytes(bytes, source);
}

}  // namespace ndrl::agents
