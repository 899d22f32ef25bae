// Policy adaptation through an inverse-dynamics model (the paper's Section 3.3;
// envs-and-cartpole.md §9.3-9.6). In the target env the source policy and the source model say
// where the source system would go next, s_hat = T_src(s, pi_src(s)); the inverse model I learns
// the target action that takes the target model there:
//   loss = w * mean || T_tar(s, I(n1(s), n2(s_hat))) - s_hat ||^2        (raw state units)
// The deployed policy is pi_tar(s) = I(n1(s), n2(T_src(s, pi_src(s)))).
#pragma once

#include <ATen/core/Generator.h>
#include <ATen/core/Tensor.h>
#include <torch/nn/module.h>
#include <torch/optim/adam.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "ndrl/agents/batch_evaluation.hpp"
#include "ndrl/core/rng.hpp"
#include "ndrl/nn/mlp.hpp"
#include "ndrl/nn/normalizer.hpp"

namespace ndrl {
class MetricsLog;
}
namespace ndrl::envs {
class Env;
}

namespace ndrl::agents {

struct InverseDynamicsConfig {
  int width = 256;
  int n_hidden = 2;
  double lr = 1e-3;
  double loss_weight = 500.0;  // the code's factor on the MSE (D6)
  int batch = 256;
  int buffer_capacity = 20000;
  int env_steps = 10000;        // target env steps of interleaved collection and training
  bool delta_action = false;    // output a_src + 2 tanh(.) instead of the action itself
  // Off in the code: with probability noise_prob add N(0, sc^2) to the collected action, sc
  // decaying linearly from noise_start to noise_end over the env steps.
  bool exploration_noise = false;
  double noise_prob = 0.2;
  double noise_start = 0.2;
  double noise_end = 0.05;

  template <class V>
  void fields(V& v) {
    v("width", width);
    v("n_hidden", n_hidden);
    v("lr", lr);
    v("loss_weight", loss_weight);
    v("batch", batch);
    v("buffer_capacity", buffer_capacity);
    v("env_steps", env_steps);
    v("delta_action", delta_action);
    v("exploration_noise", exploration_noise);
    v("noise_prob", noise_prob);
    v("noise_start", noise_start);
    v("noise_end", noise_end);
  }
  void validate(const std::string& prefix) const;
};

// Raw (obs [B, S], action [B, A]) -> raw next obs [B, S]. Target models must be differentiable
// in the action; source models run without gradients.
using TransitionFn = std::function<at::Tensor(const at::Tensor& obs, const at::Tensor& action)>;

class InverseDynamicsImpl : public torch::nn::Module {
 public:
  // I: [n1(s); n2(s_hat)] (2 S) -> width x n_hidden (LeakyReLU 0.2) -> A, tanh output; weights
  // drawn from a generator seeded with `init_seed` (PyTorch's default init).
  InverseDynamicsImpl(int obs_dim, int act_dim, const InverseDynamicsConfig& config, std::uint64_t init_seed);

  // The action for raw target states s [B, S] and desired next states s_hat [B, S]; `a_src`
  // [B, A] is used only in delta mode. `normalise` false feeds the raw inputs (the first step,
  // when the running std is still 0).
  at::Tensor forward(const at::Tensor& s, const at::Tensor& s_hat, const at::Tensor& a_src, bool normalise = true);

  // Pushes one raw pair into the running statistics n1, n2 (Welford, population std).
  void observe(const at::Tensor& s, const at::Tensor& s_hat);
  std::int64_t observed() const { return n1_.count(); }
  nn::Mlp& net() { return net_; }
  const InverseDynamicsConfig& config() const { return config_; }

 private:
  void refresh_stats();
  InverseDynamicsConfig config_;
  int obs_dim_, act_dim_;
  nn::Mlp net_{nullptr};
  nn::RunningNormalizer n1_, n2_;
  // The statistics as module buffers, so a checkpoint carries their final (frozen) values.
  at::Tensor n1_mean_, n1_std_, n2_mean_, n2_std_;
};
TORCH_MODULE(InverseDynamics);

struct InverseTrainReport {
  int env_steps = 0;
  int updates = 0;
  int episodes = 0;        // target episodes begun
  double last_loss = 0.0;  // of the last update
  double saturated_action_fraction = 0.0;  // of all collected actions, at +-1 (after clipping)
};

// The interleaved loop of envs-and-cartpole.md §9.4: env_steps steps in `target_env` under the
// current inverse model's actions (clipped to [-1, 1]), storing (s, s_hat); once the buffer
// holds more than `batch` pairs, one Adam step per env step on `batch` pairs drawn uniformly
// without replacement, normalised with the current statistics. `rng` seeds the batch draws and
// the optional exploration noise. Logs loss every 100 updates and at the end under `phase`.
InverseTrainReport train_inverse_dynamics(InverseDynamics& inverse, torch::optim::Adam& optimizer,
                                          envs::Env& target_env, const BatchPolicy& source_policy,
                                          const TransitionFn& source_model, const TransitionFn& target_model,
                                          Rng& rng, MetricsLog* metrics = nullptr,
                                          const std::string& phase = "inverse");

// pi_tar(s) = I(n1(s), n2(T_src(s, pi_src(s)))) with the frozen statistics.
BatchPolicy adapted_policy(InverseDynamics inverse, BatchPolicy source_policy, TransitionFn source_model);

}  // namespace ndrl::agents
