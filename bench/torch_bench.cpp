// Matrix-product throughput of this machine through LibTorch, at 1 and 2 intra-op threads:
// the roofline every other benchmark reports its ratio against, and the evidence for what
// `threads: auto` picks.
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include "ndrl/core/torch_runtime.hpp"

namespace {

// args: rows M, inner K, cols N, threads
void BM_Matmul(benchmark::State& state) {
  const auto m = state.range(0), k = state.range(1), n = state.range(2);
  ndrl::configure_runtime(static_cast<int>(state.range(3)));
  torch::NoGradGuard no_grad;
  const auto a = torch::randn({m, k});
  const auto b = torch::randn({k, n});
  auto c = torch::empty({m, n});
  for (auto _ : state) {
    torch::mm_out(c, a, b);
    benchmark::DoNotOptimize(c.data_ptr<float>());
  }
  state.counters["GFLOP/s"] =
      benchmark::Counter(2.0 * m * k * n * state.iterations() / 1e9, benchmark::Counter::kIsRate);
}

// One MLP layer as the planner runs it: addmm then an activation, in place.
void BM_LinearTanh(benchmark::State& state) {
  const auto m = state.range(0), k = state.range(1), n = state.range(2);
  ndrl::configure_runtime(static_cast<int>(state.range(3)));
  torch::NoGradGuard no_grad;
  const auto x = torch::randn({m, k});
  const auto w = torch::randn({n, k});
  const auto bias = torch::randn({n});
  auto y = torch::empty({m, n});
  for (auto _ : state) {
    torch::addmm_out(y, bias, x, w.t());
    y.tanh_();
    benchmark::DoNotOptimize(y.data_ptr<float>());
  }
  state.counters["GFLOP/s"] =
      benchmark::Counter(2.0 * m * k * n * state.iterations() / 1e9, benchmark::Counter::kIsRate);
}

void Shapes(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2}) {
    b->Args({1024, 1024, 1024, threads});  // square: the roofline
    b->Args({1700, 113, 100, threads});    // hopper N-ODE first layer at K = 1700
    b->Args({1700, 100, 100, threads});    // N-ODE hidden layer
    b->Args({1700, 128, 128, threads});    // latent vector field
    b->Args({1700, 12, 256, threads});     // SAC actor first layer
    b->Args({128, 256, 256, threads});     // SAC update hidden layer
  }
  b->ArgNames({"M", "K", "N", "threads"});
}

}  // namespace

BENCHMARK(BM_Matmul)->Apply(Shapes);
BENCHMARK(BM_LinearTanh)->Apply(Shapes);
BENCHMARK_MAIN();
