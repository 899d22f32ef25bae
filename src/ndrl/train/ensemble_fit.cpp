#include "ndrl/core/progress.hpp"
#include "ndrl/train/ensemble_fit.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/train/fused_adam.hpp"

namespace ndrl::train {

void EnsembleFitConfig::validate(const std::string& prefix) const {
  require(lr > 0.0, join_field(prefix, "lr"), lr, "must be > 0");
  require(batch >= 1, join_field(prefix, "batch"), batch, "must be >= 1");
  require(holdout_ratio > 0.0 && holdout_ratio < 1.0, join_field(prefix, "holdout_ratio"), holdout_ratio,
          "must be in (0, 1)");
  require(improvement_threshold >= 0.0, join_field(prefix, "improvement_threshold"), improvement_threshold,
          "must be >= 0");
  require(max_stall >= 0, join_field(prefix, "max_stall"), max_stall, "must be >= 0");
  require(max_epochs >= 0, join_field(prefix, "max_epochs"), max_epochs, "must be >= 0 (0 = no cap)");
}

EnsembleStopper::EnsembleStopper(int members, double threshold, int max_stall)
    : threshold_(threshold),
      max_stall_(max_stall),
      best_(static_cast<std::size_t>(members), 1e10),
      improved_(static_cast<std::size_t>(members), false) {}

bool EnsembleStopper::update(const std::vector<double>& holdout_mse) {
  bool any = false;
  for (std::size_t i = 0; i < best_.size(); ++i) {
    // NaN compares false: a diverged member never counts as improving.
    improved_[i] = (best_[i] - holdout_mse[i]) / best_[i] > threshold_;
    if (improved_[i]) {
      best_[i] = holdout_mse[i];
      any = true;
    }
  }
  stall_ = any ? 0 : stall_ + 1;
  return stall_ > max_stall_;
}

std::vector<std::int64_t> lowest_members(const std::vector<double>& mse, int count) {
  std::vector<std::int64_t> order(mse.size());
  std::iota(order.begin(), order.end(), 0);
  // NaN sorts last.
  std::stable_sort(order.begin(), order.end(), [&](std::int64_t a, std::int64_t b) {
    const double x = mse[static_cast<std::size_t>(a)], y = mse[static_cast<std::size_t>(b)];
    return std::isnan(y) ? !std::isnan(x) : x < y;
  });
  order.resize(static_cast<std::size_t>(count));
  return order;
}

EnsembleTrainer::EnsembleTrainer(dynamics::GaussianEnsemble& model, const EnsembleFitConfig& config)
    : model_(model), config_(config) {
  config_.validate("ensemble_fit");
  std::vector<at::Tensor> trainable;
  for (const auto& p : model_.parameters())
    if (p.requires_grad()) trainable.push_back(p);
  optimizer_ = std::make_unique<torch::optim::Adam>(trainable, torch::optim::AdamOptions(config_.lr));
}

EnsembleFitReport EnsembleTrainer::fit(const dynamics::EnsembleData& data, at::Generator& gen, MetricsLog* metrics,
                                       const std::string& phase, std::int64_t step_offset, FitResume* resume) {
  const std::int64_t n = data.size();
  const auto n_holdout = static_cast<std::int64_t>(static_cast<double>(n) * config_.holdout_ratio);
  if (n_holdout < 1 || n_holdout >= n)
    throw Error(ExitCode::failure, phase + ": " + std::to_string(n) + " transitions are too few to hold out " +
                                       std::to_string(config_.holdout_ratio) + " of them and train on the rest");
  const auto order = torch::randperm(n, gen, torch::TensorOptions().dtype(torch::kLong).device(data.inputs.device()));
  return fit_split(data.index(order.slice(0, n_holdout)), data.index(order.slice(0, 0, n_holdout)), gen, metrics, phase,
                   step_offset, resume);
}

EnsembleFitReport EnsembleTrainer::fit_split(const dynamics::EnsembleData& train, const dynamics::EnsembleData& holdout,
                                             at::Generator& gen, MetricsLog* metrics, const std::string& phase,
                                             std::int64_t step_offset, FitResume* resume) {
  const std::int64_t n = train.size();
  if (n < 1 || holdout.size() < 1)
    throw Error(ExitCode::failure, phase + ": the ensemble needs at least one training and one holdout transition");
  const std::int64_t members = model_.members(), in = model_.input_dim(), out = model_.output_dim();

  model_.fit_input_scaler(train.inputs);
  at::Tensor x_train, x_holdout;
  {
    torch::NoGradGuard no_grad;
    x_train = model_.scale_inputs(train.inputs);  // [N, in]
    x_holdout = model_.scale_inputs(holdout.inputs);
  }

  EnsembleFitReport report;
  report.n_train = n;
  report.n_holdout = holdout.size();
  report.stop_reason = "max_epochs";
  EnsembleStopper stopper(static_cast<int>(members), config_.improvement_threshold, config_.max_stall);
  // restore_best: each member's weights and biases at its last improvement (the shared
  // log-variance bounds are not per member and stay as they are).
  std::vector<at::Tensor> params = model_.weights();
  params.insert(params.end(), model_.biases().begin(), model_.biases().end());
  std::vector<at::Tensor> best_weights;
  if (config_.restore_best)
    for (const auto& p : params) best_weights.push_back(p.detach().clone());

  // The loop's state for a resume: the report's counters and per-member vectors, the stopper.
  auto state = [&](int next_epoch, bool complete) {
    FitResume::LoopState s{phase, next_epoch, complete, {}, best_weights, {}};
    s.set("epochs", report.epochs);
    s.set("updates", report.updates);
    s.set("last_train_loss", report.last_train_loss);
    s.set("stall", stopper.stall());
    s.set("stalled", report.stop_reason == "stall" ? 1.0 : 0.0);
    s.set("holdout_mse", report.holdout_mse);
    s.set("elites", std::vector<double>(report.elites.begin(), report.elites.end()));
    s.set("stopper_best", stopper.best());
    std::vector<double> improved;
    for (bool b : stopper.improved()) improved.push_back(b ? 1.0 : 0.0);
    s.set("stopper_improved", std::move(improved));
    return s;
  };
  int first_epoch = 0;
  bool finished = false;
  if (resume) {
    if (const auto s = resume->restore(phase, gen, metrics)) {
      const auto E = static_cast<std::size_t>(members);
      const auto& best = s->list("stopper_best");
      const auto& improved_values = s->list("stopper_improved");
      if (best.size() != E || improved_values.size() != E)
        throw BadInput("resume file '" + s->source + "': its stopper has " + std::to_string(best.size()) +
                       " members, this ensemble " + std::to_string(E) + " (not a fit of this ensemble)");
      report.epochs = static_cast<int>(s->scalar("epochs"));
      report.updates = static_cast<int>(s->scalar("updates"));
      report.last_train_loss = s->scalar("last_train_loss");
      report.stop_reason = s->scalar("stalled") != 0.0 ? "stall" : "max_epochs";
      report.holdout_mse = s->list("holdout_mse");
      for (double e : s->list("elites")) report.elites.push_back(static_cast<std::int64_t>(e));
      std::vector<bool> improved;
      for (double b : improved_values) improved.push_back(b != 0.0);
      stopper.restore(best, static_cast<int>(s->scalar("stall")), std::move(improved));
      if (!s->tensors.empty()) best_weights = s->tensors;
      first_epoch = s->next_epoch;
      finished = s->complete;
    }
  }
  const auto long_opts = torch::TensorOptions().dtype(torch::kLong).device(x_train.device());
  const bool manual = config_.manual_gradients && model_.manual_gradients_supported();
  // The hand-written step takes the weight decay in the Adam pass: its gradient added there and
  // its value, 0.5 wd ||W||^2 on the weights before the update, from the same pass.
  std::vector<ParamDecay> decay;
  if (manual)
    for (const auto& [w, wd] : model_.weight_decay_terms()) decay.push_back({w, wd});
  // Without an epoch budget the fit runs until its holdout stops improving: no total to show.
  progress::Phase bar(phase + " fit", config_.max_epochs, "epochs", progress::Share::none, first_epoch);
  for (int epoch = first_epoch; !finished && (config_.max_epochs == 0 || epoch < config_.max_epochs); ++epoch) {
    if (resume && epoch > first_epoch) resume->save(state(epoch, false), gen, metrics);
    std::vector<at::Tensor> perms;
    for (std::int64_t e = 0; e < members; ++e) perms.push_back(torch::randperm(n, gen, long_opts));
    const auto order = torch::stack(perms);  // [E, N]
    double loss_sum = 0.0;
    int batches = 0;
    for (std::int64_t b = 0; b < n; b += config_.batch) {
      const auto rows = order.slice(1, b, std::min<std::int64_t>(b + config_.batch, n)).reshape({-1});  // [E * m]
      const std::int64_t m = rows.size(0) / members;
      const auto x = x_train.index_select(0, rows).view({members, m, in});
      const auto y = train.targets.index_select(0, rows).view({members, m, out});
      const auto loss = manual ? model_.loss_and_gradients(x, y, /*weight_decay_left_out=*/true)
                               : model_.training_loss(x, y);
      double value = loss.item<double>();
      if (!std::isfinite(value))
        throw Error(ExitCode::failure, phase + ": ensemble loss is " + std::to_string(value) + " at epoch " +
                                           std::to_string(epoch) + ", batch " + std::to_string(batches));
      if (manual) {
        const auto sum_sq = fused_adam_step(*optimizer_, decay);
        for (std::size_t i = 0; i < decay.size(); ++i) value += 0.5 * decay[i].weight_decay * sum_sq[i];
      } else {
        optimizer_->zero_grad();
        loss.backward();
        optimizer_->step();
      }
      loss_sum += value;
      ++batches;
      ++report.updates;
    }
    report.epochs = epoch + 1;
    bar.update(report.epochs);
    report.last_train_loss = loss_sum / batches;

    const auto mse = model_.holdout_mse(x_holdout, holdout.targets).cpu().contiguous();
    report.holdout_mse.assign(mse.data_ptr<double>(), mse.data_ptr<double>() + members);
    report.elites = lowest_members(report.holdout_mse, model_.n_elites());
    model_.set_elites(report.elites);
    if (metrics) {
      double elite_mse = 0.0;
      for (auto e : report.elites) elite_mse += report.holdout_mse[static_cast<std::size_t>(e)];
      metrics->add(step_offset + epoch, phase, "train_loss", report.last_train_loss);
      metrics->add(step_offset + epoch, phase, "holdout_mse", elite_mse / static_cast<double>(report.elites.size()));
    }

    const bool stop = stopper.update(report.holdout_mse);
    if (config_.restore_best) {
      torch::NoGradGuard no_grad;
      for (std::int64_t e = 0; e < members; ++e) {
        if (!stopper.improved()[static_cast<std::size_t>(e)]) continue;
        for (std::size_t i = 0; i < params.size(); ++i) best_weights[i][e].copy_(params[i][e]);
      }
    }
    if (stop) {
      report.stop_reason = "stall";
      break;
    }
  }

  if (config_.restore_best && !finished) {
    torch::NoGradGuard no_grad;
    for (std::size_t i = 0; i < params.size(); ++i) params[i].copy_(best_weights[i]);
    report.holdout_mse = stopper.best();
    report.elites = lowest_members(report.holdout_mse, model_.n_elites());
    model_.set_elites(report.elites);
  }
  if (resume && !finished) resume->save(state(report.epochs, true), gen, metrics);
  return report;
}

}  // namespace ndrl::train
