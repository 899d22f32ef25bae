// Checkpoints: named modules, optimizers and tensors in one file, written atomically and read
// back exactly (same bits). A missing, truncated or mismatched file is BadInput naming it.
#pragma once

#include <ATen/core/Tensor.h>
#include <torch/nn/module.h>
#include <torch/optim/optimizer.h>

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <map>
#include <string>

#include "ndrl/core/metrics.hpp"

namespace ndrl::nn {

// Copies every parameter and buffer of `src` into the same-named one of `dst` (which must have
// at least those names, with the same shapes): a source model as the start of a target model.
void copy_state(torch::nn::Module& dst, const torch::nn::Module& src);

class Checkpoint {
 public:
  // Registers what to save and restore; the objects must outlive save()/load().
  void add(const std::string& name, torch::nn::Module& module);
  void add(const std::string& name, torch::optim::Optimizer& optimizer);
  void add(const std::string& name, at::Tensor& tensor);
  // A tensor that files of older builds lack: restored when the file has it, else left undefined.
  void add_optional(const std::string& name, at::Tensor& tensor);
  // Counters, exact doubles and texts, each under its own name (as a 0-d int64 or float64
  // tensor, or as bytes).
  void add(const std::string& name, std::int64_t& value);
  void add(const std::string& name, double& value);
  void add(const std::string& name, std::string& text);
  // A text that files of older builds lack: restored when the file has it, else left as it is.
  void add_optional(const std::string& name, std::string& text);

  // save and load stream the file (atomically written); to_bytes and from_bytes hold it in memory.
  void save(const std::filesystem::path& path) const;
  void load(const std::filesystem::path& path);
  std::string to_bytes() const;
  void from_bytes(const std::string& bytes, const std::string& source = "<memory>");
  void write_to(std::ostream& out) const;
  // BadInput naming `source` if the stream is truncated, corrupt or lacks an entry.
  void read_from(std::istream& in, const std::string& source);

 private:
  std::map<std::string, torch::nn::Module*> modules_;
  std::map<std::string, torch::optim::Optimizer*> optimizers_;
  std::map<std::string, at::Tensor*> tensors_;
  std::map<std::string, at::Tensor*> optional_tensors_;
  std::map<std::string, std::int64_t*> counters_;
  std::map<std::string, double*> doubles_;
  std::map<std::string, std::string*> texts_, optional_texts_;
};

// Text as a uint8 tensor, and back.
at::Tensor bytes_tensor(const std::string& text);
std::string tensor_bytes(const at::Tensor& bytes);

// A metrics log as two checkpoint tensors, "<prefix>values" ((step, value) pairs as exact
// doubles) and "<prefix>names" (phase and metric, a line each), so that the log read back is
// bit-identical to the one saved.
struct MetricsTensors {
  MetricsTensors() = default;
  explicit MetricsTensors(const MetricsLog& log);
  // Registers both, to save or to load (optional: a file may lack them).
  void add_to(Checkpoint& checkpoint, const std::string& prefix, bool optional = false);
  bool present() const { return values.defined(); }
  // The log; BadInput naming `source` when the names run short.
  MetricsLog log(const std::string& source) const;

  at::Tensor values, names;
};

}  // namespace ndrl::nn
