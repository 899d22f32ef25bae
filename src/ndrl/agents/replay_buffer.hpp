// The SAC replay buffer D_p (envs-and-cartpole.md §7.2, mujoco-pipeline.md §2.2): a FIFO of
// fixed capacity holding (s, a, r, s', mask) in preallocated float32 tensors, sampled uniformly
// WITHOUT replacement inside one batch (Python's random.sample), with replacement across
// batches. mask = 0 only on a terminated step; truncation keeps mask = 1.
#pragma once

#include <ATen/core/Tensor.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "ndrl/core/rng.hpp"

namespace ndrl::nn {
class Checkpoint;
}

namespace ndrl::agents {

struct ReplayBatch {
  at::Tensor obs;       // [B, S]
  at::Tensor action;    // [B, A]
  at::Tensor reward;    // [B, 1]
  at::Tensor next_obs;  // [B, S]
  at::Tensor mask;      // [B, 1]: 1 - terminated
};

class ReplayBuffer {
 public:
  ReplayBuffer(std::int64_t capacity, int obs_dim, int act_dim);

  std::int64_t capacity() const { return capacity_; }
  std::int64_t size() const { return size_; }
  int obs_dim() const { return obs_dim_; }
  int act_dim() const { return act_dim_; }

  // Stores one transition; at capacity it overwrites the oldest. obs and next_obs have
  // obs_dim entries, action act_dim.
  void push(const std::vector<float>& obs, const std::vector<float>& action, double reward,
            const std::vector<float>& next_obs, bool terminated);

  // Stores N transitions at once: obs [N, S], action [N, A], reward [N] or [N, 1], next_obs
  // [N, S], terminated [N] (bool or 0/1), in row order (MBPO's model rollouts).
  void push_batch(const at::Tensor& obs, const at::Tensor& action, const at::Tensor& reward, const at::Tensor& next_obs,
                  const at::Tensor& terminated);
  // `batch` rows drawn uniformly with replacement (rng.below per row).
  ReplayBatch sample_with_replacement(std::int64_t batch, Rng& rng) const;
  // A buffer of another capacity holding the newest min(size, capacity) rows, oldest first.
  ReplayBuffer resized(std::int64_t capacity) const;

  // `batch` distinct rows, each batch drawn uniformly among all ordered selections without
  // replacement (batch draws of rng.below, redrawn on a repeat). Needs 1 <= batch <= size().
  ReplayBatch sample(std::int64_t batch, Rng& rng) const;
  // The rows at the given storage positions (0 = the first row ever stored, until it is
  // overwritten): for tests and for callers with their own sampling.
  ReplayBatch rows(const std::vector<std::int64_t>& positions) const;

  // The buffer's contents for a checkpoint: the filled rows in storage order plus
  // meta = [capacity, size, next write position], so a reloaded buffer samples exactly what the
  // original would have. state() shares the buffer's memory (no copy): its rows are the buffer's
  // until the next push or restore, so save it (or clone it) before the buffer changes.
  struct State {
    at::Tensor obs, action, reward, next_obs, mask;  // [size, ...]
    at::Tensor meta;                                 // [3] int64
    // Registers the tensors with a checkpoint under `prefix`.obs, ... (save or load).
    void add_to(nn::Checkpoint& checkpoint, const std::string& prefix);
  };
  State state() const;
  // Replaces the contents; a state of another capacity or dimension is BadInput.
  void restore(const State& state);
  void save(const std::filesystem::path& path) const;
  void load(const std::filesystem::path& path);

 private:
  std::int64_t capacity_;
  int obs_dim_, act_dim_;
  std::int64_t size_ = 0;
  std::int64_t next_ = 0;  // where the next push writes
  at::Tensor obs_, action_, reward_, next_obs_, mask_;  // [capacity, ...]
};

}  // namespace ndrl::agents
