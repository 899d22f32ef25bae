#include "ndrl/agents/inverse_dynamics.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "ndrl/core/config.hpp"
#include "ndrl/core/metrics.hpp"
#include "ndrl/core/progress.hpp"
#include "ndrl/envs/env.hpp"
#include "ndrl/nn/init.hpp"

namespace ndrl::agents {

void InverseDynamicsConfig::validate(const std::string& prefix) const {
  require(width >= 1, join_field(prefix, "width"), width, "must be >= 1");
  require(n_hidden >= 1, join_field(prefix, "n_hidden"), n_hidden, "must be >= 1");
  require(lr > 0, join_field(prefix, "lr"), lr, "must be > 0");
  require(loss_weight > 0, join_field(prefix, "loss_weight"), loss_weight, "must be > 0");
  require(batch >= 1, join_field(prefix, "batch"), batch, "must be >= 1");
  require(buffer_capacity >= batch, join_field(prefix, "buffer_capacity"), buffer_capacity, "must be >= batch");
  require(env_steps >= 1, join_field(prefix, "env_steps"), env_steps, "must be >= 1");
  require(noise_prob >= 0 && noise_prob <= 1, join_field(prefix, "noise_prob"), noise_prob, "must be in [0, 1]");
  require(noise_start >= 0, join_field(prefix, "noise_start"), noise_start, "must be >= 0");
  require(noise_end >= 0, join_field(prefix, "noise_end"), noise_end, "must be >= 0");
}

InverseDynamicsImpl::InverseDynamicsImpl(int obs_dim, int act_dim, const InverseDynamicsConfig& config,
                                         std::uint64_t init_seed)
    : config_(config), obs_dim_(obs_dim), act_dim_(act_dim), n1_(obs_dim), n2_(obs_dim) {
  config_.validate("inverse");
  net_ = register_module("net", nn::Mlp(nn::MlpSpec::uniform(2 * obs_dim, act_dim, config.width, config.n_hidden,
                                                             nn::Activation::leaky_relu, nn::Activation::tanh)));
  auto gen = nn::make_generator(init_seed);
  nn::init_default(*net_, gen);
  n1_mean_ = register_buffer("n1_mean", torch::zeros({obs_dim}));
  n1_std_ = register_buffer("n1_std", torch::ones({obs_dim}));
  n2_mean_ = register_buffer("n2_mean", torch::zeros({obs_dim}));
  n2_std_ = register_buffer("n2_std", torch::ones({obs_dim}));
}

void InverseDynamicsImpl::observe(const at::Tensor& s, const at::Tensor& s_hat) {
  const auto a = s.reshape({-1, obs_dim_}).to(torch::kFloat).contiguous();
  const auto b = s_hat.reshape({-1, obs_dim_}).to(torch::kFloat).contiguous();
  for (std::int64_t i = 0; i < a.size(0); ++i) {
    n1_.push(a.data_ptr<float>() + i * obs_dim_);
    n2_.push(b.data_ptr<float>() + i * obs_dim_);
  }
  refresh_stats();
}

void InverseDynamicsImpl::refresh_stats() {
  torch::NoGradGuard no_grad;
  n1_mean_.copy_(n1_.mean());
  n1_std_.copy_(n1_.std());
  n2_mean_.copy_(n2_.mean());
  n2_std_.copy_(n2_.std());
}

at::Tensor InverseDynamicsImpl::forward(const at::Tensor& s, const at::Tensor& s_hat, const at::Tensor& a_src,
                                        bool normalise) {
  const auto x = normalise ? torch::cat({(s - n1_mean_) / n1_std_, (s_hat - n2_mean_) / n2_std_}, -1)
                           : torch::cat({s, s_hat}, -1);  // [B, 2 S]
  auto out = net_->forward(x);                             // [B, A], tanh
  if (config_.delta_action) out = a_src + 2.0 * out;
  return out;
}

InverseTrainReport train_inverse_dynamics(InverseDynamics& inverse, torch::optim::Adam& optimizer,
                                          envs::Env& target_env, const BatchPolicy& source_policy,
                                          const TransitionFn& source_model, const TransitionFn& target_model,
                                          Rng& rng, MetricsLog* metrics, const std::string& phase) {
  const InverseDynamicsConfig& c = inverse->config();
  const auto& spec = target_env.spec();
  const int S = spec.obs_dim, A = spec.act_dim;
  auto batch_gen = nn::make_generator(rng.split("batches").next_u64());
  Rng noise = rng.split("noise");
  // The pairs (s_t, s_hat_{t+1}) (and a_src for delta mode): [capacity, S], [capacity, A].
  auto states = torch::empty({c.buffer_capacity, S}), targets = torch::empty({c.buffer_capacity, S});
  auto source_actions = torch::empty({c.buffer_capacity, A});
  std::int64_t size = 0, next = 0;

  InverseTrainReport report;
  int saturated = 0, steps_since_log = 0;  // collected actions at the bound since the last log
  std::int64_t saturated_total = 0;
  envs::Obs obs = target_env.reset();
  report.episodes = 1;
  progress::Phase bar(phase, c.env_steps, "steps");
  for (int step = 1; step <= c.env_steps; ++step) {
    const auto s = torch::from_blob(obs.data(), {1, S}, torch::kFloat).clone();  // [1, S]
    at::Tensor a_src, s_hat, a_tar;
    {
      torch::NoGradGuard no_grad;
      a_src = source_policy(s);
      s_hat = source_model(s, a_src);
      inverse->observe(s, s_hat);  // the statistics are updated before use
      a_tar = inverse->forward(s, s_hat, a_src, /*normalise=*/step > 1).clamp(-1.0, 1.0).contiguous();
    }
    envs::Action action(a_tar.data_ptr<float>(), a_tar.data_ptr<float>() + A);
    if (c.exploration_noise && noise.uniform() < c.noise_prob) {
      const double progress = c.env_steps > 1 ? static_cast<double>(step - 1) / (c.env_steps - 1) : 0.0;
      const double scale = c.noise_start + (c.noise_end - c.noise_start) * progress;
      for (auto& a : action) a = static_cast<float>(std::clamp(a + scale * noise.normal(), -1.0, 1.0));
    }
    for (float a : action) {
      const int at_bound = std::abs(a) >= 0.999f ? 1 : 0;
      saturated += at_bound;
      saturated_total += at_bound;
    }
    steps_since_log += A;
    const auto r = target_env.step(action);
    states[next].copy_(s[0]);
    targets[next].copy_(s_hat[0]);
    source_actions[next].copy_(a_src[0]);
    next = (next + 1) % c.buffer_capacity;
    size = std::min<std::int64_t>(size + 1, c.buffer_capacity);
    ++report.env_steps;
    bar.update(static_cast<double>(report.env_steps));

    if (size > c.batch) {
      const auto rows = torch::randperm(size, batch_gen, torch::kLong).slice(0, 0, c.batch);
      const auto s_b = states.index_select(0, rows), target_b = targets.index_select(0, rows);
      const auto action_b = inverse->forward(s_b, target_b, source_actions.index_select(0, rows));
      const auto loss = c.loss_weight * torch::mse_loss(target_model(s_b, action_b), target_b);
      optimizer.zero_grad();
      loss.backward();
      optimizer.step();
      ++report.updates;
      report.last_loss = loss.item<double>();
      if (metrics && (report.updates % 100 == 0 || step == c.env_steps)) {
        metrics->add(report.updates, phase, "loss", report.last_loss);
        // A stuck inverse model shows here: its actions pinned at +-1 (tanh saturated).
        metrics->add(report.updates, phase, "saturated_action_fraction",
                     static_cast<double>(saturated) / std::max(1, steps_since_log));
        saturated = steps_since_log = 0;
      }
    }
    obs = r.obs;
    if (r.terminated || r.truncated) {
      obs = target_env.reset();
      ++report.episodes;
    }
  }
  report.saturated_action_fraction = static_cast<double>(saturated_total) / (static_cast<double>(c.env_steps) * A);
  return report;
}

BatchPolicy adapted_policy(InverseDynamics inverse, BatchPolicy source_policy, TransitionFn source_model) {
  return [inverse, source_policy = std::move(source_policy), source_model = std::move(source_model)](
             const at::Tensor& s) mutable {
    torch::NoGradGuard no_grad;
    const auto a_src = source_policy(s);
    return inverse->forward(s, source_model(s, a_src), a_src);
  };
}

}  // namespace ndrl::agents
