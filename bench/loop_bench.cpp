// End-to-end env steps per second of each mujoco-planning method: one real epoch of the loop
// (counted env steps with the method's actions, one SAC update per step, MBPO's model rollouts
// and updates) at the configs' K, H and network sizes, driven through the loop's own phases
// (src/ndrl/loop/phases.hpp) on a RunState, the evaluation left out.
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

#include <string>

#include "ndrl/core/config.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/log.hpp"
#include "ndrl/core/torch_runtime.hpp"
#include "ndrl/experiments/mujoco_planning.hpp"
#include "ndrl/loop/phases.hpp"

namespace {

namespace loop = ndrl::loop;

void Loop(benchmark::State& state, const std::string& setting, const std::string& method, int steps, int threads,
          bool full_round = false) {
  ndrl::init_logging("warn");
  auto config = ndrl::Config::from_file(ndrl::data_path("configs/mujoco/" + setting + "/" + method + ".yaml").string());
  config.apply_overrides({"epochs=1", "epoch_length=" + std::to_string(steps), "eval_episodes=1"});
  if (!full_round)
    config.apply_overrides({"data.warmup_train_steps=1000", "data.warmup_val_steps=200", "ode_fit.max_epochs=2",
                            "wgan.iterations=20", "mbpo.exploration_steps=1000"});
  if (setting == "hopper") config.apply_override("env.fluid_density=1");  // the stochastic hopper (spec D1)
  const auto c = ndrl::experiments::resolve_mujoco_planning_config(config.root());
  ndrl::configure_runtime(threads);
  double loop_s = 0.0, model_s = 0.0;
  for (auto _ : state) {
    loop::RunState s(c);
    if (c.mbpo_method()) loop::explore(s); else loop::warm_up(s);
    auto streams = loop::epoch_streams(s, 0);
    const auto round_start = loop::Clock::now();
    if (c.planning_model()) loop::model_round(s, 0, streams.gen);
    model_s = loop::seconds_since(round_start);
    const auto epoch_start = loop::Clock::now();
    if (c.mbpo_method())
      model_s = loop::run_mbpo_epoch(s, 0, streams);  // its ensemble refits, inside the epoch
    else
      loop::run_episodes(s, c.planning_model() ? loop::planner_actions(s) : loop::policy_actions(s), 0, streams);
    loop_s = loop::seconds_since(epoch_start) - (c.mbpo_method() ? model_s : 0.0);
    state.SetIterationTime(loop_s);
  }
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
