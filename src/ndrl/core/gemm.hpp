// The float32 GEMM backend of the whole process.
//
// LibTorch's float matrix products that go to BLAS (mm, addmm, the linear layers, in training
// and inference) end in the Fortran `sgemm_` of libblas.so.3, which here is OpenBLAS forced to its AVX2 (Haswell)
// kernels: about 100 GFLOP/s a core, half of what this CPU reaches with AVX-512 (design.md §1).
// ndrl defines `sgemm_` itself (gemm.cpp). The dynamic linker binds LibTorch's calls to the
// executable's definition first, and it forwards each product to oneDNN's `dnnl_sgemm` (its
// AVX-512 kernels) where the CPU has AVX-512 and libdnnl.so.2 loads, and to the next `sgemm_`
// (OpenBLAS) elsewhere. oneDNN is opened at run time: a missing library falls back to OpenBLAS.
// NDRL_GEMM=openblas|onednn|auto (default auto) chooses explicitly; onednn where it cannot run
// is an error at the first product.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace ndrl::gemm {

enum class Backend { openblas, onednn };

struct BackendInfo {
  Backend backend = Backend::openblas;
  std::string name;    // "oneDNN 2.6.3 (AVX-512 kernels)" or "OpenBLAS"
  std::string reason;  // why this one (the CPU, the variable, a missing library)
  bool cpu_avx512 = false;  // whether this CPU has AVX-512 (oneDNN's fast kernels)
};

// The backend every product of this process uses (chosen once, at the first call).
const BackendInfo& backend();

// Column-major C = alpha op(A) op(B) + beta C as Fortran's sgemm_ takes it (trans 'N' or 'T'),
// through one backend explicitly (the doctor's rate comparison, the tests).
void sgemm_with(Backend backend, char transa, char transb, int m, int n, int k, float alpha, const float* a, int lda,
                const float* b, int ldb, float beta, float* c, int ldc);

// Products the interposed sgemm_ has served: proves LibTorch's calls reach it.
std::uint64_t interposed_calls();

// Rate (GFLOP/s) of an m x k by k x n product on `backend`, timed for `seconds`.
double measure_gflops(Backend backend, int m, int k, int n, double seconds);

// Calls of `once` per second, after one warm-up call, timed for at least `seconds` of `clock`
// (seconds; wall time when null): the doctor's rates and the benches' yardstick.
double calls_per_second(const std::function<void()>& once, double seconds, double (*clock)() = nullptr);

}  // namespace ndrl::gemm
