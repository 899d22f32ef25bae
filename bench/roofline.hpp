// The machine's own matrix-product roofline for given shapes: what the same matrix products cost
// in isolation at the best rate this CPU reaches, one oneDNN matmul primitive each with its
// weights packed (nn::packed_matmul_seconds: AVX-512 float32, or bf16 with float32
// accumulation). Benchmarks report roofline_time / their_time. (OpenBLAS's forced Haswell
// kernels reach about half the float32 rate and are not the yardstick: design.md §1.)
#pragma once

#include <torch/torch.h>

#include <ctime>

#include "ndrl/nn/fused.hpp"

#include <vector>

namespace ndrl::bench {

// CPU seconds of this process. On a shared machine wall time also counts the time other
// processes hold the core; Google Benchmark's rate counters divide by CPU time too, so a roofline
// in CPU time compares like with like (the benchmarks run one thread).
inline double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// CPU seconds per [m, k] x [k, n] product at `precision`, timed over ~`budget_s`.
inline double matmul_seconds(std::int64_t m, std::int64_t k, std::int64_t n, double budget_s = 0.05,
                             nn::Precision precision = nn::Precision::f32) {
  return nn::packed_matmul_seconds(m, k, n, precision, &cpu_seconds, budget_s);
}

// Roofline of a forward pass of an MLP with the given layer widths [in, h1, ..., out] on
// `batch` rows.
inline double mlp_forward_roofline_s(std::int64_t batch, const std::vector<std::int64_t>& widths) {
  double s = 0;
  for (std::size_t i = 0; i + 1 < widths.size(); ++i) s += matmul_seconds(batch, widths[i], widths[i + 1]);
  return s;
}

inline double mlp_flops(std::int64_t batch, const std::vector<std::int64_t>& widths) {
  double f = 0;
  for (std::size_t i = 0; i + 1 < widths.size(); ++i) f += 2.0 * batch * widths[i] * widths[i + 1];
  return f;
}

}  // namespace ndrl::bench
