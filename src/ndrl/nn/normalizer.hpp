// Observation and action scaling.
#pragma once

#include <ATen/core/Tensor.h>

#include <cstdint>
#include <vector>

namespace ndrl::nn {

// Fixed affine standardisation, x_model = (x - mean) / std, for observations and actions.
// Models live in these coordinates; envs and users in raw ones.
struct Standardizer {
  at::Tensor obs_mean, obs_std;  // [S]
  at::Tensor act_mean, act_std;  // [A]

  static Standardizer identity(int obs_dim, int act_dim);
  // Per-column mean and std of rows [N, S + A] (states then actions), with the unbiased
  // (N - 1) or population (N) denominator. The CartPole protocol: unbiased, actions included.
  static Standardizer fit(const at::Tensor& rows, int obs_dim, bool unbiased);

  at::Tensor obs_to_model(const at::Tensor& obs) const;
  at::Tensor obs_from_model(const at::Tensor& obs) const;
  at::Tensor act_to_model(const at::Tensor& act) const;
};

// Running mean and population std per feature, by Welford's algorithm (mujoco-pipeline.md
// §2.1): the first sample sets the mean, std = sqrt(M2 / n) with no epsilon. Kept in double.
class RunningNormalizer {
 public:
  explicit RunningNormalizer(int dim = 0);
  void push(const float* x);
  void push(const std::vector<float>& x) { push(x.data()); }
  std::int64_t count() const { return n_; }
  int dim() const { return static_cast<int>(mean_.size()); }
  at::Tensor mean() const;  // [D] float32
  at::Tensor std() const;   // [D] float32; 0 while n <= 1
  // The current statistics as a fixed standardisation (actions left raw).
  Standardizer snapshot(int act_dim) const;

  // For checkpoints.
  const std::vector<double>& raw_mean() const { return mean_; }
  const std::vector<double>& raw_m2() const { return m2_; }
  void restore(std::int64_t n, std::vector<double> mean, std::vector<double> m2);

 private:
  std::int64_t n_ = 0;
  std::vector<double> mean_, m2_;
};

}  // namespace ndrl::nn
