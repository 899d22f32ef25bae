// roofline_ratio = (time of the same matrix products alone) / (measured time): 1 means the
// model runs at the speed of its matrix products; the rest is element-wise work and overhead.
// Transition models at the paper's sizes: batched inference at the planner's K = 1700 and one
// training step (ODE rollout MSE, WGAN-GP iteration), with the ratio to the matmul roofline.
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include "ndrl/core/torch_runtime.hpp"
#include "ndrl/dynamics/critic.hpp"
#include "ndrl/dynamics/latent_ode.hpp"
#include "ndrl/dynamics/latent_sde.hpp"
#include "ndrl/dynamics/neural_ode.hpp"
#include "ndrl/dynamics/neural_sde.hpp"
#include "ndrl/nn/init.hpp"
#include "ndrl/train/elbo.hpp"
#include "ndrl/train/fit.hpp"
#include "ndrl/train/wgan.hpp"
#include "roofline.hpp"

namespace {

using namespace ndrl;

struct Sizes {
  int S, A, T, batch, ode_hidden, sde_width;
  double dt;
  bool cartpole;
};
const Sizes kHopper{12, 3, 10, 128, 3, 100, 0.008, false};
const Sizes kCartPole{4, 1, 20, 256, 4, 32, 0.02, true};

dynamics::NeuralOdeConfig ode_config(const Sizes& s) {
  dynamics::NeuralOdeConfig c;
  c.n_hidden = s.ode_hidden;
  return c;
}

std::vector<std::int64_t> ode_widths(const Sizes& s) {
  std::vector<std::int64_t> w{s.S + s.A};
  for (int i = 0; i < s.ode_hidden; ++i) w.push_back(100);
  w.push_back(s.S);
  return w;
}

void BM_OdeStepK1700(benchmark::State& state) {
  configure_runtime(1);
  const Sizes s = kHopper;
  dynamics::NeuralOde ode({s.S, s.A, s.dt}, ode_config(s));
  torch::NoGradGuard no_grad;
  const auto obs = torch::randn({1700, s.S}), act = torch::rand({1700, s.A});
  for (auto _ : state) benchmark::DoNotOptimize(ode.next(obs, act).data_ptr<float>());
  const double roof = bench::mlp_forward_roofline_s(1700, ode_widths(s));
  state.counters["transitions/s"] = benchmark::Counter(1700.0 * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["roofline_ratio"] = benchmark::Counter(roof * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_SdeStepK1700(benchmark::State& state) {
  configure_runtime(1);
  const Sizes s = kHopper;
  auto ode = std::make_shared<dynamics::NeuralOde>(dynamics::ModelDims{s.S, s.A, s.dt}, ode_config(s));
  dynamics::NeuralSde sde(ode, dynamics::NeuralSdeConfig{});
  auto gen = nn::make_generator(1);
  torch::NoGradGuard no_grad;
  const dynamics::ModelState st{torch::randn({1700, s.S}), {}};
  const auto act = torch::rand({1700, s.A});
  for (auto _ : state) benchmark::DoNotOptimize(sde.step(st, act, gen).obs.data_ptr<float>());
  const double roof = bench::mlp_forward_roofline_s(1700, ode_widths(s)) +
                      bench::mlp_forward_roofline_s(1700, {s.S + s.A, 100, 100, s.S});
  state.counters["transitions/s"] = benchmark::Counter(1700.0 * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["roofline_ratio"] = benchmark::Counter(roof * state.iterations(), benchmark::Counter::kIsRate);
}

// The latent models' planning step at K = 1700: transform, 4 field evaluations (3/8 RK4),
// emission; the L-SDE adds the diffusion and its own emission.
std::vector<std::int64_t> field_widths() { return {128, 128, 128, 128}; }

void BM_LatentOdeStepK1700(benchmark::State& state) {
  configure_runtime(1);
  const Sizes s = kHopper;
  dynamics::LatentOde lode({s.S, s.A, s.dt}, dynamics::LatentOdeConfig{});
  auto gen = nn::make_generator(3);
  torch::NoGradGuard no_grad;
  const auto st = lode.init(torch::randn({1700, s.S}), gen);
  const auto act = torch::rand({1700, s.A});
  for (auto _ : state) benchmark::DoNotOptimize(lode.step(st, act, c10::nullopt).obs.data_ptr<float>());
  const double roof = bench::matmul_seconds(1700, s.A + 128 + s.S, 128) +
                      4 * bench::mlp_forward_roofline_s(1700, field_widths()) + bench::matmul_seconds(1700, 128, s.S);
  state.counters["transitions/s"] = benchmark::Counter(1700.0 * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["roofline_ratio"] = benchmark::Counter(roof * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_LatentSdeStepK1700(benchmark::State& state) {
  configure_runtime(1);
  const Sizes s = kHopper;
  auto lode = std::make_shared<dynamics::LatentOde>(dynamics::ModelDims{s.S, s.A, s.dt}, dynamics::LatentOdeConfig{});
  dynamics::LatentSde lsde(lode, dynamics::LatentSdeConfig{});
  auto gen = nn::make_generator(4);
  torch::NoGradGuard no_grad;
  const auto st = lsde.init(torch::randn({1700, s.S}), gen);
  const auto act = torch::rand({1700, s.A});
  for (auto _ : state) benchmark::DoNotOptimize(lsde.step(st, act, gen).obs.data_ptr<float>());
  const double roof = bench::matmul_seconds(1700, s.A + 128 + s.S, 128) +
                      4 * bench::mlp_forward_roofline_s(1700, field_widths()) +
                      bench::mlp_forward_roofline_s(1700, {s.A + s.S + 128, 100, 100, 128}) +
                      bench::matmul_seconds(1700, 128, s.S);
  state.counters["transitions/s"] = benchmark::Counter(1700.0 * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["roofline_ratio"] = benchmark::Counter(roof * state.iterations(), benchmark::Counter::kIsRate);
}

void OdeTrainStep(benchmark::State& state, const Sizes& s) {
  configure_runtime(1);
  dynamics::NeuralOde ode({s.S, s.A, s.dt}, ode_config(s));
  torch::optim::Adam opt(ode.parameters(), torch::optim::AdamOptions(1e-3).weight_decay(s.cartpole ? 0.0 : 1e-3));
  const train::WindowSet batch{torch::randn({s.batch, s.T, s.S}), torch::rand({s.batch, s.T, s.A})};
  const auto loss = train::rollout_mse_loss(ode);
  for (auto _ : state) {
    const auto l = loss(batch, true);
    opt.zero_grad();
    l.loss.backward();
    opt.step();
  }
  // forward + backward ~ 3x the forward products, over T - 1 steps.
  const double roof = 3.0 * (s.T - 1) * bench::mlp_forward_roofline_s(s.batch, ode_widths(s));
  state.counters["roofline_ratio"] = benchmark::Counter(roof * state.iterations(), benchmark::Counter::kIsRate);
}
void BM_OdeTrainStepHopper(benchmark::State& state) { OdeTrainStep(state, kHopper); }
void BM_OdeTrainStepCartPole(benchmark::State& state) { OdeTrainStep(state, kCartPole); }

void GanIteration(benchmark::State& state, const Sizes& s) {
  configure_runtime(1);
  auto ode = std::make_shared<dynamics::NeuralOde>(dynamics::ModelDims{s.S, s.A, s.dt}, ode_config(s));
  for (auto& p : ode->parameters()) p.requires_grad_(false);
  dynamics::NeuralSdeConfig sc;
  sc.width = s.sde_width;
  dynamics::NeuralSde sde(ode, sc);
  dynamics::CriticConfig cc;
  if (s.cartpole) {
    cc.hidden.assign(5, 100);
    cc.activation = nn::Activation::leaky_relu;
    cc.layer_norm = false;
    cc.tanh_output = true;
    cc.include_actions = true;
  }
  dynamics::WganCritic critic(s.S, s.A, s.T, cc);
  torch::optim::Adam g(sde.generator_parameters(), torch::optim::AdamOptions(8e-4).betas({0.0, 0.9}));
  torch::optim::Adam d(critic->parameters(), torch::optim::AdamOptions(4e-5).betas({0.0, 0.9}));
  const train::WindowSet batch{torch::randn({s.batch, s.T, s.S}), torch::rand({s.batch, s.T, s.A})};
  auto gen = nn::make_generator(2);
  train::WganConfig wc;
  wc.batch = s.batch;
  for (auto _ : state) train::train_wgan(sde, critic, g, d, [&](int) { return batch; }, 1, wc, gen, nullptr, "gan");
}
void BM_GanIterationHopper(benchmark::State& state) { GanIteration(state, kHopper); }
void BM_GanIterationCartPole(benchmark::State& state) { GanIteration(state, kCartPole); }

// One ELBO update of the L-ODE (teacher forcing, batch 128, T = 10) at hopper sizes.
void BM_ElboTrainStepHopper(benchmark::State& state) {
  configure_runtime(1);
  const Sizes s = kHopper;
  dynamics::LatentOde lode({s.S, s.A, s.dt}, dynamics::LatentOdeConfig{});
  torch::optim::Adam opt(lode.parameters(), torch::optim::AdamOptions(1e-3).weight_decay(1e-3));
  const train::WindowSet batch{torch::randn({s.batch, s.T, s.S}), torch::rand({s.batch, s.T, s.A})};
  const auto loss = train::elbo_loss(lode, nn::make_generator(5));
  for (auto _ : state) {
    const auto l = loss(batch, true);
    opt.zero_grad();
    l.loss.backward();
    opt.step();
  }
}

// One WGAN-GP iteration of the L-SDE (drift frozen, batch 128, T = 10) at hopper sizes.
void BM_LatentGanIterationHopper(benchmark::State& state) {
  configure_runtime(1);
  const Sizes s = kHopper;
  auto lode = std::make_shared<dynamics::LatentOde>(dynamics::ModelDims{s.S, s.A, s.dt}, dynamics::LatentOdeConfig{});
  for (auto& p : lode->parameters()) p.requires_grad_(false);
  dynamics::LatentSde lsde(lode, dynamics::LatentSdeConfig{});
  dynamics::WganCritic critic(s.S, s.A, s.T, dynamics::CriticConfig{});
  torch::optim::Adam g(lsde.generator_parameters(), torch::optim::AdamOptions(8e-4).betas({0.0, 0.9}));
  torch::optim::Adam d(critic->parameters(), torch::optim::AdamOptions(4e-5).betas({0.0, 0.9}));
  const train::WindowSet batch{torch::randn({s.batch, s.T, s.S}), torch::rand({s.batch, s.T, s.A})};
  auto gen = nn::make_generator(6);
  train::WganConfig wc;
  for (auto _ : state) train::train_wgan(lsde, critic, g, d, [&](int) { return batch; }, 1, wc, gen, nullptr, "gan");
}

}  // namespace

BENCHMARK(BM_ElboTrainStepHopper)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LatentGanIterationHopper)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OdeStepK1700)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SdeStepK1700)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LatentOdeStepK1700)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LatentSdeStepK1700)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OdeTrainStepHopper)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OdeTrainStepCartPole)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GanIterationHopper)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GanIterationCartPole)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
