#include "ndrl/nn/checkpoint.hpp"

#include <torch/torch.h>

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

std::string Checkpoint::to_bytes() const {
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
  std::ostringstream out;
  archive.save_to(out);
  return out.str();
}

void Checkpoint::from_bytes(const std::string& bytes, const std::string& source) {
  try {
    std::istringstream in(bytes);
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
  } catch (const c10::Error& e) {
    std::string what = e.what_without_backtrace();
    if (const auto nl = what.find('\n'); nl != std::string::npos) what.resize(nl);
    throw BadInput("checkpoint '" + source + "' is truncated, corrupt or of another model: " + what);
  }
}

void Checkpoint::save(const std::filesystem::path& path) const { write_file_atomic(path, to_bytes()); }

void Checkpoint::load(const std::filesystem::path& path) { from_bytes(read_file(path), path.string()); }

}  // namespace ndrl::nn
