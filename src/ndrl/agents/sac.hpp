// Soft Actor-Critic with a fixed or automatically tuned temperature (Haarnoja et al., "Soft
// Actor-Critic Algorithms and Applications", arXiv:1812.05905), as the paper's code runs it:
// envs-and-cartpole.md §7.2 (CartPole) and mujoco-pipeline.md §6 (MuJoCo). One implementation,
// two presets.
//
// Networks (Xavier-uniform weights with gain 1, zero biases):
//   actor  S -> hidden -> hidden (ReLU), heads mean and log_std (log_std clamped), a
//          tanh-squashed Gaussian scaled to the action bounds;
//   critic twin Q networks [s; a] -> hidden -> hidden (ReLU) -> 1, run as one batched module,
//          plus a target copy hard-copied at construction and soft-updated after every update.
#pragma once

#include <ATen/core/Generator.h>
#include <ATen/core/Tensor.h>
#include <torch/nn/module.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/pimpl.h>
#include <torch/optim/adam.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "ndrl/agents/replay_buffer.hpp"
#include "ndrl/nn/mlp.hpp"
#include "ndrl/nn/squashed_gaussian.hpp"

namespace ndrl::envs {
struct EnvSpec;
enum class Family;
}
namespace ndrl::nn {
class Checkpoint;
}

namespace ndrl::agents {

struct SacConfig {
  int hidden = 200;               // width of both hidden layers of actor and critics
  double lr = 1e-3;               // Adam, actor, critics (and log_alpha when tuned)
  int batch = 32;
  double gamma = 0.99;
  double tau = 0.005;             // target smoothing, after every update
  double alpha = 0.3;             // temperature; the initial value when auto_alpha
  bool auto_alpha = false;        // tune alpha towards the target entropy -A (arXiv:1812.05905 §5)
  std::int64_t buffer_capacity = 300000;
  double log_std_min = -20.0;
  double log_std_max = 2.0;

  // envs-and-cartpole.md §7.2: hidden 200, lr 1e-3, batch 32, alpha 0.3, buffer 300k.
  static SacConfig cartpole();
  // mujoco-pipeline.md §6: hidden 256 (the code; the paper's table says 200, §11 item 1),
  // lr 3e-4, batch 128, buffer 1e6, alpha 0.2 (swimmer) or 0.25 (hopper, walker2d). `family` is
  // the env family ("swimmer", "hopper", "walker2d"); the POMDP variants share it.
  static SacConfig mujoco(envs::Family family);

  template <class V>
  void fields(V& v) {
    v("hidden", hidden);
    v("lr", lr);
    v("batch", batch);
    v("gamma", gamma);
    v("tau", tau);
    v("alpha", alpha);
    v("auto_alpha", auto_alpha);
    v("buffer_capacity", buffer_capacity);
    v("log_std_min", log_std_min);
    v("log_std_max", log_std_max);
  }
  void validate(const std::string& prefix) const;
};

// Observation and action sizes, and the affine map from tanh's (-1, 1) to the action box:
// a = tanh(u) * action_scale + action_bias.
struct SacDims {
  int obs_dim = 0;
  int act_dim = 0;
  double action_scale = 1.0;
  double action_bias = 0.0;
  // scale = (high - low) / 2 and bias = (high + low) / 2; every action dim must share the bounds.
  static SacDims from_env(const envs::EnvSpec& spec);
};

// pi(a|s): the Gaussian over the pre-squash u.
class SacActorImpl : public torch::nn::Module {
 public:
  SacActorImpl(int obs_dim, int act_dim, int hidden, double log_std_min, double log_std_max);
  struct Output {
    at::Tensor mean;     // [B, A]
    at::Tensor log_std;  // [B, A], clamped to [log_std_min, log_std_max]
  };
  Output forward(const at::Tensor& obs);

  nn::Mlp& trunk() { return trunk_; }
  torch::nn::Linear& mean_head() { return mean_; }
  torch::nn::Linear& log_std_head() { return log_std_; }

 private:
  double log_std_min_, log_std_max_;
  nn::Mlp trunk_{nullptr};  // S -> hidden -> hidden, ReLU after both
  torch::nn::Linear mean_{nullptr}, log_std_{nullptr};
  // Without gradients: the trunk and both heads (as one [hidden -> 2A] layer) fused.
  std::shared_ptr<nn::FusedMlp> fused_;
};
TORCH_MODULE(SacActor);

// Q1 and Q2 as one module: the two networks' weights are stacked ([2, in, out]) and every layer
// is one batched product (bench/sac_bench.cpp compares it with two separate MLPs).
class TwinQImpl : public torch::nn::Module {
 public:
  TwinQImpl(int obs_dim, int act_dim, int hidden);
  // Q_k(s, a) for k = 0, 1: [2, B, 1].
  at::Tensor forward(const at::Tensor& obs, const at::Tensor& action);
  // min(Q1, Q2)(s, a): [B, 1].
  at::Tensor min_q(const at::Tensor& obs, const at::Tensor& action);
  // Xavier-uniform per network (fan_in = in, fan_out = out of each layer), zero biases.
  void reset_parameters(at::Generator& gen);

  // Layer l of network k is h @ weights()[l][k] + biases()[l][k]; weights [2, in, out],
  // biases [2, 1, out].
  const std::vector<at::Tensor>& weights() const { return weights_; }
  const std::vector<at::Tensor>& biases() const { return biases_; }

 private:
  // In InferenceMode, for 2-D inputs (the planner's terminal values): each network's three
  // layers fused, [in, out] weights as they are stored.
  at::Tensor fused_q(int k, const at::Tensor& x);
  bool use_fused(const at::Tensor& obs) const;
  std::vector<at::Tensor> weights_, biases_;
  std::shared_ptr<nn::FusedMlp> fused_[2];
};
TORCH_MODULE(TwinQ);

enum class ActMode { deterministic, stochastic };

// What one update measured (before its optimiser steps).
struct SacLosses {
  double q1_loss = 0, q2_loss = 0;  // MSE(Q_k(s, a), y)
  double critic_loss = 0;           // q1_loss + q2_loss
  double actor_loss = 0;            // mean(alpha log pi(a~|s) - min Q(s, a~)), just-updated critics
  double alpha_loss = 0;            // 0 unless auto_alpha
  double alpha = 0;                 // the temperature this update used
  double entropy = 0;               // -mean log pi(a~|s)
  double q_mean = 0;                // mean of min(Q1, Q2)(s, a~)
};

class Sac {
 public:
  // Weights are drawn from a generator seeded with `init_seed`.
  Sac(SacDims dims, const SacConfig& config, std::uint64_t init_seed);
  Sac(const Sac&) = delete;
  Sac& operator=(const Sac&) = delete;

  const SacConfig& config() const { return config_; }
  const SacDims& dims() const { return dims_; }
  double alpha() const;

  // Actions for obs [B, S], without gradients: tanh(mean) * scale + bias (deterministic; no
  // draws) or a squashed sample (stochastic; draws [B, A] normals from `gen`).
  at::Tensor act(const at::Tensor& obs, ActMode mode, c10::optional<at::Generator> gen = c10::nullopt);
  // A reparameterised sample with its log-probability, recording gradients when enabled.
  nn::SquashedSample sample(const at::Tensor& obs, c10::optional<at::Generator> gen);
  // min(Q1, Q2)(s, a) of the ONLINE critic, without gradients: [B, 1] (the MPC terminal value).
  at::Tensor q_min(const at::Tensor& obs, const at::Tensor& action);

  // One SAC update on `batch`: critic step, actor step (with the just-updated critics),
  // temperature step (auto_alpha), then the soft target update. Draws the a' ~ pi(s') normals
  // and then the a~ ~ pi(s) normals from `gen`. A non-finite loss is an Error naming it.
  SacLosses update(const ReplayBatch& batch, at::Generator& gen);
  // theta' <- (1 - tau) theta' + tau theta, for every parameter of the target critic.
  void soft_update();

  // Actor, critic, target critic, their optimisers and log_alpha (with its optimiser when
  // auto_alpha), under `prefix`.name.
  void add_to(nn::Checkpoint& checkpoint, const std::string& prefix);
  void save(const std::filesystem::path& path);
  // A missing, truncated or mismatched (other sizes) file is BadInput and leaves this agent
  // unchanged.
  void load(const std::filesystem::path& path);

  SacActor& actor() { return actor_; }
  TwinQ& critic() { return critic_; }
  TwinQ& target_critic() { return target_; }
  torch::optim::Adam& actor_optimizer() { return *actor_optim_; }
  torch::optim::Adam& critic_optimizer() { return *critic_optim_; }
  at::Tensor log_alpha() const;
  double target_entropy() const { return -static_cast<double>(dims_.act_dim); }

 private:
  void load_bytes(const std::string& bytes, const std::string& source);

  SacDims dims_;
  SacConfig config_;
  SacActor actor_{nullptr};
  TwinQ critic_{nullptr}, target_{nullptr};
  // log_alpha lives in a module so that a checkpoint restores it in place, where its
  // optimiser still points.
  std::shared_ptr<torch::nn::Module> temperature_;
  at::Tensor log_alpha_;
  std::vector<at::Tensor> actor_params_, critic_params_;
  std::unique_ptr<torch::optim::Adam> actor_optim_, critic_optim_, alpha_optim_;
};

}  // namespace ndrl::agents
