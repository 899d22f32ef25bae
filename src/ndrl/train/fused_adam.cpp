#include "ndrl/train/fused_adam.hpp"

#include <immintrin.h>
#include <torch/torch.h>

#include <cmath>
#include <string>
#include <tuple>
#include <unordered_map>

#include "ndrl/core/error.hpp"

namespace ndrl::train {
namespace {

struct Coefficients {
  float b1, one_minus_b1, b2, one_minus_b2, inv_sqrt_bc2, eps, neg_step_size, weight_decay;
};

Coefficients coefficients(std::int64_t step, const torch::optim::AdamOptions& options, double extra_decay) {
  const double beta1 = std::get<0>(options.betas()), beta2 = std::get<1>(options.betas());
  const double bc1 = 1.0 - std::pow(beta1, static_cast<double>(step));
  const double bc2 = 1.0 - std::pow(beta2, static_cast<double>(step));
  return {static_cast<float>(beta1),
          static_cast<float>(1.0 - beta1),
          static_cast<float>(beta2),
          static_cast<float>(1.0 - beta2),
          static_cast<float>(1.0 / std::sqrt(bc2)),
          static_cast<float>(options.eps()),
          static_cast<float>(-options.lr() / bc1),
          static_cast<float>(options.weight_decay() + extra_decay)};
}

// Per element: g' = g + wd p; m = b1 m + (1 - b1) g'; v = b2 v + (1 - b2) g'^2;
// p = p - step_size m / (sqrt(v) / sqrt(bc2) + eps). Each mul-add is one rounding (FMA), and
// no product meets a plain add, so the compiler has nothing to contract. Returns sum(p^2) of the
// parameter before the update, accumulated in double.
// GCC 12's AVX-512 headers pass _mm512_undefined_*() as the unused source of their unmasked
// intrinsics, which its own -Wmaybe-uninitialized then reports: nothing here is uninitialised.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
__attribute__((target("avx512f"))) double kernel_avx512(float* p, const float* g, float* m, float* v, std::int64_t n,
                                                        const Coefficients& c) {
  const __m512 b1 = _mm512_set1_ps(c.b1), omb1 = _mm512_set1_ps(c.one_minus_b1);
  const __m512 b2 = _mm512_set1_ps(c.b2), omb2 = _mm512_set1_ps(c.one_minus_b2);
  const __m512 inv = _mm512_set1_ps(c.inv_sqrt_bc2), eps = _mm512_set1_ps(c.eps);
  const __m512 neg_step = _mm512_set1_ps(c.neg_step_size), wd = _mm512_set1_ps(c.weight_decay);
  const bool decay = c.weight_decay != 0.0f;
  __m512d sq_lo = _mm512_setzero_pd(), sq_hi = _mm512_setzero_pd();
  for (std::int64_t i = 0; i < n; i += 16) {
    const std::int64_t left = n - i;
    const __mmask16 k = left >= 16 ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>((1u << left) - 1u);
    __m512 pv = _mm512_maskz_loadu_ps(k, p + i);
    __m512 gv = _mm512_maskz_loadu_ps(k, g + i);
    const __m512d p_lo = _mm512_cvtps_pd(_mm512_castps512_ps256(pv));
    const __m512d p_hi = _mm512_cvtps_pd(_mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(pv), 1)));
    sq_lo = _mm512_fmadd_pd(p_lo, p_lo, sq_lo);  // masked-off lanes loaded as 0
    sq_hi = _mm512_fmadd_pd(p_hi, p_hi, sq_hi);
    if (decay) gv = _mm512_fmadd_ps(wd, pv, gv);
    __m512 mv = _mm512_maskz_loadu_ps(k, m + i);
    __m512 vv = _mm512_maskz_loadu_ps(k, v + i);
    mv = _mm512_fmadd_ps(omb1, gv, _mm512_mul_ps(b1, mv));
    vv = _mm512_fmadd_ps(omb2, _mm512_mul_ps(gv, gv), _mm512_mul_ps(b2, vv));
    const __m512 denom = _mm512_fmadd_ps(_mm512_sqrt_ps(vv), inv, eps);
    pv = _mm512_fmadd_ps(neg_step, _mm512_div_ps(mv, denom), pv);
    _mm512_mask_storeu_ps(p + i, k, pv);
    _mm512_mask_storeu_ps(m + i, k, mv);
    _mm512_mask_storeu_ps(v + i, k, vv);
  }
  return _mm512_reduce_add_pd(_mm512_add_pd(sq_lo, sq_hi));
}
#pragma GCC diagnostic pop

bool fusable(const at::Tensor& t) {
  return t.defined() && t.device().is_cpu() && t.scalar_type() == at::kFloat && t.is_contiguous() && !t.is_sparse();
}

}  // namespace

bool fused_adam_supported() {
  static const bool supported = __builtin_cpu_supports("avx512f");
  return supported;
}

double fused_adam_kernel(float* p, const float* g, float* m, float* v, std::int64_t n, std::int64_t step,
                         const torch::optim::AdamOptions& options, double extra_decay) {
  if (!fused_adam_supported()) throw Error(ExitCode::failure, "fused Adam: this CPU has no AVX-512F");
  return kernel_avx512(p, g, m, v, n, coefficients(step, options, extra_decay));
}

std::vector<double> fused_adam_step(torch::optim::Adam& optimizer, const std::vector<ParamDecay>& decay) {
  std::vector<double> sum_sq(decay.size(), 0.0);
  std::unordered_map<const c10::TensorImpl*, std::size_t> decay_of;
  for (std::size_t i = 0; i < decay.size(); ++i) {
    const auto& p = decay[i].param;
    if (!p.defined() || !p.grad().defined())
      throw Error(ExitCode::failure, "fused Adam: a decayed parameter has no gradient");
    decay_of.emplace(p.unsafeGetTensorImpl(), i);
  }
  std::size_t found = 0;
  for (const auto& group : optimizer.param_groups())
    for (const auto& p : group.params()) found += decay_of.count(p.unsafeGetTensorImpl());
  if (found != decay.size()) throw Error(ExitCode::failure, "fused Adam: a decayed parameter is not the optimizer's");
  bool fallback = !fused_adam_supported();
  for (const auto& group : optimizer.param_groups()) {
    const auto& options = static_cast<const torch::optim::AdamOptions&>(group.options());
    if (options.amsgrad()) fallback = true;
    for (const auto& p : group.params())
      if (p.grad().defined() && (!fusable(p) || !fusable(p.grad()) || p.grad().sizes() != p.sizes())) fallback = true;
  }
  if (fallback) {
    // Adam::step itself, the penalties added to the gradients first (the same update).
    torch::NoGradGuard no_grad;
    for (std::size_t i = 0; i < decay.size(); ++i) {
      const auto& p = decay[i].param;
      sum_sq[i] = p.detach().to(at::kDouble).pow(2).sum().item<double>();
      if (decay[i].weight_decay != 0.0) p.mutable_grad() = p.grad().add(p.detach(), decay[i].weight_decay);
    }
    optimizer.step();
    return sum_sq;
  }
  torch::NoGradGuard no_grad;
  auto& states = optimizer.state();
  for (auto& group : optimizer.param_groups()) {
    const auto& options = static_cast<const torch::optim::AdamOptions&>(group.options());
    for (auto& p : group.params()) {
      if (!p.grad().defined()) continue;
      // Adam::step's key and lazy initialisation of a parameter's state.
      const std::string key = c10::guts::to_string(p.unsafeGetTensorImpl());
      auto it = states.find(key);
      if (it == states.end()) {
        auto fresh = std::make_unique<torch::optim::AdamParamState>();
        fresh->step(0);
        fresh->exp_avg(torch::zeros_like(p, at::MemoryFormat::Preserve));
        fresh->exp_avg_sq(torch::zeros_like(p, at::MemoryFormat::Preserve));
        it = states.emplace(key, std::move(fresh)).first;
      }
      auto& state = static_cast<torch::optim::AdamParamState&>(*it->second);
      if (!fusable(state.exp_avg()) || !fusable(state.exp_avg_sq())) {
        // A state loaded in another layout: make it contiguous once, keeping its values.
        state.exp_avg(state.exp_avg().contiguous().to(at::kFloat));
        state.exp_avg_sq(state.exp_avg_sq().contiguous().to(at::kFloat));
      }
      state.step(state.step() + 1);
      const auto d = decay_of.find(p.unsafeGetTensorImpl());
      const double extra = d == decay_of.end() ? 0.0 : decay[d->second].weight_decay;
      const double sq =
          kernel_avx512(p.data_ptr<float>(), p.grad().data_ptr<float>(), state.exp_avg().data_ptr<float>(),
                        state.exp_avg_sq().data_ptr<float>(), p.numel(), coefficients(state.step(), options, extra));
      if (d != decay_of.end()) sum_sq[d->second] = sq;
      // As an in-place update through LibTorch would: a graph that saved p sees it changed.
      p.unsafeGetTensorImpl()->bump_version();
    }
  }
  return sum_sq;
}

}  // namespace ndrl::train
