#include "ndrl/train/fit_resume.hpp"

#include <torch/torch.h>

#include <chrono>
#include <cstring>

#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"

namespace ndrl::train {

namespace {
double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

at::Tensor bytes_tensor(const std::string& s) {
  auto t = torch::empty({static_cast<std::int64_t>(s.size())}, torch::kUInt8);
  if (!s.empty()) std::memcpy(t.data_ptr<std::uint8_t>(), s.data(), s.size());
  return t;
}

std::string tensor_bytes(const at::Tensor& t) {
  const auto c = t.contiguous();
  return {reinterpret_cast<const char*>(c.data_ptr<std::uint8_t>()), static_cast<std::size_t>(c.numel())};
}

// The metrics rows as one tensor of exact doubles (step, value) and one of their names, so a
// restored log is bit-identical to the saved one.
at::Tensor metric_values(const MetricsLog* m) {
  std::vector<double> v;
  if (m)
    for (const auto& r : m->rows()) {
      v.push_back(static_cast<double>(r.step));
      v.push_back(r.value);
    }
  return torch::tensor(v, torch::kDouble);
}

std::string metric_names(const MetricsLog* m) {
  std::string s;
  if (m)
    for (const auto& r : m->rows()) s += r.phase + '\n' + r.metric + '\n';
  return s;
}

MetricsLog metrics_from(const at::Tensor& values, const std::string& names, const std::string& file) {
  MetricsLog log;
  const auto v = values.contiguous();
  const double* d = v.data_ptr<double>();
  std::size_t pos = 0;
  for (std::int64_t i = 0; i + 1 < v.numel(); i += 2) {
    const auto a = names.find('\n', pos);
    const auto b = a == std::string::npos ? a : names.find('\n', a + 1);
    if (b == std::string::npos) throw BadInput("resume file '" + file + "': its metrics are truncated");
    log.add(static_cast<std::int64_t>(d[i]), names.substr(pos, a - pos), names.substr(a + 1, b - a - 1), d[i + 1]);
    pos = b + 1;
  }
  return log;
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
  if (tensor_bytes(phase_bytes) != phase) return std::nullopt;
  const auto h = header.contiguous();
  const auto n_tensors = static_cast<std::size_t>(h[2].item<double>());

  LoopState s;
  s.phase = phase;
  s.next_epoch = static_cast<int>(h[0].item<double>());
  s.complete = h[1].item<double>() != 0.0;
  at::Tensor scalars, gen_state, values, names;
  s.tensors.resize(n_tensors);
  nn::Checkpoint all = owner_;
  all.add("resume.scalars", scalars);
  all.add("resume.generator", gen_state);
  all.add("resume.metric_values", values);
  all.add("resume.metric_names", names);
  for (std::size_t i = 0; i < n_tensors; ++i) all.add("resume.tensor." + std::to_string(i), s.tensors[i]);
  all.from_bytes(bytes, file_.string());
  const auto sc = scalars.contiguous();
  s.scalars.assign(sc.data_ptr<double>(), sc.data_ptr<double>() + sc.numel());
  gen.set_state(gen_state);
  if (metrics) *metrics = metrics_from(values, tensor_bytes(names), file_.string());
  return s;
}

void FitResume::save(const LoopState& state, at::Generator& gen, const MetricsLog* metrics, bool force) {
  if (!force && now_s() - last_save_s_ < every_s_) return;
  at::Tensor phase_bytes = bytes_tensor(state.phase);
  at::Tensor header = torch::tensor(
      {static_cast<double>(state.next_epoch), state.complete ? 1.0 : 0.0, static_cast<double>(state.tensors.size())},
      torch::kDouble);
  at::Tensor scalars = torch::tensor(state.scalars, torch::kDouble);
  at::Tensor gen_state = gen.get_state();
  at::Tensor values = metric_values(metrics), names = bytes_tensor(metric_names(metrics));
  std::vector<at::Tensor> tensors = state.tensors;
  nn::Checkpoint all = owner_;
  all.add("resume.phase", phase_bytes);
  all.add("resume.header", header);
  all.add("resume.scalars", scalars);
  all.add("resume.generator", gen_state);
  all.add("resume.metric_values", values);
  all.add("resume.metric_names", names);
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
