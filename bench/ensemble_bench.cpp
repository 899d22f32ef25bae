// The MBPO ensemble's hot paths at hopper sizes (S = 12, A = 3; 7 members of 4 x 200):
// inference on K = 1,700 and 100,000 rows (one MBPO rollout step), all members or one elite per
// row, whole or in chunks, and one training step (forward, backward, Adam) at batch 128 and
// 256. Each benchmark also times the bare batched matrix products of the same shapes
// (torch::bmm, no bias, activation or autograd) in the same process, and reports its rate
// against them as `roofline_ratio`. Rates are per CPU second (steadier on a shared machine).
//
//   build/release/bin/bench_ensemble --benchmark_counters_tabular=true --benchmark_min_time=2
//
// What it showed (2-core AMD EPYC, OpenBLAS Haswell kernels, ATen AVX2, 1 thread): a whole
// 100,000-row pass (activations of 100-560 MB, above the raised mmap threshold, so fresh pages
// every call) runs ~4x slower than the same rows in chunks of 2k-8k, while the bare products
// are equally fast at every size; hence EnsembleConfig::inference_chunk = 8192.
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <functional>
#include <vector>

#include "ndrl/core/torch_runtime.hpp"
#include "ndrl/dynamics/gaussian_ensemble.hpp"
#include "ndrl/nn/init.hpp"
#include "ndrl/train/ensemble_fit.hpp"
#include "roofline.hpp"

namespace {

using ndrl::dynamics::EnsembleConfig;
using ndrl::dynamics::GaussianEnsemble;

constexpr int kObs = 12, kAct = 3, kMembers = 7;
const std::vector<std::int64_t> kWidths{kObs + kAct, 200, 200, 200, 200, 2 * (1 + kObs)};

// Multiply-adds of one row through one member.
double macs_per_row() {
  double m = 0.0;
  for (std::size_t l = 0; l + 1 < kWidths.size(); ++l) m += static_cast<double>(kWidths[l] * kWidths[l + 1]);
  return m;
}

// Rate (GFLOP/s) of `f`, which does `flops` floating-point operations, run for about `seconds`.
double measure_rate(const std::function<void()>& f, double flops, double seconds = 1.0) {
  f();
  const double start = ndrl::bench::cpu_seconds();
  long reps = 0;
  double elapsed = 0.0;
  do {
    f();
    ++reps;
    elapsed = ndrl::bench::cpu_seconds() - start;
  } while (elapsed < seconds);
  return flops * static_cast<double>(reps) / elapsed / 1e9;
}

// The bare products of a forward pass of `groups` members on `rows` rows each, in chunks of
// `chunk` rows (0 = whole), optionally with the two backward products per layer (dW = X^T dY
// for every layer, dX = dY W^T for all but the first).
double bmm_roofline(std::int64_t groups, std::int64_t rows, std::int64_t chunk, bool backward) {
  torch::NoGradGuard no_grad;
  const std::int64_t piece = chunk > 0 && chunk < rows ? chunk : rows;
  std::vector<torch::Tensor> x, w, y, dx, dw;
  for (std::size_t l = 0; l + 1 < kWidths.size(); ++l) {
    x.push_back(torch::randn({groups, piece, kWidths[l]}));
    w.push_back(torch::randn({groups, kWidths[l], kWidths[l + 1]}) * 0.01);
    y.push_back(torch::empty({groups, piece, kWidths[l + 1]}));
    dx.push_back(torch::empty({groups, piece, kWidths[l]}));
    dw.push_back(torch::empty({groups, kWidths[l], kWidths[l + 1]}));
  }
  const std::int64_t pieces = (rows + piece - 1) / piece;
  double flops = 2.0 * groups * piece * pieces * macs_per_row();
  if (backward) flops += 2.0 * groups * piece * pieces * (2.0 * macs_per_row() - kWidths[0] * kWidths[1]);
  return measure_rate(
      [&] {
        for (std::int64_t p = 0; p < pieces; ++p)
          for (std::size_t l = 0; l < x.size(); ++l) {
            torch::bmm_out(y[l], x[l], w[l]);
            if (!backward) continue;
            torch::bmm_out(dw[l], x[l].transpose(1, 2), y[l]);
            if (l > 0) torch::bmm_out(dx[l], y[l], w[l].transpose(1, 2));
          }
      },
      flops);
}

GaussianEnsemble make_model(int chunk) {
  EnsembleConfig cfg;
  cfg.inference_chunk = chunk;
  auto gen = ndrl::nn::make_generator(1);
  return GaussianEnsemble({kObs, kAct, 0.008}, cfg, gen);
}

void report(benchmark::State& state, double flops_per_iter, double rows_per_iter, double roofline) {
  const double iters = static_cast<double>(state.iterations());
  state.counters["transitions/s"] = benchmark::Counter(rows_per_iter * iters, benchmark::Counter::kIsRate);
  state.counters["GFLOP/s"] = benchmark::Counter(flops_per_iter * iters / 1e9, benchmark::Counter::kIsRate);
  state.counters["bmm_GFLOP/s"] = roofline;
  // A rate counter is divided by the measured time: GFLOP/s / bmm GFLOP/s.
  state.counters["roofline_ratio"] = benchmark::Counter(flops_per_iter * iters / 1e9 / roofline, benchmark::Counter::kIsRate);
}

// args: rows K, chunk (0 = whole)
void BM_PredictAll(benchmark::State& state) {
  const auto rows = state.range(0), chunk = state.range(1);
  auto model = make_model(static_cast<int>(chunk));
  torch::NoGradGuard no_grad;
  auto gen = ndrl::nn::make_generator(2);
  const auto obs = torch::randn({rows, kObs}, gen);
  const auto act = torch::rand({rows, kAct}, gen) * 2.0 - 1.0;
  model.fit_input_scaler(torch::cat({obs, act}, 1));
  for (auto _ : state) {
    auto pred = model.predict_all(obs, act);
    benchmark::DoNotOptimize(pred.mean.data_ptr<float>());
  }
  report(state, 2.0 * kMembers * rows * macs_per_row(), static_cast<double>(rows),
         bmm_roofline(kMembers, rows, chunk, false));
}

// MBPO's rollout step: one uniformly drawn elite per row and a Gaussian draw; only the drawn
// member's products count as work (5 groups of ~K / 5 rows, padded to the largest group).
void BM_SampleElite(benchmark::State& state) {
  const auto rows = state.range(0), chunk = state.range(1);
  auto model = make_model(static_cast<int>(chunk));
  torch::NoGradGuard no_grad;
  auto gen = ndrl::nn::make_generator(3);
  const auto obs = torch::randn({rows, kObs}, gen);
  const auto act = torch::rand({rows, kAct}, gen) * 2.0 - 1.0;
  model.fit_input_scaler(torch::cat({obs, act}, 1));
  for (auto _ : state) {
    auto s = model.sample_elite_gaussian(obs, act, gen);
    benchmark::DoNotOptimize(s.next_obs.data_ptr<float>());
  }
  const std::int64_t per_group = chunk > 0 && chunk < rows ? chunk : rows;
  report(state, 2.0 * rows * macs_per_row(), static_cast<double>(rows),
         bmm_roofline(5, (per_group + 4) / 5, 0, false));
}

// args: batch per member
void BM_TrainStep(benchmark::State& state) {
  const auto batch = state.range(0);
  auto model = make_model(0);
  ndrl::train::EnsembleFitConfig cfg;
  cfg.batch = static_cast<int>(batch);
  ndrl::train::EnsembleTrainer trainer(model, cfg);
  auto gen = ndrl::nn::make_generator(4);
  const auto x = torch::randn({kMembers, batch, kObs + kAct}, gen);
  const auto y = torch::randn({kMembers, batch, 1 + kObs}, gen);
  for (auto _ : state) {
    auto loss = model.training_loss(x, y);
    trainer.optimizer().zero_grad();
    loss.backward();
    trainer.optimizer().step();
  }
  const double flops = 2.0 * kMembers * batch * (3.0 * macs_per_row() - kWidths[0] * kWidths[1]);
  report(state, flops, static_cast<double>(kMembers * batch), bmm_roofline(kMembers, batch, 0, true));
}

}  // namespace

BENCHMARK(BM_PredictAll)
    ->ArgNames({"K", "chunk"})
    ->Args({1700, 0})
    ->Args({100000, 0})
    ->Args({100000, 2048})
    ->Args({100000, 8192})
    ->Args({100000, 32768})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SampleElite)
    ->ArgNames({"K", "chunk"})
    ->Args({1700, 0})
    ->Args({100000, 0})
    ->Args({100000, 2048})
    ->Args({100000, 8192})
    ->Args({100000, 32768})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrainStep)->ArgNames({"batch"})->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  ndrl::configure_runtime(1);
  const auto blas = ndrl::detect_blas();
  benchmark::AddCustomContext("blas", blas.vendor + " " + blas.openblas_core);
  benchmark::AddCustomContext("aten_cpu_capability", ndrl::torch_cpu_capability());
  benchmark::AddCustomContext("intra_op_threads", std::to_string(ndrl::torch_threads()));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
