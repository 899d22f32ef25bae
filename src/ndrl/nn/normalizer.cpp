#include "ndrl/nn/normalizer.hpp"

#include <torch/torch.h>

#include <cmath>

namespace ndrl::nn {

Standardizer Standardizer::identity(int obs_dim, int act_dim) {
  return {torch::zeros({obs_dim}), torch::ones({obs_dim}), torch::zeros({act_dim}), torch::ones({act_dim})};
}

Standardizer Standardizer::fit(const at::Tensor& rows, int obs_dim, bool unbiased) {
  const auto r = rows.to(torch::kDouble);
  const auto mean = r.mean(0);
  const auto std = r.std(0, unbiased);
  const auto cols = rows.size(1);
  return {mean.slice(0, 0, obs_dim).to(torch::kFloat), std.slice(0, 0, obs_dim).to(torch::kFloat),
          mean.slice(0, obs_dim, cols).to(torch::kFloat), std.slice(0, obs_dim, cols).to(torch::kFloat)};
}

at::Tensor Standardizer::obs_to_model(const at::Tensor& obs) const { return (obs - obs_mean) / obs_std; }
at::Tensor Standardizer::obs_from_model(const at::Tensor& obs) const { return obs * obs_std + obs_mean; }
at::Tensor Standardizer::act_to_model(const at::Tensor& act) const { return (act - act_mean) / act_std; }

RunningNormalizer::RunningNormalizer(int dim)
    : mean_(static_cast<std::size_t>(dim), 0.0), m2_(static_cast<std::size_t>(dim), 0.0) {}

void RunningNormalizer::push(const float* x) {
  ++n_;
  for (std::size_t i = 0; i < mean_.size(); ++i) {
    const double v = x[i];
    if (n_ == 1) {
      mean_[i] = v;
      m2_[i] = 0.0;
      continue;
    }
    const double old_mean = mean_[i];
    mean_[i] = old_mean + (v - old_mean) / static_cast<double>(n_);
    m2_[i] += (v - old_mean) * (v - mean_[i]);
  }
}

at::Tensor RunningNormalizer::mean() const {
  return torch::tensor(mean_, torch::kDouble).to(torch::kFloat);
}

at::Tensor RunningNormalizer::std() const {
  std::vector<double> s(mean_.size(), 0.0);
  if (n_ > 0)
    for (std::size_t i = 0; i < s.size(); ++i) s[i] = std::sqrt(m2_[i] / static_cast<double>(n_));
  return torch::tensor(s, torch::kDouble).to(torch::kFloat);
}

Standardizer RunningNormalizer::snapshot(int act_dim) const {
  return {mean(), std(), torch::zeros({act_dim}), torch::ones({act_dim})};
}

void RunningNormalizer::restore(std::int64_t n, std::vector<double> mean, std::vector<double> m2) {
  n_ = n;
  mean_ = std::move(mean);
  m2_ = std::move(m2);
}

}  // namespace ndrl::nn
