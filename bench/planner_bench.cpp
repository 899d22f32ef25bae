// The MPC planner's call (mujoco-pipeline.md §5) at the paper's sizes, K = 1700, H = 10, for
// hopper (S = 12, A = 3) and walker2d (S = 18, A = 6) and every model kind, on one thread; and
// the plan's parts alone (the H + 1 actor samples, the H model steps, the twin-critic pass) to
// locate its time.
//
// Counters: ms_per_call; GFLOP_per_s over the plan's matrix products; roofline_ratio = (time of the same
// matrix products in isolation, roofline.hpp: oneDNN packed float32, or bf16 for bf16 plans) /
// (measured time). The hopper N-SDE and L-SDE plans also run in bf16 (planning.precision) and on
// two threads; those on two threads are timed in wall time against half the one-thread bound. Per plan the products are
// H + 1 actor passes (S -> 256 -> 256 -> two A heads), H model steps (see model_products) and
// one twin-critic pass ((S + A) -> 256 -> 256 -> 1, twice).
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "ndrl/agents/mpc_planner.hpp"
#include "ndrl/agents/sac.hpp"
#include "ndrl/core/torch_runtime.hpp"
#include "ndrl/dynamics/latent_ode.hpp"
#include "ndrl/dynamics/latent_sde.hpp"
#include "ndrl/dynamics/neural_ode.hpp"
#include "ndrl/dynamics/neural_sde.hpp"
#include "ndrl/envs/registry.hpp"
#include "ndrl/nn/fused.hpp"
#include "ndrl/nn/init.hpp"
#include "roofline.hpp"

namespace {

using namespace ndrl;

constexpr std::int64_t kPopulation = 1700, kHorizon = 10;

// One [m, k] x [k, n] product, `count` times.
struct Product {
  std::int64_t m, k, n, count;
};
using Products = std::vector<Product>;

void add_mlp(Products& out, const std::vector<std::int64_t>& widths, std::int64_t count) {
  for (std::size_t i = 0; i + 1 < widths.size(); ++i) out.push_back({kPopulation, widths[i], widths[i + 1], count});
}

// One model step on K rows, per kind (the classes in src/ndrl/dynamics/).
Products model_products(const std::string& kind, std::int64_t S, std::int64_t A) {
  Products p;
  const std::int64_t L = 128;
  if (kind == "ode" || kind == "sde") add_mlp(p, {S + A, 100, 100, 100, S}, 1);  // Euler drift
  if (kind == "sde") add_mlp(p, {S + A, 100, 100, S}, 1);                        // diffusion
  if (kind == "lode" || kind == "lsde") {
    add_mlp(p, {A + L + S, L}, 1);          // transform
    add_mlp(p, {L, 128, 128, L}, 4);        // f_z, 4 evaluations (3/8-rule RK4)
    add_mlp(p, {L, S}, 1);                  // emission (E, or E_sigma for the L-SDE)
  }
  if (kind == "lsde") add_mlp(p, {A + S + L, 100, 100, L}, 1);  // diffusion
  return p;
}

Products actor_products(std::int64_t S, std::int64_t A, std::int64_t passes) {
  Products p;
  add_mlp(p, {S, 256, 256}, passes);
  add_mlp(p, {256, A}, 2 * passes);  // mean and log_std heads
  return p;
}

Products critic_products(std::int64_t S, std::int64_t A) {
  Products p;
  add_mlp(p, {S + A, 256, 256, 1}, 2);
  return p;
}

Products scaled(Products p, std::int64_t times) {
  for (auto& q : p) q.count *= times;
  return p;
}

Products joined(std::vector<Products> parts) {
  Products all;
  for (const auto& p : parts) all.insert(all.end(), p.begin(), p.end());
  return all;
}

double flops(const Products& products) {
  double f = 0;
  for (const auto& p : products) f += 2.0 * p.m * p.k * p.n * p.count;
  return f;
}

// Each shape is timed once per process: benchmark runs a function several times while it sizes
// the iteration count.
double roofline_s(const Products& products, nn::Precision precision) {
  static std::map<std::tuple<std::int64_t, std::int64_t, std::int64_t, nn::Precision>, double> seconds;
  double s = 0;
  for (const auto& p : products) {
    const auto shape = std::make_tuple(p.m, p.k, p.n, precision);
    auto it = seconds.find(shape);
    if (it == seconds.end())
      it = seconds.emplace(shape, bench::matmul_seconds(p.m, p.k, p.n, 0.05, precision)).first;
    s += p.count * it->second;
  }
  return s;
}

// Counters from the CPU time of the timed loop (the CPU column; the roofline is CPU time too), as
// plain numbers rather than rates.
void set_counters(benchmark::State& state, const Products& products, double elapsed_s,
                  nn::Precision precision = nn::Precision::f32, int threads = 1) {
  const double per_call_s = elapsed_s / static_cast<double>(state.iterations());
  state.counters["ms_per_call"] = 1e3 * per_call_s;
  state.counters["GFLOP_per_s"] = 1e-9 * flops(products) / per_call_s;
  state.counters["roofline_ratio"] = roofline_s(products, precision) / threads / per_call_s;
}

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}


// A planner, an agent and a model (default initialisation) at one env's sizes.
struct Setup {
  envs::EnvSpec spec;
  std::shared_ptr<dynamics::TransitionModel> model;
  std::unique_ptr<agents::Sac> agent;
  std::unique_ptr<agents::MpcPlanner> planner;
  dynamics::ModelState start;
  at::Generator gen = nn::make_generator(1);

  Setup(const std::string& env, const std::string& kind, nn::Precision precision = nn::Precision::f32)
      : spec(envs::make_env(env, 0)->spec()) {
    const dynamics::ModelDims dims{spec.obs_dim, spec.act_dim, spec.dt_s};
    auto init_gen = nn::make_generator(2);
    if (kind == "ode" || kind == "sde") {
      auto ode = std::make_shared<dynamics::NeuralOde>(dims, dynamics::NeuralOdeConfig{});
      nn::init_default(*ode, init_gen);
      model = ode;
      if (kind == "sde") model = std::make_shared<dynamics::NeuralSde>(ode, dynamics::NeuralSdeConfig{});
    } else {
      auto lode = std::make_shared<dynamics::LatentOde>(dims, dynamics::LatentOdeConfig{});
      nn::init_default(*lode, init_gen);
      model = lode;
      if (kind == "lsde") {
        auto lsde = std::make_shared<dynamics::LatentSde>(lode, dynamics::LatentSdeConfig{});
        lsde->init_generator(init_gen);
        model = lsde;
      }
    }
    agent = std::make_unique<agents::Sac>(agents::SacDims::from_env(spec), agents::SacConfig::mujoco(spec.family), 3);
    agents::MpcConfig config;
    config.population = static_cast<int>(kPopulation);
    config.horizon = static_cast<int>(kHorizon);
    config.precision = precision;
    planner = std::make_unique<agents::MpcPlanner>(config, spec);
    start = model->init(at::normal(0.0, 1.0, {1, spec.obs_dim}, init_gen), init_gen);
  }
};

void Plan(benchmark::State& state, const std::string& env, const std::string& kind,
          nn::Precision precision = nn::Precision::f32, int threads = 1) {
  configure_runtime(threads);
  Setup s(env, kind, precision);
  const auto stats = s.model->standardizer();
  s.planner->plan(*s.model, s.start, *s.agent, stats, s.gen);  // packs the weights, once
  auto clock = threads == 1 ? &bench::cpu_seconds : &wall_seconds;
  const double start = clock();
  for (auto _ : state)
    benchmark::DoNotOptimize(s.planner->plan(*s.model, s.start, *s.agent, stats, s.gen).best_value);
  const double elapsed_s = clock() - start;
  configure_runtime(1);
  const std::int64_t S = s.spec.obs_dim, A = s.spec.act_dim;
  set_counters(state,
               joined({actor_products(S, A, kHorizon + 1), scaled(model_products(kind, S, A), kHorizon),
                       critic_products(S, A)}),
               elapsed_s, precision, threads);
}

// The plan's parts on K rows, each as often as one plan runs it, under the plan's inference mode.
void Part(benchmark::State& state, const std::string& env, const std::string& kind, const std::string& part) {
  configure_runtime(1);
  Setup s(env, kind);
  const std::int64_t S = s.spec.obs_dim, A = s.spec.act_dim;
  c10::InferenceMode inference;
  const auto obs = at::normal(0.0, 1.0, {kPopulation, S}, s.gen);  // [K, S]
  const auto actions = s.agent->act(obs, agents::ActMode::stochastic, s.gen);  // [K, A]
  const auto start = s.model->init(obs, s.gen);
  Products products;
  const double start_time = bench::cpu_seconds();
  if (part == "actor") {
    for (auto _ : state)
      for (std::int64_t h = 0; h <= kHorizon; ++h)
        benchmark::DoNotOptimize(s.agent->act(obs, agents::ActMode::stochastic, s.gen));  // as the planner
    products = actor_products(S, A, kHorizon + 1);
  } else if (part == "model") {
    for (auto _ : state) {
      auto m = start;
      for (std::int64_t h = 0; h < kHorizon; ++h) m = s.model->step(m, actions, s.gen);
      benchmark::DoNotOptimize(m.obs);
    }
    products = scaled(model_products(kind, S, A), kHorizon);
  } else {
    for (auto _ : state) benchmark::DoNotOptimize(s.agent->q_min(obs, actions));
    products = critic_products(S, A);
  }
  set_counters(state, products, bench::cpu_seconds() - start_time);
}

void register_all() {
  const std::vector<std::pair<std::string, std::string>> envs{{"hopper", "hopper-gauss-wind"},
                                                              {"walker2d", "walker2d-gauss-wind"}};
  const std::vector<std::string> kinds{"ode", "sde", "lode", "lsde"};
  for (const auto& [label, env] : envs)
    for (const auto& kind : kinds)
      benchmark::RegisterBenchmark(("BM_Plan/" + label + "/" + kind).c_str(),
                                   [env = env, kind](benchmark::State& st) { Plan(st, env, kind); })
          ->Unit(benchmark::kMillisecond);
  for (const std::string kind : {"sde", "lsde"}) {
    if (nn::cpu_runs_bf16() && nn::fused_inference_enabled())
      benchmark::RegisterBenchmark(("BM_Plan/hopper/" + kind + "/bf16").c_str(), [kind](benchmark::State& st) {
        Plan(st, "hopper-gauss-wind", kind, nn::Precision::bf16);
      })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_Plan/hopper/" + kind + "/threads:2").c_str(), [kind](benchmark::State& st) {
      Plan(st, "hopper-gauss-wind", kind, nn::Precision::f32, 2);
    })->Unit(benchmark::kMillisecond)->UseRealTime();
  }
  for (const auto& [label, env] : envs) {
    benchmark::RegisterBenchmark(("BM_PlanPart/" + label + "/actor").c_str(),
                                 [env = env](benchmark::State& st) { Part(st, env, "ode", "actor"); })
        ->Unit(benchmark::kMillisecond);
    for (const auto& kind : kinds)
      benchmark::RegisterBenchmark(("BM_PlanPart/" + label + "/model_" + kind).c_str(),
                                   [env = env, kind](benchmark::State& st) { Part(st, env, kind, "model"); })
          ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_PlanPart/" + label + "/critic").c_str(),
                                 [env = env](benchmark::State& st) { Part(st, env, "ode", "critic"); })
        ->Unit(benchmark::kMillisecond);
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
