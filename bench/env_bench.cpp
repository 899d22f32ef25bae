// Env steps per second through MujocoEnv::step, against the same physics driven directly
// through the MuJoCo C API on a copy of the same model. The difference is what the env adds
// (observation, reward, health test, bookkeeping); the target is at most 10%.
//
// Both loops replay one fixed script: the same random actions, and resets where the env's
// episodes ended. The plain-MuJoCo loop also draws the same noise and reset values from the
// same streams, so both compute the same trajectory; main() checks that before timing.
//
// On a shared machine, interleave the two so that load changes hit both alike:
//   bench_envs --benchmark_repetitions=10 --benchmark_enable_random_interleaving=true \
//              --benchmark_min_time=0.2 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ndrl/core/rng.hpp"
#include "ndrl/envs/mujoco_env.hpp"

namespace {

using ndrl::Rng;
using ndrl::envs::Action;
using ndrl::envs::MujocoEnv;
using ndrl::envs::MujocoTask;

constexpr std::uint64_t kSeed = 7;
constexpr int kScriptSteps = 4000;
const char* const kTasks[] = {"swimmer-stiff", "hopper-gauss-wind", "walker2d-gauss-wind"};

std::unique_ptr<MujocoEnv> make(const std::string& name) {
  return ndrl::envs::make_mujoco_env(name, YAML::Node(), kSeed);
}

struct Script {
  std::vector<Action> actions;
  std::vector<char> episode_ends;  // [t]: the env's episode ended at step t
};

const Script& script_for(const std::string& name) {
  static std::map<std::string, Script> scripts;
  auto [it, inserted] = scripts.try_emplace(name);
  if (!inserted) return it->second;
  auto env = make(name);
  env->reset(kSeed);
  Rng rng(123);
  for (int t = 0; t < kScriptSteps; ++t) {
    Action a(static_cast<std::size_t>(env->spec().act_dim));
    for (auto& v : a) v = static_cast<float>(rng.uniform(-1.0, 1.0));
    const auto r = env->step(a);
    const bool ends = r.terminated || r.truncated;
    it->second.actions.push_back(a);
    it->second.episode_ends.push_back(ends);
    if (ends) env->reset();
  }
  return it->second;
}

// The env's physics, written against the bare C API: ctrl, per-frame noise, frame_skip x
// mj_step, one mj_rnePostConstraint; resets as the env does them.
class PlainMujoco {
 public:
  explicit PlainMujoco(const MujocoEnv& env)
      : task_(env.task()), params_(env.params()), model_(mj_copyModel(nullptr, env.model())),
        data_(mj_makeData(model_)) {}
  ~PlainMujoco() {
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }
  PlainMujoco(const PlainMujoco&) = delete;
  PlainMujoco& operator=(const PlainMujoco&) = delete;

  void reset(std::optional<std::uint64_t> seed) {
    if (seed) {
      reset_rng_ = Rng::derive(*seed, "env.reset");
      noise_rng_ = Rng::derive(*seed, "env.noise");
    }
    mju_zero3(model_->opt.wind);  // the env restores the noise-free values at reset
    model_->jnt_stiffness[3] = 0.0;
    mj_resetData(model_, data_);
    const double c = params_.reset_noise_scale;
    for (int i = 0; i < model_->nq; ++i) data_->qpos[i] = model_->qpos0[i] + reset_rng_.uniform(-c, c);
    for (int i = 0; i < model_->nv; ++i) data_->qvel[i] = reset_rng_.uniform(-c, c);
    mj_forward(model_, data_);
  }

  void step(const Action& action) {
    for (int u = 0; u < model_->nu; ++u) data_->ctrl[u] = action[static_cast<std::size_t>(u)];
    for (int frame = 0; frame < params_.frame_skip; ++frame) {
      if (params_.noise_std != 0.0) {
        const double value = params_.noise_std * noise_rng_.normal();
        if (task_ == MujocoTask::swimmer) {
          model_->jnt_stiffness[3] = value;
        } else {
          model_->opt.wind[0] = model_->opt.wind[1] = model_->opt.wind[2] = value;
        }
      }
      mj_step(model_, data_);
    }
    mj_rnePostConstraint(model_, data_);
  }

  const mjData* data() const { return data_; }

 private:
  MujocoTask task_;
  ndrl::envs::MujocoParams params_;
  mjModel* model_;
  mjData* data_;
  Rng reset_rng_{0}, noise_rng_{0};
};

void BM_Env(benchmark::State& state, const std::string& name) {
  const Script& script = script_for(name);
  auto env = make(name);
  env->reset(kSeed);
  std::size_t t = 0;
  for (auto _ : state) {
    const auto r = env->step(script.actions[t]);
    benchmark::DoNotOptimize(r.reward);
    if (r.terminated || r.truncated) env->reset();
    if (++t == script.actions.size()) {
      t = 0;
      env->reset(kSeed);
    }
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_PlainMujoco(benchmark::State& state, const std::string& name) {
  const Script& script = script_for(name);
  auto env = make(name);
  PlainMujoco sim(*env);
  sim.reset(kSeed);
  std::size_t t = 0;
  for (auto _ : state) {
    sim.step(script.actions[t]);
    benchmark::DoNotOptimize(sim.data()->qpos[0]);
    if (script.episode_ends[t]) sim.reset(std::nullopt);
    if (++t == script.actions.size()) {
      t = 0;
      sim.reset(kSeed);
    }
  }
  state.SetItemsProcessed(state.iterations());
}

// Both loops must compute the same trajectory, or the comparison is not of the same work.
bool same_trajectory(const std::string& name) {
  const Script& script = script_for(name);
  auto env = make(name);
  PlainMujoco sim(*env);
  env->reset(kSeed);
  sim.reset(kSeed);
  for (std::size_t t = 0; t < script.actions.size(); ++t) {
    const auto r = env->step(script.actions[t]);
    sim.step(script.actions[t]);
    for (int i = 0; i < env->model()->nq; ++i)
      if (env->data()->qpos[i] != sim.data()->qpos[i]) {
        std::fprintf(stderr, "%s: plain MuJoCo loop diverges from the env at step %zu\n", name.c_str(), t);
        return false;
      }
    if (r.terminated || r.truncated) env->reset();
    if (script.episode_ends[t]) sim.reset(std::nullopt);
  }
  return true;
}

// Keeps each benchmark's items/s (the median when repetitions are asked for).
class RateReporter : public benchmark::ConsoleReporter {
 public:
  RateReporter() : ConsoleReporter(::isatty(STDOUT_FILENO) ? OO_Defaults : OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& run : runs) {
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      if (run.run_type != Run::RT_Iteration && !median) continue;
      const auto counter = run.counters.find("items_per_second");
      if (counter != run.counters.end()) rates[run.run_name.function_name] = counter->second.value;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> rates;
};

}  // namespace

int main(int argc, char** argv) {
  for (const char* task : kTasks) {
    if (!same_trajectory(task)) return 1;
    benchmark::RegisterBenchmark((std::string("env/") + task).c_str(), BM_Env, std::string(task));
    benchmark::RegisterBenchmark((std::string("plain_mujoco/") + task).c_str(), BM_PlainMujoco, std::string(task));
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RateReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\nenv overhead over plain MuJoCo (target <= 10%%):\n");
  for (const char* task : kTasks) {
    const auto env = reporter.rates.find(std::string("env/") + task);
    const auto raw = reporter.rates.find(std::string("plain_mujoco/") + task);
    if (env == reporter.rates.end() || raw == reporter.rates.end()) continue;
    std::printf("  %-22s env %9.0f steps/s  plain %9.0f steps/s  time ratio %.3f  overhead %+.1f%%\n", task,
                env->second, raw->second, raw->second / env->second, 100.0 * (raw->second / env->second - 1.0));
  }
  benchmark::Shutdown();
  return 0;
}
