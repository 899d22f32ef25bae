#include "ndrl/train/fit_resume.hpp"

#include <torch/torch.h>

#include <chrono>

#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"

namespace ndrl::train {

namespace {
double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

FitResume::FitResume(std::filesystem::path file, const nn::Checkpoint& owner, double every_s)
    : file_(std::move(file)), owner_(owner), every_s_(every_s), last_save_s_(now_s()) {}

std::optional<FitResume::LoopState> FitResume::restore(const std::string& phase, at::Generator& gen,
                                                       MetricsLog* metrics) {
  if (!std::filesystem::exists(file_)) return std::nullopt;
  const std::string bytes = read_file(file_);
  // The header first: the phase, then (next epoch, complete, number of loop tensors).
  at::Tensor phase_bytes, header;
  nn::Checkpoint head;
  head.add("resume.phase", phase_bytes);
  head.add("resume.header", header);
  head.from_bytes(bytes, file_.string());
  if (nn::tensor_bytes(phase_bytes) != phase) return std::nullopt;
  const auto h = header.contiguous();
  const auto n_tensors = static_cast<std::size_t>(h[2].item<double>());

  LoopState s;
  s.phase = phase;
  s.next_epoch = static_cast<int>(h[0].item<double>());
  s.complete = h[1].item<double>() != 0.0;
  at::Tensor scalars, gen_state;
  nn::MetricsTensors saved_metrics;
  s.tensors.resize(n_tensors);
  nn::Checkpoint all = owner_;
  all.add("resume.scalars", scalars);
  all.add("resume.generator", gen_state);
  saved_metrics.add_to(all, "resume.metric_");
  for (std::size_t i = 0; i < n_tensors; ++i) all.add("resume.tensor." + std::to_string(i), s.tensors[i]);
  all.from_bytes(bytes, file_.string());
  const auto sc = scalars.contiguous();
  s.scalars.assign(sc.data_ptr<double>(), sc.data_ptr<double>() + sc.numel());
  gen.set_state(gen_state);
  if (metrics) *metrics = saved_metrics.log(file_.string());
  return s;
}

void FitResume::save(const LoopState& state, at::Generator& gen, const MetricsLog* metrics, bool force) {
  if (!force && now_s() - last_save_s_ < every_s_) return;
  at::Tensor phase_bytes = nn::bytes_tensor(state.phase);
  at::Tensor header = torch::tensor(
      {static_cast<double>(state.next_epoch), state.complete ? 1.0 : 0.0, static_cast<double>(state.tensors.size())},
      torch::kDouble);
  at::Tensor scalars = torch::tensor(state.scalars, torch::kDouble);
  at::Tensor gen_state = gen.get_state();
  nn::MetricsTensors saved_metrics(metrics ? *metrics : MetricsLog());
  std::vector<at::Tensor> tensors = state.tensors;
  nn::Checkpoint all = owner_;
  all.add("resume.phase", phase_bytes);
  all.add("resume.header", header);
  all.add("resume.scalars", scalars);
  all.add("resume.generator", gen_state);
  saved_metrics.add_to(all, "resume.metric_");
  for (std::size_t i = 0; i < tensors.size(); ++i) all.add("resume.tensor." + std::to_string(i), tensors[i]);
  all.save(file_);
  last_save_s_ = now_s();
  ++saves_;
  if (interrupt_after_ > 0 && saves_ >= interrupt_after_)
    throw Error(ExitCode::failure, "fit interrupted after save " + std::to_string(saves_) + " (test)");
}

void FitResume::finish() {
  std::error_code ec;
  std::filesystem::remove(file_, ec);
}

}  // namespace ndrl::train
