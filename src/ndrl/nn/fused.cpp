#include "ndrl/nn/fused.hpp"

#include <ATen/ATen.h>
#include <ATen/Parallel.h>
#include <c10/core/InferenceMode.h>
#include <dnnl.hpp>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <tuple>
#include <utility>

#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/gemm.hpp"

namespace ndrl::nn {

Precision parse_precision(const std::string& name, const std::string& field) { return parse_enum<Precision>(field, name); }

const char* precision_name(Precision p) { return enum_name(p); }

bool fused_inference_enabled() {
  static const bool enabled = [] {
    const char* v = std::getenv("NDRL_FUSED");
    if (v && std::string(v) == "0") return false;
    return gemm::backend().backend == gemm::Backend::onednn;
  }();
  return enabled;
}

bool runs_fused(const at::Tensor& x) {
  return !at::GradMode::is_enabled() && x.is_cpu() && x.scalar_type() == at::kFloat && fused_inference_enabled();
}

bool cpu_runs_bf16() {
  static const bool native = dnnl::get_effective_cpu_isa() >= dnnl::cpu_isa::avx512_core_bf16;
  return native;
}

void require_precision_supported(Precision p, const std::string& field) {
  if (p != Precision::bf16) return;
  if (!cpu_runs_bf16())
    throw BadInput(field + "='bf16': this CPU has no native bf16 products (AVX512_BF16); use f32");
  if (!fused_inference_enabled())
    throw BadInput(field + "='bf16': needs the oneDNN backend (NDRL_GEMM is openblas or NDRL_FUSED=0); use f32");
}

namespace {
thread_local Precision t_precision = Precision::f32;
thread_local std::uint64_t t_scope = 0;
std::atomic<std::uint64_t> g_next_scope{1};

dnnl::engine& engine() {
  static dnnl::engine e(dnnl::engine::kind::cpu, 0);
  return e;
}

// A stream is not to be shared between threads.
dnnl::stream& stream() {
  thread_local dnnl::stream s(engine());
  return s;
}

using dt = dnnl::memory::data_type;
using tag = dnnl::memory::format_tag;
using dims = dnnl::memory::dims;

void append_activation(dnnl::post_ops& ops, Activation a) {
  switch (a) {
    case Activation::none: return;
    case Activation::relu: ops.append_eltwise(1.0f, dnnl::algorithm::eltwise_relu, 0.0f, 0.0f); return;
    case Activation::leaky_relu: ops.append_eltwise(1.0f, dnnl::algorithm::eltwise_relu, 0.2f, 0.0f); return;
    case Activation::tanh: ops.append_eltwise(1.0f, dnnl::algorithm::eltwise_tanh, 0.0f, 0.0f); return;
    case Activation::silu: ops.append_eltwise(1.0f, dnnl::algorithm::eltwise_swish, 1.0f, 0.0f); return;
  }
}

bool same_bytes(const at::Tensor& a, const at::Tensor& b) {
  return a.sizes() == b.sizes() && a.is_contiguous() && a.scalar_type() == at::kFloat && std::memcmp(a.data_ptr(), b.data_ptr(), a.numel() * sizeof(float)) == 0;
}

// One layer at one batch size and precision.
struct LayerPlan {
  dnnl::matmul matmul;
  dnnl::memory weights;  // packed, owned by oneDNN
  dnnl::memory user_weights;  // over the float32 copy of the weights
  dnnl::reorder pack;         // user_weights -> weights
  dnnl::memory bias;     // float32 [1, out], over the packed copy's bias
  dnnl::memory src, dst; // handles set per call
};

// Every layer at one batch size and precision. Its memory (the hidden layers' outputs, the bf16
// input, the scratchpad) is its worker slot's Workspace, laid out as [hidden A | hidden B | input |
// scratch]: layer i writes hidden (i % 2) and reads the other, so two regions serve any depth.
struct Plan {
  std::vector<LayerPlan> layers;
  dnnl::reorder to_bf16;  // the float32 input into `input` (bf16 only)
  dnnl::memory input_f32, input;  // handles set per call
  dnnl::memory scratchpad;        // handle set per call
  std::size_t hidden_bytes = 0, input_bytes = 0, scratch_bytes = 0;  // each a multiple of kAlign
  std::size_t workspace_bytes() const { return 2 * hidden_bytes + input_bytes + scratch_bytes; }
};

constexpr std::size_t kAlign = 4096;
std::size_t aligned(std::size_t bytes) { return (bytes + kAlign - 1) / kAlign * kAlign; }

// One worker slot's memory for every plan of that slot, grown to the largest plan run on it and
// kept: the plans of many batch sizes (a rollout's batch shrinks every step, a holdout set ends in
// a new remainder every refit) then cost their primitives alone, not a set of buffers each.
struct Workspace {
  at::Tensor bytes;
  char* base(std::size_t needed) {
    if (!bytes.defined() || static_cast<std::size_t>(bytes.numel()) < needed + kAlign) {
      const std::size_t have = bytes.defined() ? static_cast<std::size_t>(bytes.numel()) : 0;
      bytes = at::Tensor();  // the old one goes first
      bytes = at::empty({static_cast<std::int64_t>(std::max(needed + kAlign, have + have / 4))}, at::kByte);
    }
    const auto address = reinterpret_cast<std::uintptr_t>(bytes.data_ptr());
    return reinterpret_cast<char*>((address + kAlign - 1) / kAlign * kAlign);
  }
};
}  // namespace

struct FusedMlp::Impl {
  std::vector<at::Tensor> weights, biases;  // float32 copies of what is packed
  std::vector<Activation> activations;
  std::vector<bool> in_out;
  std::int64_t in_of(std::size_t i) const { return weights[i].size(in_out[i] ? 0 : 1); }
  std::int64_t out_of(std::size_t i) const { return weights[i].size(in_out[i] ? 1 : 0); }
  // Per batch size, precision, thread count and worker slot (at::get_thread_num(): each thread of
  // a parallel region sets the memory handles of plans of its own and runs them on its slot's
  // workspace; the packed weights are read-only once built).
  std::map<std::tuple<std::int64_t, Precision, int, int>, Plan> plans;
  std::map<int, Workspace> workspaces;  // per worker slot; a node stays put while others are added
  std::uint64_t verified_scope = 0;
  std::int64_t packs = 0;
  std::int64_t plans_built = 0;
  std::mutex mutex;  // guards the above; held while checking, packing and finding a plan

  bool fresh(const std::vector<DenseLayer>& layers) const {
    if (layers.size() != weights.size()) return false;
    for (std::size_t i = 0; i < layers.size(); ++i)
      if (layers[i].activation != activations[i] || layers[i].in_out != in_out[i] || !same_bytes(layers[i].weight, weights[i]) ||
          !same_bytes(layers[i].bias, biases[i]))
        return false;
    return true;
  }

  // Same layer count, shapes, activations and layouts: the plans (primitives and buffers) stay.
  bool same_structure(const std::vector<DenseLayer>& layers) const {
    if (layers.size() != weights.size()) return false;
    for (std::size_t i = 0; i < layers.size(); ++i)
      if (layers[i].activation != activations[i] || layers[i].in_out != in_out[i] ||
          layers[i].weight.sizes() != weights[i].sizes() || layers[i].bias.sizes() != biases[i].sizes() ||
          layers[i].weight.scalar_type() != at::kFloat || layers[i].bias.scalar_type() != at::kFloat)
        return false;
    return true;
  }

  // New weights of the same structure (every optimiser step of a network used without gradients
  // in training, such as the SAC target critic): copied in place and repacked into every plan's
  // packed weights, without building any primitive anew.
  void refresh(const std::vector<DenseLayer>& layers) {
    // The copies may have been made inside an InferenceMode (a plan): then only there may they
    // be written.
    c10::InferenceMode inference;
    for (std::size_t i = 0; i < layers.size(); ++i) {
      weights[i].copy_(layers[i].weight.detach());
      biases[i].copy_(layers[i].bias.detach());
    }
    for (auto& [key, plan] : plans)
      for (auto& layer : plan.layers) layer.pack.execute(stream(), layer.user_weights, layer.weights);
    stream().wait();
    ++packs;
  }

  void copy(const std::vector<DenseLayer>& layers) {
    weights.clear();
    biases.clear();
    activations.clear();
    in_out.clear();
    for (const auto& l : layers) {
      if (l.weight.dim() != 2 || l.bias.dim() != 1 || l.weight.size(l.in_out ? 1 : 0) != l.bias.size(0) ||
          l.weight.scalar_type() != at::kFloat || l.bias.scalar_type() != at::kFloat)
        throw Error(ExitCode::failure, "fused layers: weight [out, in] and bias [out] of float32 expected");
      weights.push_back(l.weight.detach().contiguous().clone());
      biases.push_back(l.bias.detach().contiguous().clone());
      activations.push_back(l.activation);
      in_out.push_back(l.in_out);
    }
    for (std::size_t i = 1; i < weights.size(); ++i)
      if (in_of(i) != out_of(i - 1))
        throw Error(ExitCode::failure, "fused layers: layer widths do not chain");
    plans.clear();
    ++packs;
  }

  Plan build(std::int64_t m, Precision precision) const {
    const dt act_type = precision == Precision::bf16 ? dt::bf16 : dt::f32;
    Plan plan;
    std::size_t scratch_bytes = 0, widest_hidden = 0;
    const std::size_t element = precision == Precision::bf16 ? 2 : 4;
    for (std::size_t i = 0; i < weights.size(); ++i) {
      const std::int64_t in = in_of(i), out = out_of(i);
      const bool last = i + 1 == weights.size();
      const dnnl::memory::desc src_md({m, in}, act_type, tag::ab);
      const dnnl::memory::desc wei_any({in, out}, act_type, tag::any);
      const dnnl::memory::desc bias_md({1, out}, dt::f32, tag::ab);
      const dnnl::memory::desc dst_md({m, out}, last ? dt::f32 : act_type, tag::ab);
      dnnl::post_ops ops;
      append_activation(ops, activations[i]);
      dnnl::primitive_attr attr;
      attr.set_post_ops(ops);
      attr.set_scratchpad_mode(dnnl::scratchpad_mode::user);
      const dnnl::matmul::primitive_desc pd(dnnl::matmul::desc(src_md, wei_any, bias_md, dst_md), attr, engine());
      LayerPlan layer;
      layer.matmul = dnnl::matmul(pd);
      // The user's weight [out, in] row-major is [in, out] with strides (1, in): tag ba.
      layer.user_weights = dnnl::memory({{in, out}, dt::f32, in_out[i] ? tag::ab : tag::ba}, engine(), weights[i].data_ptr());
      layer.weights = dnnl::memory(pd.weights_desc(), engine());
      layer.pack = dnnl::reorder(layer.user_weights, layer.weights);
      layer.pack.execute(stream(), layer.user_weights, layer.weights);
      layer.bias = dnnl::memory(bias_md, engine(), biases[i].data_ptr());
      layer.src = dnnl::memory(src_md, engine(), DNNL_MEMORY_NONE);
      layer.dst = dnnl::memory(dst_md, engine(), DNNL_MEMORY_NONE);
      if (!last) widest_hidden = std::max(widest_hidden, static_cast<std::size_t>(out));
      scratch_bytes = std::max(scratch_bytes, pd.scratchpad_desc().get_size());
      plan.layers.push_back(std::move(layer));
    }
    const std::int64_t in = in_of(0);
    if (precision == Precision::bf16) {
      plan.input_f32 = dnnl::memory({{m, in}, dt::f32, tag::ab}, engine(), DNNL_MEMORY_NONE);
      plan.input = dnnl::memory({{m, in}, dt::bf16, tag::ab}, engine(), DNNL_MEMORY_NONE);
      plan.to_bf16 = dnnl::reorder(plan.input_f32, plan.input);
      plan.input_bytes = aligned(static_cast<std::size_t>(m * in) * 2);
    }
    plan.hidden_bytes = aligned(static_cast<std::size_t>(m) * widest_hidden * element);
    plan.scratch_bytes = aligned(scratch_bytes + 1);
    plan.scratchpad = dnnl::memory({{static_cast<std::int64_t>(scratch_bytes)}, dt::u8, tag::a}, engine(), DNNL_MEMORY_NONE);
    stream().wait();
    return plan;
  }
};

FusedMlp::FusedMlp() : impl_(std::make_unique<Impl>()) {}
FusedMlp::~FusedMlp() = default;

std::int64_t FusedMlp::packs() const { return impl_->packs; }
std::int64_t FusedMlp::plans_built() const { return impl_->plans_built; }
std::int64_t FusedMlp::workspace_bytes() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::int64_t total = 0;
  for (const auto& [slot, w] : impl_->workspaces)
    if (w.bytes.defined()) total += w.bytes.numel();
  return total;
}

at::Tensor FusedMlp::forward(const std::vector<DenseLayer>& layers, const at::Tensor& x) {
  Impl& im = *impl_;
  Plan* found = nullptr;
  char* base = nullptr;  // the slot's workspace, laid out as Plan says
  std::int64_t out_width = 0;
  const std::int64_t m = x.size(0);
  const Precision precision = InferenceScope::precision();
  {
    std::lock_guard<std::mutex> lock(im.mutex);
    const std::uint64_t scope = InferenceScope::id();
    if (scope == 0 || scope != im.verified_scope) {
      if (!im.fresh(layers)) {
        // Not inside a parallel region, where another worker may be running on a plan.
        if (im.same_structure(layers) && !at::in_parallel_region())
          im.refresh(layers);
        else
          im.copy(layers);
      }
      im.verified_scope = scope;
    }
    if (x.dim() != 2 || x.size(1) != im.in_of(0) || x.scalar_type() != at::kFloat)
      throw Error(ExitCode::failure, "fused layers: input [M, " + std::to_string(im.in_of(0)) +
                                         "] of float32 expected, got " + c10::str(x.sizes()));
    out_width = im.out_of(im.weights.size() - 1);
    if (m == 0) return at::empty({0, out_width}, at::kFloat);
    // oneDNN sizes its work split for the threads there are when a primitive is made.
    const auto key = std::make_tuple(m, precision, at::get_num_threads(), at::get_thread_num());
    auto it = im.plans.find(key);
    if (it == im.plans.end()) {
      // Batch sizes come and go (evaluation, training). Not inside a parallel region, where
      // another worker may be running on its plan.
      if (im.plans.size() >= 32 && !at::in_parallel_region()) im.plans.clear();
      it = im.plans.emplace(key, im.build(m, precision)).first;
      ++im.plans_built;
    }
    found = &it->second;
    base = im.workspaces[std::get<3>(key)].base(found->workspace_bytes());
  }
  Plan& plan = *found;
  char* const hidden[2] = {base, base + plan.hidden_bytes};
  const at::Tensor input = x.contiguous();
  auto& s = stream();
  void* src = input.data_ptr();
  if (precision == Precision::bf16) {
    plan.input_f32.set_data_handle(src);
    plan.input.set_data_handle(base + 2 * plan.hidden_bytes);
    plan.to_bf16.execute(s, plan.input_f32, plan.input);
    src = plan.input.get_data_handle();
  }
  plan.scratchpad.set_data_handle(base + 2 * plan.hidden_bytes + plan.input_bytes);
  at::Tensor out = at::empty({m, out_width}, at::kFloat);
  for (std::size_t i = 0; i < plan.layers.size(); ++i) {
    LayerPlan& l = plan.layers[i];
    void* dst = i + 1 < plan.layers.size() ? static_cast<void*>(hidden[i % 2]) : out.data_ptr();
    l.src.set_data_handle(src);
    l.dst.set_data_handle(dst);
    l.matmul.execute(s, {{DNNL_ARG_SRC, l.src},
                         {DNNL_ARG_WEIGHTS, l.weights},
                         {DNNL_ARG_BIAS, l.bias},
                         {DNNL_ARG_DST, l.dst},
                         {DNNL_ARG_SCRATCHPAD, plan.scratchpad}});
    src = dst;
  }
  s.wait();
  return out;
}

at::Tensor linear(FusedMlp& fused, torch::nn::Linear& layer, const at::Tensor& x) {
  if (x.dim() == 2 && runs_fused(x)) return fused.forward({{layer->weight, layer->bias, Activation::none}}, x);
  return layer->forward(x);
}

double packed_matmul_seconds(std::int64_t m, std::int64_t k, std::int64_t n, Precision precision,
                             double (*clock)(), double budget_s) {
  const dt type = precision == Precision::bf16 ? dt::bf16 : dt::f32;
  const dnnl::memory::desc src_md({m, k}, type, tag::ab), dst_md({m, n}, dt::f32, tag::ab);
  const dnnl::matmul::primitive_desc pd(dnnl::matmul::desc(src_md, {{k, n}, type, tag::any}, dst_md), engine());
  const dnnl::matmul matmul(pd);
  dnnl::memory src(src_md, engine()), weights(pd.weights_desc(), engine()), dst(dst_md, engine());
  std::memset(src.get_data_handle(), 0, src_md.get_size());  // zeros: no denormals, no NaNs
  std::memset(weights.get_data_handle(), 0, pd.weights_desc().get_size());
  auto& s = stream();
  const auto once = [&] {
    matmul.execute(s, {{DNNL_ARG_SRC, src}, {DNNL_ARG_WEIGHTS, weights}, {DNNL_ARG_DST, dst}});
    s.wait();
  };
  return 1.0 / gemm::calls_per_second(once, budget_s, clock);
}

InferenceScope::InferenceScope(Precision precision) : InferenceScope(precision, g_next_scope.fetch_add(1)) {}

InferenceScope::InferenceScope(Precision precision, std::uint64_t shared_id)
    : previous_precision_(t_precision), previous_id_(t_scope) {
  t_precision = precision;
  t_scope = shared_id;
}

InferenceScope::~InferenceScope() {
  t_precision = previous_precision_;
  t_scope = previous_id_;
}

Precision InferenceScope::precision() { return t_precision; }
std::uint64_t InferenceScope::id() { return t_scope; }

}  // namespace ndrl::nn
