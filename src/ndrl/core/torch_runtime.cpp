#include "ndrl/core/torch_runtime.hpp"

#include <ATen/Version.h>
#include <dlfcn.h>
#include <malloc.h>
#include <torch/torch.h>
#include <torch/version.h>

#include <cstdlib>
#include <filesystem>

#include "ndrl/core/error.hpp"
#include "ndrl/core/gemm.hpp"

namespace ndrl {

int resolve_threads(const std::string& setting) {
  if (setting == "auto") return 1;
  char* end = nullptr;
  const long value = std::strtol(setting.c_str(), &end, 10);
  if (setting.empty() || *end != '\0' || value < 1 || value > 1024)
    throw_bad_value("threads", setting, "must be auto or an integer in [1, 1024]");
  return static_cast<int>(value);
}

namespace {
// LibTorch 1.13 runs its AVX2 element-wise kernels on AVX-512 CPUs unless ATEN_CPU_CAPABILITY
// says avx512 (an opt-in since pytorch#80252). The planner's sampling, squashing, clipping and
// rewards are element-wise work on [K, *] tensors, faster on AVX-512 here (bench_planner), so
// ndrl opts in for itself, unless the user set the variable. Set before main(): LibTorch reads it
// once, at the first dispatched kernel.
const bool g_capability_set_by_ndrl = [] {
  if (std::getenv("ATEN_CPU_CAPABILITY")) return false;
  if (!(__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
        __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq")))
    return false;
  return setenv("ATEN_CPU_CAPABILITY", "avx512", 0) == 0;
}();
}  // namespace

bool cpu_capability_set_by_ndrl() { return g_capability_set_by_ndrl; }

void configure_runtime(int threads) {
  gemm::backend();  // chosen now, so that a backend that cannot run stops the program before any work
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
  torch::set_num_threads(threads);
  static bool interop_set = false;  // LibTorch allows setting inter-op threads only once
  if (!interop_set) {
    torch::set_num_interop_threads(1);
    interop_set = true;
  }
}

BlasInfo detect_blas() {
  BlasInfo info;
  // The BLAS library's own sgemm_, behind ndrl's interposed one (core/gemm.hpp).
  void* sgemm = dlsym(RTLD_NEXT, "sgemm_");
  Dl_info where{};
  if (sgemm && dladdr(sgemm, &where) && where.dli_fname) {
    std::error_code ec;
    const auto real = std::filesystem::canonical(where.dli_fname, ec);
    info.library = ec ? where.dli_fname : real.string();
  } else {
    info.library = "<no sgemm_ symbol loaded>";
  }
  using StringFn = char* (*)();
  if (auto config = reinterpret_cast<StringFn>(dlsym(RTLD_DEFAULT, "openblas_get_config"))) {
    info.vendor = "OpenBLAS";
    info.openblas_config = config();
    if (auto core = reinterpret_cast<StringFn>(dlsym(RTLD_DEFAULT, "openblas_get_corename")))
      info.openblas_core = core();
  } else if (dlsym(RTLD_DEFAULT, "mkl_get_max_threads")) {
    info.vendor = "MKL";
  } else if (info.library.find("/blas/libblas.so") != std::string::npos) {
    info.vendor = "reference (netlib)";
    info.is_reference = true;
  } else {
    info.vendor = "unknown";
  }
  return info;
}

double measure_matmul_gflops(int n, double seconds) {
  torch::NoGradGuard no_grad;
  const auto a = torch::randn({n, n});
  const auto b = torch::randn({n, n});
  auto c = torch::empty({n, n});
  return 2.0 * n * n * static_cast<double>(n) * gemm::calls_per_second([&] { torch::mm_out(c, a, b); }, seconds) / 1e9;
}

std::string torch_version() { return TORCH_VERSION; }

std::string torch_cpu_capability() {
  // LibTorch does not export its capability query; its build summary names the kernels in use.
  const std::string config = at::show_config();
  const std::string key = "CPU capability usage: ";
  const auto at = config.find(key);
  if (at == std::string::npos) return "unknown";
  const auto end = config.find('\n', at);
  return config.substr(at + key.size(), end - at - key.size());
}

int torch_threads() { return torch::get_num_threads(); }

}  // namespace ndrl
