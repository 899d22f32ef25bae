// The L-ODE's losses (mujoco-pipeline.md §3.3, §11 item 6), as a train::LossFn for
// fit_windows: the negative ELBO as the authors' code computes it for training, and the
// prior, free-running prediction error for validation and early stopping.
#pragma once

#include <ATen/core/Generator.h>
#include <ATen/core/Tensor.h>

#include "ndrl/dynamics/latent_ode.hpp"
#include "ndrl/train/fit.hpp"
#include "ndrl/train/windows.hpp"

namespace ndrl::train {

// KL(N(mu, exp(logvar)) || N(0, I)) summed over the batch AND the latent dims (not averaged):
// -0.5 * sum_{b,d} (1 + logvar - mu^2 - exp(logvar)). A scalar.
at::Tensor kl_standard_normal_sum(const at::Tensor& mu, const at::Tensor& logvar);

struct ElboTerms {
  at::Tensor reconstruction;  // MSE_mean(s_hat_{1..T-1}, o_{1..T-1}) over B x (T-1) x S
  at::Tensor kl;              // kl_standard_normal_sum of the posterior
  at::Tensor loss;            // reconstruction + kl_weight * kl
};

// Teacher-forced training pass over normalised windows (obs [B, T, S], actions [B, T, A]):
// (mu, logvar) = encode(window), z0 = mu + exp(logvar / 2) eps with eps ~ N(0, I) from `gen`,
// z_{n+1} = F(a_n, z_n, o_n) with the REAL o_n, s_hat_{n+1} = E(z_{n+1}), n = 0..T-2.
ElboTerms elbo_terms(dynamics::LatentOde& model, const WindowSet& batch, at::Generator& gen);

// Free-running prediction from the prior: z0 ~ N(0, I) from `gen`, o_0 for the first step and
// the model's own predictions after it; MSE_mean over t = 1..T-1.
at::Tensor prior_rollout_mse(dynamics::LatentOde& model, const WindowSet& batch, at::Generator& gen);

// For fit_windows: training batches give the ELBO loss with the reconstruction term logged;
// validation batches give prior_rollout_mse. `gen` (a shared handle) draws eps and z0.
LossFn elbo_loss(dynamics::LatentOde& model, at::Generator gen);

}  // namespace ndrl::train
