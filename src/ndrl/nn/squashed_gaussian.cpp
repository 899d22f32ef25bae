#include "ndrl/nn/squashed_gaussian.hpp"

#include <torch/torch.h>

#include <cmath>

namespace ndrl::nn {

at::Tensor gaussian_log_prob(const at::Tensor& u, const at::Tensor& mean, const at::Tensor& log_std) {
  static const double half_log_2pi = 0.5 * std::log(2.0 * M_PI);
  return -0.5 * ((u - mean) * torch::exp(-log_std)).square() - log_std - half_log_2pi;
}

SquashedSample squashed_gaussian_sample(const at::Tensor& mean, const at::Tensor& log_std,
                                        c10::optional<at::Generator> gen, double scale, double bias) {
  const auto eps = at::normal(0.0, 1.0, mean.sizes(), gen, mean.options());
  const auto u = mean + log_std.exp() * eps;
  const auto squashed = torch::tanh(u);
  const auto log_prob = (gaussian_log_prob(u, mean, log_std) - torch::log(scale * (1 - squashed.square()) + 1e-6))
                            .sum(-1, /*keepdim=*/true);
  return {squashed * scale + bias, log_prob, torch::tanh(mean) * scale + bias};
}

at::Tensor squashed_gaussian_action(const at::Tensor& mean, const at::Tensor& log_std, c10::optional<at::Generator> gen,
                                    double scale, double bias) {
  const auto eps = at::normal(0.0, 1.0, mean.sizes(), gen, mean.options());
  return torch::tanh(mean + log_std.exp() * eps) * scale + bias;
}

}  // namespace ndrl::nn
