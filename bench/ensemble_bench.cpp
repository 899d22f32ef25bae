// The MBPO ensemble's hot paths at hopper sizes (S = 12, A = 3; 7 members of 4 x 200):
// inference on K = 1,700 and 100,000 rows (one MBPO rollout step), all members or one elite per
// row, whole or in chunks, and one training step (forward, backward, Adam) at batch 128 and
// 256. Each benchmark reports its rate against the best this CPU reaches at the same shapes as
// `roofline_ratio`: every product of the pass at the standalone rate of a packed oneDNN float32
// matmul of its shape, shape-weighted (roofline.hpp). Rates are per CPU second (steadier on a
// shared machine).
//
//   build/release/bin/bench_ensemble --benchmark_counters_tabular=true --benchmark_min_time=2
//
// What it showed (2-core AMD EPYC, OpenBLAS Haswell kernels, ATen AVX2, 1 thread): a whole
// 100,000-row pass (activations of 100-560 MB, above the raised mmap threshold, so fresh pages
// every call) runs ~4x slower than the same rows in chunks of 2k-8k, while the bare products
// are equally fast at every size; hence EnsembleConfig::inference_chunk = 8192.
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <vector>

#include "ndrl/core/torch_runtime.hpp"
#include "ndrl/dynamics/gaussian_ensemble.hpp"
#include "ndrl/nn/init.hpp"
#include "ndrl/train/ensemble_fit.hpp"
#include "ndrl/train/fused_adam.hpp"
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

// The bound (GFLOP/s) for a forward pass of the members on `rows` rows each, in chunks of
// `chunk` rows (0 = whole), optionally with the two backward products per layer (dW = X^T dY
// for every layer, dX = dY W^T for all but the first): each product at the standalone rate of a
// packed oneDNN float32 matmul of its shape (roofline.hpp), weighted by its share of the work.
double onednn_roofline(std::int64_t rows, std::int64_t chunk, bool backward) {
  const std::int64_t piece = chunk > 0 && chunk < rows ? chunk : rows;
  double seconds = 0.0, flops = 0.0;
  for (std::size_t l = 0; l + 1 < kWidths.size(); ++l) {
    const std::int64_t in = kWidths[l], out = kWidths[l + 1];
    seconds += ndrl::bench::matmul_seconds(piece, in, out);
    flops += 2.0 * piece * in * out;
    if (!backward) continue;
    seconds += ndrl::bench::matmul_seconds(in, piece, out);
    flops += 2.0 * piece * in * out;
    if (l > 0) {
      seconds += ndrl::bench::matmul_seconds(piece, out, in);
      flops += 2.0 * piece * in * out;
    }
  }
  return flops / seconds / 1e9;  // the same rate for every member and every chunk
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
  state.counters["bound_GFLOP/s"] = roofline;
  // A rate counter is divided by the measured time: GFLOP/s / bound GFLOP/s.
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
         onednn_roofline(rows, chunk, false));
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
         onednn_roofline((per_group + 4) / 5, 0, false));
}

// args: batch per member, manual gradients: 0 autograd and Adam::step; 1 as EnsembleTrainer::fit
// runs them (the hand-written backward, then the weight decay and Adam's update in one pass);
// 2 the hand-written backward with the weight decay in it, then the one-pass Adam without.
void BM_TrainStep(benchmark::State& state) {
  const auto batch = state.range(0);
  const auto mode = state.range(1);
  auto model = make_model(0);
  ndrl::train::EnsembleFitConfig cfg;
  cfg.batch = static_cast<int>(batch);
  ndrl::train::EnsembleTrainer trainer(model, cfg);
  auto gen = ndrl::nn::make_generator(4);
  const auto x = torch::randn({kMembers, batch, kObs + kAct}, gen);
  const auto y = torch::randn({kMembers, batch, 1 + kObs}, gen);
  std::vector<ndrl::train::ParamDecay> decay;
  for (const auto& [w, wd] : model.weight_decay_terms()) decay.push_back({w, wd});
  for (auto _ : state) {
    // As EnsembleTrainer::fit steps: on the hand-written path the weight decay and Adam's update
    // in one pass.
    if (mode == 1) {
      model.loss_and_gradients(x, y, /*weight_decay_left_out=*/true);
      ndrl::train::fused_adam_step(trainer.optimizer(), decay);
    } else if (mode == 2) {
      model.loss_and_gradients(x, y);
      ndrl::train::fused_adam_step(trainer.optimizer());
    } else {
      auto loss = model.training_loss(x, y);
      trainer.optimizer().zero_grad();
      loss.backward();
      trainer.optimizer().step();
    }
  }
  const double flops = 2.0 * kMembers * batch * (3.0 * macs_per_row() - kWidths[0] * kWidths[1]);
  report(state, flops, static_cast<double>(kMembers * batch), onednn_roofline(batch, 0, true));
}

// The Adam step of a training step alone (gradients set once): its share of BM_TrainStep.
// arg: 1 = the one-pass fused_adam_step (manual gradients' path), 0 = torch::optim::Adam::step.
void BM_AdamStep(benchmark::State& state) {
  const bool fused = state.range(0) != 0;
  auto model = make_model(0);
  ndrl::train::EnsembleFitConfig cfg;
  ndrl::train::EnsembleTrainer trainer(model, cfg);
  auto gen = ndrl::nn::make_generator(5);
  for (auto& p : model.parameters()) p.mutable_grad() = torch::randn(p.sizes(), gen) * 1e-3;
  for (auto _ : state) {
    if (fused)
      ndrl::train::fused_adam_step(trainer.optimizer());
    else
      trainer.optimizer().step();
  }
  std::int64_t n = 0;
  for (const auto& p : model.parameters()) n += p.numel();
  state.counters["params"] = static_cast<double>(n);
}

// Whole fit epochs as EnsembleTrainer::fit runs them (shuffles, batch gathers, steps, holdout,
// elites) on `rows` random transitions at batch 128, manual gradients on or off: the per-step
// cost of a real refit against BM_TrainStep's bare step. Random targets never improve enough to
// stop early, so every fit runs its 3 epochs. One fit before the timing, as MBPO's refits after
// its first.
void BM_FitEpochs(benchmark::State& state) {
  const auto rows = state.range(0);
  const bool manual = state.range(1) != 0;
  auto model = make_model(0);
  ndrl::train::EnsembleFitConfig cfg;
  cfg.batch = 128;
  cfg.max_epochs = 3;
  cfg.manual_gradients = manual;
  ndrl::train::EnsembleTrainer trainer(model, cfg);
  auto gen = ndrl::nn::make_generator(6);
  const ndrl::dynamics::EnsembleData data{torch::randn({rows, kObs + kAct}, gen), torch::randn({rows, 1 + kObs}, gen)};
  trainer.fit(data, gen);  // Adam's state and the holdout's fused primitives, as after MBPO's first refit
  std::int64_t updates = 0;
  for (auto _ : state) updates += trainer.fit(data, gen).updates;
  state.counters["ms_per_update"] =
      benchmark::Counter(static_cast<double>(updates) * 1e-3, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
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
BENCHMARK(BM_FitEpochs)
    ->ArgNames({"rows", "manual"})
    ->Args({5000, 1})
    ->Args({5000, 0})
    ->Args({50000, 1})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AdamStep)->ArgNames({"fused"})->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrainStep)
    ->ArgNames({"batch", "manual"})
    ->Args({128, 0})
    ->Args({128, 1})
    ->Args({128, 2})
    ->Args({256, 0})
    ->Args({256, 1})
    ->Unit(benchmark::kMillisecond);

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
