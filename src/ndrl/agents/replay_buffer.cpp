#include "ndrl/agents/replay_buffer.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <unordered_set>

#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/nn/checkpoint.hpp"

namespace ndrl::agents {

ReplayBuffer::ReplayBuffer(std::int64_t capacity, int obs_dim, int act_dim)
    : capacity_(capacity), obs_dim_(obs_dim), act_dim_(act_dim) {
  require(capacity >= 1, "sac.buffer_capacity", capacity, "must be >= 1");
  require(obs_dim >= 1, "replay.obs_dim", obs_dim, "must be >= 1");
  require(act_dim >= 1, "replay.act_dim", act_dim, "must be >= 1");
  // torch::empty only reserves: pages are touched as rows are written.
  obs_ = torch::empty({capacity, obs_dim});
  action_ = torch::empty({capacity, act_dim});
  reward_ = torch::empty({capacity, 1});
  next_obs_ = torch::empty({capacity, obs_dim});
  mask_ = torch::empty({capacity, 1});
}

void ReplayBuffer::push(const std::vector<float>& obs, const std::vector<float>& action, double reward,
                        const std::vector<float>& next_obs, bool terminated) {
  if (static_cast<int>(obs.size()) != obs_dim_ || static_cast<int>(next_obs.size()) != obs_dim_ ||
      static_cast<int>(action.size()) != act_dim_)
    throw Error(ExitCode::failure, "replay buffer: a transition of dims (" + std::to_string(obs.size()) + ", " +
                                       std::to_string(action.size()) + ", " + std::to_string(next_obs.size()) +
                                       ") does not fit rows of (obs " + std::to_string(obs_dim_) + ", action " +
                                       std::to_string(act_dim_) + ")");
  const std::int64_t row = next_;
  std::copy(obs.begin(), obs.end(), obs_.data_ptr<float>() + row * obs_dim_);
  std::copy(action.begin(), action.end(), action_.data_ptr<float>() + row * act_dim_);
  reward_.data_ptr<float>()[row] = static_cast<float>(reward);
  std::copy(next_obs.begin(), next_obs.end(), next_obs_.data_ptr<float>() + row * obs_dim_);
  mask_.data_ptr<float>()[row] = terminated ? 0.0f : 1.0f;
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
}

ReplayBatch ReplayBuffer::sample(std::int64_t batch, Rng& rng) const {
  if (batch < 1 || batch > size_)
    throw Error(ExitCode::failure, "replay buffer: cannot draw " + std::to_string(batch) +
                                       " distinct rows from " + std::to_string(size_));
  std::vector<std::int64_t> picked;
  picked.reserve(static_cast<std::size_t>(batch));
  std::unordered_set<std::int64_t> seen;
  seen.reserve(static_cast<std::size_t>(batch));
  while (static_cast<std::int64_t>(picked.size()) < batch) {
    const auto row = static_cast<std::int64_t>(rng.below(static_cast<std::uint64_t>(size_)));
    if (seen.insert(row).second) picked.push_back(row);
  }
  return rows(picked);
}

void ReplayBuffer::push_batch(const at::Tensor& obs, const at::Tensor& action, const at::Tensor& reward,
                              const at::Tensor& next_obs, const at::Tensor& terminated) {
  const std::int64_t n = obs.size(0);
  const auto r = reward.reshape({n, 1}).to(torch::kFloat);
  const auto m = 1.0 - terminated.reshape({n, 1}).to(torch::kFloat);
  for (std::int64_t begin = 0; begin < n;) {  // in runs that do not wrap around the ring
    const std::int64_t count = std::min(n - begin, capacity_ - next_);
    const auto src = [&](const at::Tensor& t) { return t.slice(0, begin, begin + count); };
    obs_.slice(0, next_, next_ + count).copy_(src(obs));
    action_.slice(0, next_, next_ + count).copy_(src(action));
    reward_.slice(0, next_, next_ + count).copy_(src(r));
    next_obs_.slice(0, next_, next_ + count).copy_(src(next_obs));
    mask_.slice(0, next_, next_ + count).copy_(src(m));
    next_ = (next_ + count) % capacity_;
    size_ = std::min(size_ + count, capacity_);
    begin += count;
  }
}

ReplayBatch ReplayBuffer::sample_with_replacement(std::int64_t batch, Rng& rng) const {
  if (batch < 1 || size_ < 1)
    throw Error(ExitCode::failure, "replay buffer: cannot draw " + std::to_string(batch) + " rows from " + std::to_string(size_));
  std::vector<std::int64_t> picked(static_cast<std::size_t>(batch));
  for (auto& p : picked) p = static_cast<std::int64_t>(rng.below(static_cast<std::uint64_t>(size_)));
  return rows(picked);
}

ReplayBuffer ReplayBuffer::resized(std::int64_t capacity) const {
  ReplayBuffer out(capacity, obs_dim_, act_dim_);
  const std::int64_t keep = std::min(size_, capacity);
  // Chronological order: the oldest filled row is at next_ once the ring has wrapped.
  const std::int64_t oldest = size_ < capacity_ ? 0 : next_;
  // Copied a block of rows at a time, so that the peak is the two buffers and one block, not a
  // third full copy: MBPO's model pool grows with the rollout horizon to tens of millions of rows.
  constexpr std::int64_t block = std::int64_t{1} << 16;
  const std::int64_t end = oldest + size_;
  for (std::int64_t begin = end - keep; begin < end; begin += block) {
    const auto order = torch::remainder(torch::arange(begin, std::min(begin + block, end), torch::kLong), capacity_);
    const auto pick = [&](const at::Tensor& t) { return t.index_select(0, order); };
    out.push_batch(pick(obs_), pick(action_), pick(reward_), pick(next_obs_), 1.0 - pick(mask_));
  }
  return out;
}

ReplayBatch ReplayBuffer::rows(const std::vector<std::int64_t>& positions) const {
  for (auto p : positions)
    if (p < 0 || p >= size_)
      throw Error(ExitCode::failure, "replay buffer: row " + std::to_string(p) + " is not filled (size " +
                                         std::to_string(size_) + ")");
  const auto index = torch::tensor(positions, torch::kLong);
  return {obs_.index_select(0, index), action_.index_select(0, index), reward_.index_select(0, index),
          next_obs_.index_select(0, index), mask_.index_select(0, index)};
}

void ReplayBuffer::State::add_to(nn::Checkpoint& checkpoint, const std::string& prefix) {
  checkpoint.add(prefix + ".obs", obs);
  checkpoint.add(prefix + ".action", action);
  checkpoint.add(prefix + ".reward", reward);
  checkpoint.add(prefix + ".next_obs", next_obs);
  checkpoint.add(prefix + ".mask", mask);
  checkpoint.add(prefix + ".meta", meta);
}

ReplayBuffer::State ReplayBuffer::state() const {
  // Each field is a tensor of its own over the first size_ rows of the buffer's memory (keeping
  // that memory alive), not a copy: a checkpoint writes exactly these rows, as a clone would, with
  // no second copy of a model pool of GBs beside the pool.
  const auto rows = [&](const at::Tensor& t) {
    return torch::from_blob(t.data_ptr(), {size_, t.size(1)}, [keep = t](void*) {}, t.options());
  };
  return {rows(obs_), rows(action_), rows(reward_), rows(next_obs_), rows(mask_),
          torch::tensor({capacity_, size_, next_}, torch::kLong)};
}

void ReplayBuffer::restore(const State& s) {
  const auto bad = [](const std::string& what) {
    throw BadInput("replay buffer checkpoint: " + what);
  };
  if (!s.meta.defined() || s.meta.numel() != 3 || s.meta.scalar_type() != torch::kLong) bad("no [capacity, size, next] record");
  const auto meta = s.meta.contiguous();
  const std::int64_t capacity = meta.data_ptr<std::int64_t>()[0], size = meta.data_ptr<std::int64_t>()[1],
                     next = meta.data_ptr<std::int64_t>()[2];
  if (capacity != capacity_)
    bad("capacity " + std::to_string(capacity) + " differs from this buffer's " + std::to_string(capacity_));
  if (size < 0 || size > capacity || next < 0 || next >= capacity || (size < capacity && next != size % capacity))
    bad("inconsistent size " + std::to_string(size) + " and next position " + std::to_string(next));
  const auto check = [&](const at::Tensor& t, std::int64_t cols, const char* name) {
    if (!t.defined() || t.dim() != 2 || t.size(0) != size || t.size(1) != cols || t.scalar_type() != torch::kFloat)
      bad(std::string(name) + " is not a float32 [" + std::to_string(size) + ", " + std::to_string(cols) + "] tensor");
  };
  check(s.obs, obs_dim_, "obs");
  check(s.action, act_dim_, "action");
  check(s.reward, 1, "reward");
  check(s.next_obs, obs_dim_, "next_obs");
  check(s.mask, 1, "mask");
  torch::NoGradGuard no_grad;
  obs_.slice(0, 0, size).copy_(s.obs);
  action_.slice(0, 0, size).copy_(s.action);
  reward_.slice(0, 0, size).copy_(s.reward);
  next_obs_.slice(0, 0, size).copy_(s.next_obs);
  mask_.slice(0, 0, size).copy_(s.mask);
  size_ = size;
  next_ = next;
}

void ReplayBuffer::save(const std::filesystem::path& path) const {
  State s = state();
  nn::Checkpoint checkpoint;
  s.add_to(checkpoint, "replay");
  checkpoint.save(path);
}

void ReplayBuffer::load(const std::filesystem::path& path) {
  State s;
  nn::Checkpoint checkpoint;
  s.add_to(checkpoint, "replay");
  checkpoint.load(path);
  restore(s);
}

}  // namespace ndrl::agents
