// Process-wide numeric runtime: allocator thresholds, LibTorch threads, BLAS facts.
#pragma once

#include <string>

namespace ndrl {

// "auto" or a positive integer (field `threads`). auto = 1 intra-op thread per process: on this
// project's workloads (products of at most a few thousand rows by a few hundred columns) the
// OpenMP fork/join of a second thread costs more than it saves (bench/torch_bench.cpp measures
// both); use the other cores for other processes (sweeps) or the simulator.
int resolve_threads(const std::string& setting);

// Raises glibc's mmap/trim thresholds (MB-sized activations otherwise map and fault in fresh
// pages on every forward pass) and sets LibTorch's intra-op threads and 1 inter-op thread.
// Call once at the start of main().
void configure_runtime(int threads);

struct BlasInfo {
  std::string library;        // real path of the library that provides sgemm_
  std::string vendor;         // "OpenBLAS", "reference (netlib)", "MKL", "unknown"
  std::string openblas_config;
  std::string openblas_core;  // kernel family OpenBLAS runs (e.g. Haswell, SkylakeX)
  bool is_reference = false;  // the slow generic BLAS is live
};
BlasInfo detect_blas();

// Dense float32 matrix-product rate (GFLOP/s) of n x n by n x n through LibTorch, timed for
// about `seconds`.
double measure_matmul_gflops(int n, double seconds);

std::string torch_version();
std::string torch_cpu_capability();  // the ATen kernel set in use: DEFAULT, AVX2 or AVX512
// Whether ndrl set ATEN_CPU_CAPABILITY=avx512 itself (the user had not set it; the CPU has it).
bool cpu_capability_set_by_ndrl();
int torch_threads();

}  // namespace ndrl
