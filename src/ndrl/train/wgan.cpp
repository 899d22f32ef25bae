#include "ndrl/train/wgan.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/progress.hpp"

namespace ndrl::train {

void WganConfig::validate(const std::string& prefix) const {
  require(iterations >= 0, join_field(prefix, "iterations"), iterations, "must be >= 0");
  require(later_iterations >= 0, join_field(prefix, "later_iterations"), later_iterations, "must be >= 0");
  require(batch >= 1, join_field(prefix, "batch"), batch, "must be >= 1");
  require(generator_lr > 0, join_field(prefix, "generator_lr"), generator_lr, "must be > 0");
  require(critic_lr > 0, join_field(prefix, "critic_lr"), critic_lr, "must be > 0");
  require(beta1 >= 0 && beta1 < 1, join_field(prefix, "beta1"), beta1, "must be in [0, 1)");
  require(beta2 >= 0 && beta2 < 1, join_field(prefix, "beta2"), beta2, "must be in [0, 1)");
  require(gp_weight >= 0, join_field(prefix, "gp_weight"), gp_weight, "must be >= 0");
  require(n_critic >= 1, join_field(prefix, "n_critic"), n_critic, "must be >= 1");
  require(generator_ema >= 0 && generator_ema < 1, join_field(prefix, "generator_ema"), generator_ema,
          "must be in [0, 1) (0: the last iterate)");
}

BatchSource reshuffled_batches(WindowSet windows, at::Generator& gen) {
  auto order = std::make_shared<at::Tensor>();
  auto cursor = std::make_shared<std::int64_t>(0);
  return [windows = std::move(windows), gen, order, cursor](int batch) mutable {
    if (!order->defined() || *cursor >= windows.size()) {
      *order = torch::randperm(windows.size(), gen, torch::kLong);
      *cursor = 0;
    }
    const auto rows = order->slice(0, *cursor, std::min<std::int64_t>(*cursor + batch, windows.size()));
    *cursor += batch;
    return windows.index(rows);
  };
}

BatchSource random_batches(WindowSet windows, at::Generator& gen) {
  return [windows = std::move(windows), gen](int batch) mutable {
    return windows.index(torch::randperm(windows.size(), gen, torch::kLong).slice(0, 0, batch));
  };
}

WganReport train_wgan(dynamics::TransitionModel& model, dynamics::WganCritic& critic, torch::optim::Adam& generator_opt,
                      torch::optim::Adam& critic_opt, const BatchSource& source, int iterations, const WganConfig& config,
                      at::Generator& gen, MetricsLog* metrics, const std::string& phase, std::int64_t step_offset,
                      int log_every, const std::function<void(int)>& after_iteration) {
  WganReport report;
  // The generator's parameters are the ones its optimizer steps.
  std::vector<at::Tensor> params, shadow;
  if (config.generator_ema > 0) {
    torch::NoGradGuard no_grad;
    for (const auto& group : generator_opt.param_groups())
      for (const auto& p : group.params()) {
        params.push_back(p);
        shadow.push_back(p.detach().clone());
      }
  }
  progress::Phase bar(phase + " (WGAN-GP)", iterations, "iterations");
  for (int it = 0; it < iterations; ++it) {
    WindowSet batch;
    for (int c = 0; c < config.n_critic; ++c) {
      batch = source(config.batch);
      const int T = batch.length();
      const auto real = batch.obs;
      at::Tensor fake;
      {
        torch::NoGradGuard no_grad;
        fake = model.rollout(real.select(1, 0), batch.actions, T, gen);
      }
      const auto eps = at::rand({real.size(0)}, gen, real.options());
      const auto gp = dynamics::gradient_penalty(critic, real, fake, batch.actions, eps, config.gp_weight);
      const auto w = critic->forward(fake, batch.actions).mean() - critic->forward(real, batch.actions).mean();
      const auto critic_loss = w + gp;
      critic_opt.zero_grad();
      critic_loss.backward();
      critic_opt.step();
      report.critic_loss = critic_loss.item<double>();
      report.gradient_penalty = gp.item<double>();
      report.w_distance = w.item<double>();
    }
    const auto fake = model.rollout(batch.obs.select(1, 0), batch.actions, batch.length(), gen);
    const auto generator_loss = -critic->forward(fake, batch.actions).mean();
    generator_opt.zero_grad();
    generator_loss.backward();
    generator_opt.step();
    if (!shadow.empty()) {
      torch::NoGradGuard no_grad;
      for (std::size_t i = 0; i < shadow.size(); ++i) shadow[i].lerp_(params[i], 1.0 - config.generator_ema);
    }
    report.generator_loss = generator_loss.item<double>();
    report.iterations = it + 1;
    if (!std::isfinite(report.critic_loss) || !std::isfinite(report.generator_loss))
      throw Error(ExitCode::failure, phase + ": WGAN loss is not finite at iteration " + std::to_string(it) +
                                         " (critic " + std::to_string(report.critic_loss) + ", generator " +
                                         std::to_string(report.generator_loss) + ")");
    if (metrics && (it % log_every == 0 || it + 1 == iterations)) {
      const auto step = step_offset + it;
      metrics->add(step, phase, "critic_loss", report.critic_loss);
      metrics->add(step, phase, "generator_loss", report.generator_loss);
      metrics->add(step, phase, "gp", report.gradient_penalty);
      metrics->add(step, phase, "w_distance", report.w_distance);
    }
    bar.update(it + 1);
    if (after_iteration) after_iteration(it + 1);
  }
  if (!shadow.empty() && iterations > 0) {
    torch::NoGradGuard no_grad;
    for (std::size_t i = 0; i < shadow.size(); ++i) params[i].copy_(shadow[i]);
  }
  return report;
}

}  // namespace ndrl::train
