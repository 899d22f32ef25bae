#include "ndrl/train/elbo.hpp"

#include <torch/torch.h>

#include <cmath>
#include <vector>

namespace ndrl::train {

at::Tensor kl_standard_normal_sum(const at::Tensor& mu, const at::Tensor& logvar) {
  return -0.5 * torch::sum(1 + logvar - mu.pow(2) - logvar.exp());
}

ElboTerms elbo_terms(dynamics::LatentOde& model, const WindowSet& batch, at::Generator& gen) {
  const int T = batch.length();
  const auto [mu, logvar] = model.encode(batch.obs, batch.actions);
  const auto eps = at::normal(0.0, 1.0, mu.sizes(), gen, mu.options());
  auto z = mu + (0.5 * logvar).exp() * eps;  // [B, L]
  std::vector<at::Tensor> predicted;
  predicted.reserve(static_cast<std::size_t>(T - 1));
  for (int n = 0; n + 1 < T; ++n) {
    z = model.transition(batch.actions.select(1, n), z, batch.obs.select(1, n));
    predicted.push_back(model.emit(z));
  }
  ElboTerms terms;
  terms.reconstruction = torch::mse_loss(torch::stack(predicted, 1), batch.obs.slice(1, 1, T));  // [B, T-1, S]
  terms.kl = kl_standard_normal_sum(mu, logvar);
  terms.loss = terms.reconstruction + model.config().kl_weight * terms.kl;
  return terms;
}

at::Tensor prior_rollout_mse(dynamics::LatentOde& model, const WindowSet& batch, at::Generator& gen) {
  const int T = batch.length();
  const auto predicted = model.rollout(batch.obs.select(1, 0), batch.actions, T, gen);  // [B, T, S]
  return torch::mse_loss(predicted.slice(1, 1, T), batch.obs.slice(1, 1, T));
}

LossFn elbo_loss(dynamics::LatentOde& model, at::Generator gen) {
  return [&model, gen](const WindowSet& batch, bool training) mutable {
    if (training) {
      const auto terms = elbo_terms(model, batch, gen);
      // The reconstruction term is what is logged, but a non-finite KL must still stop fitting.
      const double total = terms.loss.item<double>();
      return BatchLoss{terms.loss, std::isfinite(total) ? terms.reconstruction.item<double>() : total};
    }
    const auto mse = prior_rollout_mse(model, batch, gen);
    return BatchLoss{mse, mse.item<double>()};
  };
}

}  // namespace ndrl::train
