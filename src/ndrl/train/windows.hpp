// Trajectory windows: the datasets of every ODE/SDE/latent model.
//   CartPole (envs-and-cartpole.md §3.2): one random-policy window per episode.
//   MuJoCo (mujoco-pipeline.md §2.3): each episode cut into blocks of T plus a tail window,
//   routed to train or validation per episode.
#pragma once

#include <ATen/core/Generator.h>
#include <ATen/core/Tensor.h>

#include <cstdint>
#include <vector>

#include "ndrl/core/rng.hpp"
#include "ndrl/envs/env.hpp"
#include "ndrl/nn/normalizer.hpp"

namespace ndrl::train {

// Windows as tensors: obs [N, T, S] raw, actions [N, T, A] (the last action of a window is a
// placeholder the models never use).
struct WindowSet {
  at::Tensor obs, actions;
  std::int64_t size() const { return obs.defined() ? obs.size(0) : 0; }
  int length() const { return obs.defined() ? static_cast<int>(obs.size(1)) : 0; }
  WindowSet index(const at::Tensor& rows) const;  // rows [B] int64
  WindowSet slice(std::int64_t begin, std::int64_t end) const;
  // obs mapped by f (e.g. normalisation), actions kept.
  WindowSet with_obs(at::Tensor obs) const { return {std::move(obs), actions}; }
};

// The CartPole protocol's statistics (envs-and-cartpole.md §3.3): per-column mean and unbiased
// std over every state and action of the windows.
nn::Standardizer window_standardizer(const WindowSet& w);
// The windows in model coordinates (observations and actions standardised).
WindowSet to_model(const WindowSet& w, const nn::Standardizer& s);

// One recorded episode: obs o_0..o_L (L + 1 entries), actions a_0..a_{L-1}.
struct Episode {
  std::vector<envs::Obs> obs;
  std::vector<envs::Action> actions;
  int length() const { return static_cast<int>(actions.size()); }
};

// The CartPole protocol: `n` windows of `length` states, each from its own uniform-random
// episode (episodes with fewer than `length` states are discarded; a start index is drawn
// from {0 .. n_states - length - 1} so the episode's last state is never in a window; a zero
// action is appended to every episode).
WindowSet collect_random_windows(envs::Env& env, int n, int length, Rng& rng);

// Transitions of one continuous uniform-random-policy sampler, reset on termination or
// truncation: obs, actions, rewards [N], next_obs.
struct Transitions {
  at::Tensor obs, actions, rewards, next_obs;
};
Transitions collect_random_transitions(envs::Env& env, int n, Rng& rng);

// The MuJoCo cutting of one episode: consecutive blocks of T (obs o_kT.., actions a_kT..), and,
// when L mod T != 0 and L >= T, a tail window o_{L-T}..o_{L-1}. `tail` gets the tail window.
std::vector<std::pair<std::vector<envs::Obs>, std::vector<envs::Action>>> cut_episode(const Episode& ep, int T,
                                                                                     bool* has_tail);

// A FIFO of windows with a fixed capacity, appended in place.
class WindowBuffer {
 public:
  WindowBuffer(int capacity, int length, int obs_dim, int act_dim);
  void push(const std::vector<envs::Obs>& obs, const std::vector<envs::Action>& actions);
  std::int64_t size() const { return size_; }
  int capacity() const { return capacity_; }
  // Every stored window, oldest first.
  WindowSet all() const;
  // `batch` windows drawn uniformly without replacement (min(batch, size)).
  WindowSet sample(int batch, at::Generator& gen) const;

 private:
  int capacity_, length_, obs_dim_, act_dim_;
  std::int64_t size_ = 0, next_ = 0;
  at::Tensor obs_, actions_;  // [capacity, T, S], [capacity, T, A]
};

// Routes an episode's windows (spec §2.3): all block windows of the episode go to validation
// with probability val_ratio (one draw per episode), else to train; the tail window goes to
// train when tail_to_train (the authors' code), else it follows the blocks.
void store_episode(const Episode& ep, int T, double val_ratio, bool tail_to_train, WindowBuffer& train,
                   WindowBuffer& val, Rng& rng);

}  // namespace ndrl::train
