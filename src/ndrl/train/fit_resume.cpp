#include "ndrl/train/fit_resume.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>

#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/log.hpp"

namespace ndrl::train {

namespace {
double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

FitResume::FitResume(std::filesystem::path file, const nn::Checkpoint& owner, double every_s)
    : file_(std::move(file)), owner_(owner), every_s_(every_s), last_save_s_(now_s()) {}

double FitResume::LoopState::scalar(const std::string& name) const {
  const auto& v = list(name);
  if (v.size() != 1)
    throw BadInput("resume file '" + source + "': entry '" + name + "' holds " + std::to_string(v.size()) +
                   " values, not one (a save of another fit)");
  return v[0];
}

const std::vector<double>& FitResume::LoopState::list(const std::string& name) const {
  const auto it = values.find(name);
  if (it == values.end())
    throw BadInput("resume file '" + source + "': no entry '" + name + "' (a save of another fit)");
  return it->second;
}

namespace {
std::string joined_names(const std::map<std::string, std::vector<double>>& values) {
  std::string text;
  for (const auto& [name, list] : values) text += (text.empty() ? "" : "\n") + name;
  return text;
}

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (start < text.size()) {
    const auto end = std::min(text.find('\n', start), text.size());
    names.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return names;
}
}  // namespace

std::optional<FitResume::LoopState> FitResume::restore(const std::string& phase, at::Generator& gen,
                                                       MetricsLog* metrics) {
  if (!std::filesystem::exists(file_)) return std::nullopt;
  const std::string bytes = read_file(file_);
  // The header first: the phase, (next epoch, complete, number of loop tensors), the value names.
  at::Tensor phase_bytes, header, names_bytes;
  nn::Checkpoint head;
  head.add("resume.phase", phase_bytes);
  head.add("resume.header", header);
  head.add_optional("resume.names", names_bytes);
  head.from_bytes(bytes, file_.string());
  if (nn::tensor_bytes(phase_bytes) != phase) return std::nullopt;
  if (!names_bytes.defined()) {
    logger()->warn("{}: a save of an older build (its loop numbers are positional, not named); the {} fit starts "
                   "again from its beginning, with the same result",
                   file_.string(), phase);
    return std::nullopt;
  }
  const auto h = header.contiguous();
  const auto n_tensors = static_cast<std::size_t>(h[2].item<double>());

  LoopState s;
  s.phase = phase;
  s.source = file_.string();
  s.next_epoch = static_cast<int>(h[0].item<double>());
  s.complete = h[1].item<double>() != 0.0;
  const auto names = split_names(nn::tensor_bytes(names_bytes));
  std::vector<at::Tensor> value_tensors(names.size());
  at::Tensor gen_state;
  nn::MetricsTensors saved_metrics;
  s.tensors.resize(n_tensors);
  nn::Checkpoint all = owner_;
  for (std::size_t i = 0; i < names.size(); ++i) all.add("resume.value." + names[i], value_tensors[i]);
  all.add("resume.generator", gen_state);
  saved_metrics.add_to(all, "resume.metric_");
  for (std::size_t i = 0; i < n_tensors; ++i) all.add("resume.tensor." + std::to_string(i), s.tensors[i]);
  all.from_bytes(bytes, file_.string());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto v = value_tensors[i].to(torch::kDouble).contiguous();
    s.values[names[i]].assign(v.data_ptr<double>(), v.data_ptr<double>() + v.numel());
  }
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
  std::vector<at::Tensor> value_tensors;
  for (const auto& [name, list] : state.values) {
    if (name.empty() || name.find('\n') != std::string::npos)
      throw Error(ExitCode::failure, "fit resume: value name '" + name + "' is empty or holds a newline");
    value_tensors.push_back(torch::tensor(list, torch::kDouble).reshape({static_cast<std::int64_t>(list.size())}));
  }
  at::Tensor names_bytes = nn::bytes_tensor(joined_names(state.values));
  at::Tensor gen_state = gen.get_state();
  nn::MetricsTensors saved_metrics(metrics ? *metrics : MetricsLog());
  std::vector<at::Tensor> tensors = state.tensors;
  nn::Checkpoint all = owner_;
  all.add("resume.phase", phase_bytes);
  all.add("resume.header", header);
  all.add("resume.names", names_bytes);
  std::size_t i = 0;
  for (const auto& [name, list] : state.values) all.add("resume.value." + name, value_tensors[i++]);
  all.add("resume.generator", gen_state);
  saved_metrics.add_to(all, "resume.metric_");
  for (std::size_t k = 0; k < tensors.size(); ++k) all.add("resume.tensor." + std::to_string(k), tensors[k]);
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
