// The tanh-squashed Gaussian policy head of SAC (no torch::distributions in LibTorch 1.13).
#pragma once

#include <ATen/core/Generator.h>
#include <ATen/core/Tensor.h>

#include <optional>

namespace ndrl::nn {

// Elementwise log N(u; mean, exp(log_std)^2).
at::Tensor gaussian_log_prob(const at::Tensor& u, const at::Tensor& mean, const at::Tensor& log_std);

struct SquashedSample {
  at::Tensor action;       // tanh(u) * scale + bias                        [B, A]
  at::Tensor log_prob;     // sum_j log N(u_j) - log(scale (1 - tanh^2 u_j) + 1e-6)  [B, 1]
  at::Tensor mean_action;  // tanh(mean) * scale + bias                     [B, A]
};

// Reparameterised sample u = mean + exp(log_std) * eps, eps ~ N(0, I) from `gen`.
SquashedSample squashed_gaussian_sample(const at::Tensor& mean, const at::Tensor& log_std,
                                        c10::optional<at::Generator> gen, double scale = 1.0, double bias = 0.0);

// The action of squashed_gaussian_sample alone, from the same draws (no log-probability, no mean
// action): what a planner needs, in a third of the element-wise passes.
at::Tensor squashed_gaussian_action(const at::Tensor& mean, const at::Tensor& log_std, c10::optional<at::Generator> gen,
                                    double scale = 1.0, double bias = 0.0);

}  // namespace ndrl::nn
