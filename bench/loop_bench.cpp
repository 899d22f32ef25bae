// End-to-end env steps per second of each mujoco-planning method: one real epoch of the loop
// (counted env steps with the method's actions, one SAC update per step, MBPO's model rollouts
// and updates) at the configs' K, H and network sizes.
// - BM_Loop/<env>/<method>/threads:N: after a short warm-up, with the model round before the
//   epoch cut (2 model epochs, 20 GAN iterations) and timed apart: the loop's own cost.
// - BM_LoopWithRound/hopper/<method>: the config's own warm-up (1,500 + 1,000 steps) and its
//   full first model round (the fit to early stopping, every GAN iteration; MBPO's ensemble
//   refits every 250 steps of the epoch), 1 thread. s_per_1000_steps_with_round spreads a
//   planner's round over the 5,000 steps of a real epoch, and counts MBPO's refits as they come.
//   Later rounds cost otherwise (a larger buffer, fewer GAN iterations); a real run's metrics.csv
//   holds each epoch's (time/seconds_per_1000_steps, time/model_seconds).
//   build/release/bin/bench_loop --benchmark_filter=hopper
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "ndrl/core/config.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/metrics.hpp"
#include "ndrl/core/log.hpp"
#include "ndrl/experiments/registry.hpp"

namespace {

void Loop(benchmark::State& state, const std::string& setting, const std::string& method, int steps, int threads,
          bool full_round = false) {
  ndrl::init_logging("warn");
  const auto dir = std::filesystem::temp_directory_path() / ("ndrl_bench_loop_" + std::to_string(::getpid()));
  double loop_s = 0.0, model_s = 0.0;
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    auto config = ndrl::Config::from_file(ndrl::data_path("configs/mujoco/" + setting + "/" + method + ".yaml").string());
    config.apply_overrides({"epochs=1", "epoch_length=" + std::to_string(steps), "eval_episodes=1",
                            "threads=" + std::to_string(threads)});
    if (!full_round)
      config.apply_overrides({"warmup_train_steps=1000", "warmup_val_steps=200", "ode_fit.max_epochs=2",
                              "wgan.iterations=20", "mbpo.exploration_steps=1000"});
    if (setting == "hopper") config.apply_override("env.fluid_density=1");  // the stochastic hopper (spec D1)
    ndrl::experiments::run_experiment(config, dir.string());
    const auto metrics = ndrl::MetricsLog::read(dir / "metrics.csv");
    // seconds_per_1000_steps covers the epoch without its model round (and with one evaluation
    // episode of the actor's mean, a small share).
    loop_s = metrics.last("time", "seconds_per_1000_steps") * steps / 1000.0;
    model_s = metrics.last("time", "model_seconds");
    state.SetIterationTime(loop_s);
  }
  std::filesystem::remove_all(dir);
  state.counters["env_steps_per_s"] = steps / loop_s;
  state.counters["s_per_1000_steps"] = 1000.0 * loop_s / steps;
  state.counters["model_round_s"] = model_s;
  // The planners fit once per epoch (5,000 steps in a real run); MBPO refits its ensemble every
  // mbpo.retrain_every steps inside the epoch, so its model time grows with the epoch's length.
  if (full_round)
    state.counters["s_per_1000_steps_with_round"] =
        method == "mbpo" ? 1000.0 * (loop_s + model_s) / steps : 1000.0 * loop_s / steps + model_s / 5.0;
}

void register_all() {
  for (const std::string setting : {"hopper", "walker2d"})
    for (const std::string method : {"sac", "ode", "sde", "lode", "lsde", "mbpo"}) {
      const int steps = method == "sac" ? 1000 : method == "mbpo" ? 500 : 200;
      for (const int threads : {1, 2})
        benchmark::RegisterBenchmark(("BM_Loop/" + setting + "/" + method + "/threads:" + std::to_string(threads)).c_str(),
                                     [=](benchmark::State& st) { Loop(st, setting, method, steps, threads); })
            ->Iterations(1)
            ->UseManualTime()
            ->Unit(benchmark::kSecond);
    }
  for (const std::string method : {"sac", "ode", "sde", "lsde", "mbpo"}) {
    const int steps = method == "sac" ? 1000 : method == "mbpo" ? 500 : 200;
    benchmark::RegisterBenchmark(("BM_LoopWithRound/hopper/" + method).c_str(),
                                 [=](benchmark::State& st) { Loop(st, "hopper", method, steps, 1, true); })
        ->Iterations(1)
        ->UseManualTime()
        ->Unit(benchmark::kSecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
