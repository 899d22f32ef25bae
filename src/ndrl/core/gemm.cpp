#include "ndrl/core/gemm.hpp"

#include <dlfcn.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "ndrl/core/error.hpp"

namespace ndrl::gemm {
namespace {

// Fortran BLAS: column-major, every argument by pointer.
using FortranSgemm = void (*)(const char*, const char*, const int*, const int*, const int*, const float*,
                              const float*, const int*, const float*, const int*, const float*, float*, const int*);
// oneDNN's C API (dnnl.h, 2.x): row-major, returns dnnl_status_t (0 = success).
using DnnlSgemm = int (*)(char, char, std::int64_t, std::int64_t, std::int64_t, float, const float*, std::int64_t,
                          const float*, std::int64_t, float, float*, std::int64_t);
struct DnnlVersion {
  int major, minor, patch;
  const char* hash;
  unsigned cpu_runtime, gpu_runtime;
};
using DnnlVersionFn = const DnnlVersion* (*)();

struct Runtime {
  FortranSgemm openblas = nullptr;
  DnnlSgemm onednn = nullptr;
  BackendInfo info;
};

std::atomic<std::uint64_t> g_calls{0};

FortranSgemm next_sgemm() {
  // The definition after this executable's own in the lookup order: libblas.so.3's.
  if (auto f = reinterpret_cast<FortranSgemm>(dlsym(RTLD_NEXT, "sgemm_"))) return f;
  if (void* blas = dlopen("libblas.so.3", RTLD_NOW | RTLD_LOCAL))
    return reinterpret_cast<FortranSgemm>(dlsym(blas, "sgemm_"));
  return nullptr;
}

Runtime load_runtime() {
  Runtime rt;
  rt.openblas = next_sgemm();
  std::string onednn_name, missing;
  if (void* lib = dlopen("libdnnl.so.2", RTLD_NOW | RTLD_LOCAL)) {
    rt.onednn = reinterpret_cast<DnnlSgemm>(dlsym(lib, "dnnl_sgemm"));
    onednn_name = "oneDNN";
    if (auto version = reinterpret_cast<DnnlVersionFn>(dlsym(lib, "dnnl_version")))
      if (const DnnlVersion* v = version())
        onednn_name += " " + std::to_string(v->major) + "." + std::to_string(v->minor) + "." + std::to_string(v->patch);
    if (!rt.onednn) missing = "libdnnl.so.2 has no dnnl_sgemm";
  } else {
    missing = "libdnnl.so.2 cannot be loaded";
  }
  const bool avx512 = __builtin_cpu_supports("avx512f");
  const char* choice = std::getenv("NDRL_GEMM");
  const std::string wanted = choice && *choice ? choice : "auto";
  auto use_onednn = [&](const std::string& reason) {
    rt.info = {Backend::onednn, onednn_name + (avx512 ? " (AVX-512 kernels)" : ""), reason, avx512};
  };
  auto use_openblas = [&](const std::string& reason) { rt.info = {Backend::openblas, "OpenBLAS", reason, avx512}; };
  if (wanted == "openblas") {
    use_openblas("NDRL_GEMM=openblas");
  } else if (wanted == "onednn") {
    if (!rt.onednn) throw Error(ExitCode::failure, "NDRL_GEMM=onednn, but " + missing);
    use_onednn("NDRL_GEMM=onednn");
  } else if (wanted == "auto") {
    if (!avx512) use_openblas("the CPU has no AVX-512");
    else if (!rt.onednn) use_openblas(missing + " (install libdnnl2)");
    else use_onednn("the CPU has AVX-512");
  } else {
    throw BadInput("NDRL_GEMM='" + wanted + "': must be auto, onednn or openblas");
  }
  if (!rt.openblas && rt.info.backend == Backend::openblas)
    throw Error(ExitCode::failure, "no sgemm_ is loaded besides ndrl's own (is libblas.so.3 installed?)");
  return rt;
}

const Runtime& runtime() {
  static const Runtime rt = load_runtime();
  return rt;
}

char upper(char trans) {
  // Real matrices: the conjugate transpose is the transpose.
  return trans == 'n' || trans == 'N' ? 'N' : 'T';
}

}  // namespace

const BackendInfo& backend() { return runtime().info; }

void sgemm_with(Backend which, char transa, char transb, int m, int n, int k, float alpha, const float* a, int lda,
                const float* b, int ldb, float beta, float* c, int ldc) {
  const Runtime& rt = runtime();
  // Degenerate shapes keep the reference semantics (k = 0 scales C by beta), which OpenBLAS has.
  if (which == Backend::onednn && rt.onednn && m > 0 && n > 0 && k > 0) {
    // Column-major C = op(A) op(B) is row-major C^T = op(B)^T op(A)^T: the same memory, the
    // operands swapped.
    if (rt.onednn(upper(transb), upper(transa), n, m, k, alpha, b, ldb, a, lda, beta, c, ldc) == 0) return;
  }
  if (!rt.openblas) throw Error(ExitCode::failure, "no OpenBLAS sgemm_ to fall back on");
  rt.openblas(&transa, &transb, &m, &n, &k, &alpha, a, &lda, b, &ldb, &beta, c, &ldc);
}

std::uint64_t interposed_calls() { return g_calls.load(std::memory_order_relaxed); }

double measure_gflops(Backend which, int m, int k, int n, double seconds) {
  // Row-major [m, k] x [k, n] as LibTorch asks for it: column-major C^T = B^T A^T.
  std::vector<float> a(static_cast<std::size_t>(m) * k), b(static_cast<std::size_t>(k) * n),
      c(static_cast<std::size_t>(m) * n);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = static_cast<float>((i * 7919) % 1000) / 1000.0f - 0.5f;
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = static_cast<float>((i * 104729) % 1000) / 1000.0f - 0.5f;
  const double rate = calls_per_second(
      [&] { sgemm_with(which, 'N', 'N', n, m, k, 1.0f, b.data(), n, a.data(), k, 0.0f, c.data(), n); }, seconds);
  return 2.0 * m * k * static_cast<double>(n) * rate / 1e9;
}

double calls_per_second(const std::function<void()>& once, double seconds, double (*clock)()) {
  auto now = [clock] {
    return clock ? clock() : std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  };
  once();
  const double start = now();
  long reps = 0;
  double elapsed = 0.0;
  do {
    once();
    ++reps;
    elapsed = now() - start;
  } while (elapsed < seconds);
  return static_cast<double>(reps) / elapsed;
}

}  // namespace ndrl::gemm

// The interposed Fortran entry point (see gemm.hpp). Errors cannot cross into LibTorch's
// callers: a backend that cannot be chosen ends the process with its one-line reason.
extern "C" void sgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
                       const float* alpha, const float* a, const int* lda, const float* b, const int* ldb,
                       const float* beta, float* c, const int* ldc) {
  ndrl::gemm::g_calls.fetch_add(1, std::memory_order_relaxed);
  try {
    ndrl::gemm::sgemm_with(ndrl::gemm::backend().backend, *transa, *transb, *m, *n, *k, *alpha, a, *lda, b, *ldb, *beta, c, *ldc);
  } catch (const ndrl::Error& e) {
    std::fprintf(stderr, "ndrl: %s\n", e.what());
    std::_Exit(static_cast<int>(e.code()));
  }
}
