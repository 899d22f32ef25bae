#include "ndrl/nn/checkpoint.hpp"

#include <torch/torch.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"

namespace ndrl::nn {

void copy_state(torch::nn::Module& dst, const torch::nn::Module& src) {
  torch::NoGradGuard no_grad;
  auto params = dst.named_parameters(/*recurse=*/true);
  auto buffers = dst.named_buffers(/*recurse=*/true);
  auto copy = [&](const std::string& name, const at::Tensor& from, torch::OrderedDict<std::string, at::Tensor>& into) {
    auto* to = into.find(name);
    if (!to) throw Error(ExitCode::failure, "copy_state: the target module has no '" + name + "'");
    if (to->sizes() != from.sizes())
      throw Error(ExitCode::failure, "copy_state: '" + name + "' has another shape in the target module");
    to->copy_(from);
  };
  for (const auto& p : src.named_parameters(true)) copy(p.key(), p.value(), params);
  for (const auto& b : src.named_buffers(true)) copy(b.key(), b.value(), buffers);
}

void Checkpoint::add(const std::string& name, torch::nn::Module& module) { modules_[name] = &module; }
void Checkpoint::add(const std::string& name, torch::optim::Optimizer& optimizer) { optimizers_[name] = &optimizer; }
void Checkpoint::add(const std::string& name, at::Tensor& tensor) { tensors_[name] = &tensor; }
void Checkpoint::add_optional(const std::string& name, at::Tensor& tensor) { optional_tensors_[name] = &tensor; }
void Checkpoint::add(const std::string& name, std::int64_t& value) { counters_[name] = &value; }
void Checkpoint::add(const std::string& name, double& value) { doubles_[name] = &value; }
void Checkpoint::add(const std::string& name, std::string& text) { texts_[name] = &text; }
void Checkpoint::add_optional(const std::string& name, std::string& text) { optional_texts_[name] = &text; }

void Checkpoint::write_to(std::ostream& out) const {
  torch::serialize::OutputArchive archive;
  for (const auto& [name, module] : modules_) {
    torch::serialize::OutputArchive sub;
    module->save(sub);
    archive.write("module." + name, sub);
  }
  for (const auto& [name, optimizer] : optimizers_) {
    torch::serialize::OutputArchive sub;
    optimizer->save(sub);
    archive.write("optimizer." + name, sub);
  }
  for (const auto& [name, tensor] : tensors_) archive.write("tensor." + name, *tensor);
  for (const auto& [name, tensor] : optional_tensors_)
    if (tensor->defined()) archive.write("tensor." + name, *tensor);
  for (const auto& [name, value] : counters_) archive.write("tensor." + name, torch::tensor(*value, torch::kLong));
  for (const auto& [name, value] : doubles_) archive.write("tensor." + name, torch::tensor(*value, torch::kDouble));
  for (const auto& [name, text] : texts_) archive.write("tensor." + name, bytes_tensor(*text));
  for (const auto& [name, text] : optional_texts_) archive.write("tensor." + name, bytes_tensor(*text));
  archive.save_to(out);
}

std::string Checkpoint::to_bytes() const {
  std::ostringstream out;
  write_to(out);
  return out.str();
}

void Checkpoint::from_bytes(const std::string& bytes, const std::string& source) {
  std::istringstream in(bytes);
  read_from(in, source);
}

void Checkpoint::read_from(std::istream& in, const std::string& source) {
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(in);
    torch::NoGradGuard no_grad;
    for (const auto& [name, module] : modules_) {
      torch::serialize::InputArchive sub;
      archive.read("module." + name, sub);
      module->load(sub);
    }
    for (const auto& [name, optimizer] : optimizers_) {
      torch::serialize::InputArchive sub;
      archive.read("optimizer." + name, sub);
      optimizer->load(sub);
    }
    for (const auto& [name, tensor] : tensors_) {
      at::Tensor value;
      archive.read("tensor." + name, value);
      *tensor = value;
    }
    for (const auto& [name, tensor] : optional_tensors_) {
      at::Tensor value;
      *tensor = archive.try_read("tensor." + name, value) ? value : at::Tensor();
    }
    const auto scalar = [&](const std::string& name, c10::ScalarType type) {
      at::Tensor value;
      archive.read("tensor." + name, value);
      if (value.numel() != 1 || value.scalar_type() != type)
        throw BadInput("checkpoint '" + source + "': entry '" + name + "' is not one " + c10::toString(type));
      return value;
    };
    for (const auto& [name, value] : counters_) *value = scalar(name, at::kLong).item<std::int64_t>();
    for (const auto& [name, value] : doubles_) *value = scalar(name, at::kDouble).item<double>();
    for (const auto& [name, text] : texts_) {
      at::Tensor value;
      archive.read("tensor." + name, value);
      *text = tensor_bytes(value);
    }
    for (const auto& [name, text] : optional_texts_) {
      at::Tensor value;
      if (archive.try_read("tensor." + name, value)) *text = tensor_bytes(value);
    }
  } catch (const c10::Error& e) {
    std::string what = e.what_without_backtrace();
    if (const auto nl = what.find('\n'); nl != std::string::npos) what.resize(nl);
    throw BadInput("checkpoint '" + source + "' is truncated, corrupt or of another model: " + what);
  }
}

// Streamed to and from the file: the archive writes each tensor's storage as it goes and reads
// each one when asked, so a checkpoint of MBPO's model pool (GBs) is never held whole in memory
// beside the tensors it holds.
void Checkpoint::save(const std::filesystem::path& path) const {
  write_file_atomic(path, [this](std::ostream& out) { write_to(out); });
}

void Checkpoint::load(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadInput("file '" + path.string() + "' cannot be read");
  read_from(in, path.string());
}

at::Tensor bytes_tensor(const std::string& text) {
  auto t = torch::empty({static_cast<std::int64_t>(text.size())}, torch::kUInt8);
  if (!text.empty()) std::memcpy(t.data_ptr<std::uint8_t>(), text.data(), text.size());
  return t;
}

std::string tensor_bytes(const at::Tensor& bytes) {
  const auto c = bytes.contiguous();
  return {reinterpret_cast<const char*>(c.data_ptr<std::uint8_t>()), static_cast<std::size_t>(c.numel())};
}

MetricsTensors::MetricsTensors(const MetricsLog& log) {
  std::vector<double> v;
  std::string s;
  for (const auto& r : log.rows()) {
    v.push_back(static_cast<double>(r.step));
    v.push_back(r.value);
    s += r.phase + '\n' + r.metric + '\n';
  }
  values = torch::tensor(v, torch::kDouble);
  names = bytes_tensor(s);
}

void MetricsTensors::add_to(Checkpoint& checkpoint, const std::string& prefix, bool optional) {
  if (optional) {
    checkpoint.add_optional(prefix + "values", values);
    checkpoint.add_optional(prefix + "names", names);
  } else {
    checkpoint.add(prefix + "values", values);
    checkpoint.add(prefix + "names", names);
  }
}

MetricsLog MetricsTensors::log(const std::string& source) const {
  MetricsLog log;
  const auto v = values.contiguous();
  const double* d = v.data_ptr<double>();
  const std::string text = tensor_bytes(names);
  std::size_t pos = 0;
  for (std::int64_t i = 0; i + 1 < v.numel(); i += 2) {
    const auto a = text.find('\n', pos);
    const auto b = a == std::string::npos ? a : text.find('\n', a + 1);
    if (b == std::string::npos) throw BadInput("checkpoint '" + source + "': its metrics are truncated");
    log.add(static_cast<std::int64_t>(d[i]), text.substr(pos, a - pos), text.substr(a + 1, b - a - 1), d[i + 1]);
    pos = b + 1;
  }
  return log;
}

}  // namespace ndrl::nn
