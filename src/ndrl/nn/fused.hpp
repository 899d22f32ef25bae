// Fused inference for chains of dense layers: every layer one oneDNN matmul primitive with its
// bias and activation fused as post-ops, weights reordered once into the kernel's own layout
// (packed), one primitive set per batch size, and the intermediate activations and scratch memory
// of all of them in one workspace per worker slot, grown to the largest batch run. Used by
// nn::Mlp whenever no gradient is recorded (planning, evaluation, rollouts in a model, target
// values), so that the planner's candidate rollouts run at the CPU's matrix-product rate rather
// than at that of LibTorch's layer-by-layer glue.
//
// Precision: float32 everywhere, unless an InferenceScope asks for bf16, in which case weights
// and activations are bf16 and every product accumulates in float32 (the final output is float32).
#pragma once

#include <ATen/core/Tensor.h>

#include <cstdint>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "ndrl/nn/mlp.hpp"

namespace ndrl::nn {

enum class Precision { f32, bf16 };
inline constexpr std::array<std::pair<Precision, const char*>, 2> enum_names(Precision) {
  return {{{Precision::f32, "f32"}, {Precision::bf16, "bf16"}}};
}
// "f32" or "bf16"; anything else is a BadInput naming `field`.
Precision parse_precision(const std::string& name, const std::string& field);
const char* precision_name(Precision p);

// Whether fused layers run at all: the GEMM backend is oneDNN (core/gemm.hpp; NDRL_GEMM=openblas
// turns them off along with it) and NDRL_FUSED is not 0.
bool fused_inference_enabled();
// Whether a forward on `x` takes the fused path: no gradient is recorded, x is a CPU float32
// tensor and fused layers are enabled. Every fused network asks this one question.
bool runs_fused(const at::Tensor& x);
// Whether oneDNN runs bf16 products natively on this CPU (AVX512_BF16 or newer).
bool cpu_runs_bf16();
// Throws BadInput naming `field` when bf16 is asked for where it would not run natively.
void require_precision_supported(Precision p, const std::string& field);

// While alive, on this thread: the weights of every network do not change (a plan, a batch of
// rollouts), so each fused network checks its weights against its packed copy once per scope
// instead of once per call; and fused layers run at `precision`. Scopes nest; the innermost wins.
class InferenceScope {
 public:
  explicit InferenceScope(Precision precision = Precision::f32);
  // The same scope on another thread (the workers of a parallel plan): `shared_id` is the
  // parent's id(), so that each network is still checked once for all of them.
  InferenceScope(Precision precision, std::uint64_t shared_id);
  ~InferenceScope();
  InferenceScope(const InferenceScope&) = delete;
  InferenceScope& operator=(const InferenceScope&) = delete;

  static Precision precision();  // f32 outside every scope
  static std::uint64_t id();     // 0 outside every scope, unique per scope otherwise

 private:
  Precision previous_precision_;
  std::uint64_t previous_id_;
};

// One dense layer: y = act(x W^T + b). weight [out, in] (or [in, out] with in_out set, as the
// batched ensembles store theirs), bias [out], both float32.
struct DenseLayer {
  at::Tensor weight;
  at::Tensor bias;
  Activation activation = Activation::none;
  bool in_out = false;
};

// Thread-safe: threads may call one FusedMlp at once (each worker of a parallel region runs on
// buffers of its own).
class FusedMlp {
 public:
  FusedMlp();
  ~FusedMlp();
  FusedMlp(const FusedMlp&) = delete;
  FusedMlp& operator=(const FusedMlp&) = delete;

  // x [M, in] float32 (any strides) -> a new [M, out] float32 tensor. The layers are those of
  // the previous call or new ones: their values are compared with the packed copy (once per
  // InferenceScope) and repacked when any differs.
  at::Tensor forward(const std::vector<DenseLayer>& layers, const at::Tensor& x);

  // How many times the weights were packed (tests: once per weight change).
  std::int64_t packs() const;
  // How many batch-size plans (one primitive per layer each) were built (tests).
  std::int64_t plans_built() const;
  // Bytes held for intermediate activations and scratch memory, over every worker slot (tests).
  std::int64_t workspace_bytes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// y = x W^T + b of one LibTorch Linear layer: through `fused` (packed once per weight change,
// bias fused) where runs_fused(x) and x is [M, in]; LibTorch's own forward otherwise (training).
at::Tensor linear(FusedMlp& fused, torch::nn::Linear& layer, const at::Tensor& x);

// Seconds per [m, k] x [k, n] product as one oneDNN matmul primitive with packed weights and no
// post-ops, at `precision` (bf16 inputs, float32 output): the best rate this library reaches at
// that shape, the yardstick of the benches. `clock` gives seconds (wall or CPU time); the product
// is repeated for at least `budget_s` of it.
double packed_matmul_seconds(std::int64_t m, std::int64_t k, std::int64_t n, Precision precision,
                             double (*clock)(), double budget_s = 0.05);

}  // namespace ndrl::nn
