#include "ndrl/train/fit.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>

#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/progress.hpp"
#include "ndrl/train/early_stopper.hpp"

namespace ndrl::train {

void FitConfig::validate(const std::string& prefix) const {
  require(batch >= 1, join_field(prefix, "batch"), batch, "must be >= 1");
  require(max_epochs >= 1, join_field(prefix, "max_epochs"), max_epochs, "must be >= 1");
  require(val_every >= 1, join_field(prefix, "val_every"), val_every, "must be >= 1");
  require(max_updates >= 0, join_field(prefix, "max_updates"), max_updates, "must be >= 0 (0: no cap)");
}

namespace {
double mean_loss(const LossFn& loss, const WindowSet& data, int batch) {
  torch::NoGradGuard no_grad;
  double sum = 0.0;
  int n = 0;
  for (std::int64_t b = 0; b < data.size(); b += batch) {
    sum += loss(data.slice(b, std::min<std::int64_t>(b + batch, data.size())), false).loss.item<double>();
    ++n;
  }
  return n ? sum / n : std::nan("");
}
}  // namespace

FitReport fit_windows(torch::nn::Module& model, torch::optim::Optimizer& optimizer, const LossFn& loss,
                      const WindowSet& train, const WindowSet& val, const FitConfig& config, int patience,
                      at::Generator& gen, MetricsLog* metrics, const std::string& phase, std::int64_t step_offset,
                      FitResume* resume) {
  config.validate("fit");
  FitReport report;
  report.stop_reason = "max_epochs";
  EarlyStopper stopper(patience);
  std::vector<at::Tensor> best_weights;
  const bool capped = config.max_updates > 0;
  static const std::vector<std::string> reasons{"max_epochs", "patience", "max_updates"};
  auto state = [&](int next_epoch, bool complete) {
    FitResume::LoopState s{phase, next_epoch, complete, {}, best_weights, {}};
    const auto reason = std::find(reasons.begin(), reasons.end(), report.stop_reason) - reasons.begin();
    s.set("epochs", report.epochs);
    s.set("updates", report.updates);
    s.set("last_train", report.last_train);
    s.set("last_val", report.last_val);
    s.set("stopper_best", stopper.best());
    s.set("stopper_counter", stopper.counter());
    s.set("stopper_improved", stopper.improved() ? 1.0 : 0.0);
    s.set("stop_reason", static_cast<double>(reason));
    return s;
  };
  int first_epoch = 0;
  if (resume) {
    if (const auto s = resume->restore(phase, gen, metrics)) {
      report.epochs = static_cast<int>(s->scalar("epochs"));
      report.updates = static_cast<int>(s->scalar("updates"));
      report.last_train = s->scalar("last_train");
      report.last_val = s->scalar("last_val");
      stopper.restore(s->scalar("stopper_best"), static_cast<int>(s->scalar("stopper_counter")),
                      s->scalar("stopper_improved") != 0.0);
      const double reason = s->scalar("stop_reason");
      if (!(reason >= 0 && reason < static_cast<double>(reasons.size())))
        throw BadInput("resume file '" + s->source + "': entry 'stop_reason' = " + std::to_string(reason) +
                       ": must be 0 to " + std::to_string(reasons.size() - 1));
      report.stop_reason = reasons[static_cast<std::size_t>(reason)];
      best_weights = s->tensors;
      if (s->complete) {
        report.best_val = stopper.best();
        return report;  // the owner's weights are the finished fit's
      }
      first_epoch = s->next_epoch;
    }
  }
  // The epochs the fit can take: its budget, or as many as its update cap allows.
  const std::int64_t batches_per_epoch = std::max<std::int64_t>(1, (train.size() + config.batch - 1) / config.batch);
  const std::int64_t epochs_in_cap = capped ? (config.max_updates + batches_per_epoch - 1) / batches_per_epoch : config.max_epochs;
  progress::Phase bar(phase + " fit", static_cast<double>(std::min<std::int64_t>(config.max_epochs, epochs_in_cap)),
                      "epochs", progress::Share::none, first_epoch);
  for (int epoch = first_epoch; epoch < config.max_epochs; ++epoch) {
    if (resume && epoch > first_epoch) resume->save(state(epoch, false), gen, metrics);
    if (capped && report.updates >= config.max_updates) {
      report.stop_reason = "max_updates";
      break;
    }
    const auto order = torch::randperm(train.size(), gen, torch::kLong);
    double train_sum = 0.0;
    int batches = 0;
    for (std::int64_t b = 0; b < train.size() && !(capped && report.updates >= config.max_updates); b += config.batch) {
      const auto rows = order.slice(0, b, std::min<std::int64_t>(b + config.batch, train.size()));
      const BatchLoss l = loss(train.index(rows), true);
      if (!std::isfinite(l.logged))
        throw Error(ExitCode::failure, phase + ": loss is " + std::to_string(l.logged) + " at model epoch " +
                                           std::to_string(epoch) + ", batch " + std::to_string(batches));
      optimizer.zero_grad();
      l.loss.backward();
      optimizer.step();
      train_sum += l.logged;
      ++batches;
      ++report.updates;
    }
    report.epochs = epoch + 1;
    bar.update(report.epochs);
    report.last_train = train_sum / std::max(batches, 1);
    if (metrics) metrics->add(step_offset + epoch, phase, "train_loss", report.last_train);
    const bool last = epoch + 1 == config.max_epochs || (capped && report.updates >= config.max_updates);
    if ((epoch + 1) % config.val_every != 0 && !last) continue;
    if (val.size() == 0) continue;
    report.last_val = mean_loss(loss, val, config.batch);
    if (metrics) metrics->add(step_offset + epoch, phase, "val_loss", report.last_val);
    const bool stop = stopper.update(report.last_val);
    if (config.restore_best && stopper.improved()) {
      best_weights.clear();
      for (const auto& p : model.parameters()) best_weights.push_back(p.detach().clone());
    }
    if (config.early_stopping && stop) {
      report.stop_reason = "patience";
      break;
    }
  }
  report.best_val = stopper.best();
  if (config.restore_best && !best_weights.empty()) {
    torch::NoGradGuard no_grad;
    auto params = model.parameters();
    for (std::size_t i = 0; i < params.size(); ++i) params[i].copy_(best_weights[i]);
  }
  // A finished fit is kept when it took a while, so what follows it (a GAN) can restart from it.
  if (resume) resume->save(state(config.max_epochs, true), gen, metrics);
  return report;
}

LossFn rollout_mse_loss(dynamics::TransitionModel& model) {
  return [&model](const WindowSet& batch, bool) {
    const auto predicted = model.rollout(batch.obs.select(1, 0), batch.actions, batch.length(), c10::nullopt);
    const auto loss = torch::mse_loss(predicted, batch.obs);
    return BatchLoss{loss, loss.item<double>()};
  };
}

}  // namespace ndrl::train
