// SAC at the paper's sizes: one update (sample + critic, actor and target steps) at the CartPole
// preset (batch 32, hidden 200) and the MuJoCo hopper preset (batch 128, hidden 256); the
// planner's calls at K = 1700 rows (actor sample, twin-Q minimum); and the twin-critic layout
// (one batched module, as agents/sac.cpp uses, against two separate MLPs).
//
// roofline_ratio = (time of the same matrix products alone) / (measured time). For an update the
// products are estimated as 4 actor forwards (a' and a~ forwards, a~ backward) plus 6 forwards
// per Q network (target, critic forward + backward with weight gradients, critic forward +
// input-gradient backward for the actor loss).
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include "ndrl/agents/replay_buffer.hpp"
#include "ndrl/agents/sac_cartpole_loop.hpp"
#include "ndrl/dynamics/learned_env.hpp"
#include "ndrl/dynamics/neural_ode.hpp"
#include "ndrl/envs/registry.hpp"
#include "ndrl/agents/sac.hpp"
#include "ndrl/core/rng.hpp"
#include "ndrl/core/torch_runtime.hpp"
#include "ndrl/nn/init.hpp"
#include "roofline.hpp"

namespace {

using namespace ndrl;

struct Preset {
  int S, A;
  agents::SacConfig config;
};
Preset cartpole() { return {4, 1, agents::SacConfig::cartpole()}; }
Preset hopper() { return {12, 3, agents::SacConfig::mujoco(envs::Family::hopper)}; }

double actor_forward_roofline_s(std::int64_t rows, const Preset& p) {
  const std::int64_t h = p.config.hidden;
  return bench::mlp_forward_roofline_s(rows, {p.S, h, h}) + 2 * bench::matmul_seconds(rows, h, p.A);
}
double q_forward_roofline_s(std::int64_t rows, const Preset& p) {
  const std::int64_t h = p.config.hidden;
  return bench::mlp_forward_roofline_s(rows, {p.S + p.A, h, h, 1});
}

agents::ReplayBuffer filled_buffer(const Preset& p, std::int64_t n) {
  agents::ReplayBuffer buffer(n, p.S, p.A);
  Rng rng(1);
  std::vector<float> s(p.S), a(p.A), s2(p.S);
  for (std::int64_t i = 0; i < n; ++i) {
    for (auto& v : s) v = static_cast<float>(rng.normal());
    for (auto& v : a) v = static_cast<float>(rng.uniform(-1.0, 1.0));
    for (auto& v : s2) v = static_cast<float>(rng.normal());
    buffer.push(s, a, 1.0, s2, i % 50 == 49);
  }
  return buffer;
}

void SacUpdate(benchmark::State& state, const Preset& p) {
  configure_runtime(1);
  agents::Sac sac({p.S, p.A}, p.config, 0);
  const auto buffer = filled_buffer(p, 20000);
  Rng rng(2);
  auto gen = nn::make_generator(3);
  for (auto _ : state) benchmark::DoNotOptimize(sac.update(buffer.sample(p.config.batch, rng), gen).critic_loss);
  const std::int64_t b = p.config.batch;
  const double roof = 4 * actor_forward_roofline_s(b, p) + 12 * q_forward_roofline_s(b, p);
  state.counters["updates/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["roofline_ratio"] = benchmark::Counter(roof * state.iterations(), benchmark::Counter::kIsRate);
}
void BM_SacUpdateCartPole(benchmark::State& state) { SacUpdate(state, cartpole()); }
void BM_SacUpdateHopper(benchmark::State& state) { SacUpdate(state, hopper()); }

// The planner's H + 1 actor calls per real step: stochastic samples for K = 1700 rows.
void BM_ActorSampleK1700Hopper(benchmark::State& state) {
  configure_runtime(1);
  const Preset p = hopper();
  agents::Sac sac({p.S, p.A}, p.config, 0);
  auto gen = nn::make_generator(4);
  const auto obs = at::randn({1700, p.S}, gen);
  for (auto _ : state) benchmark::DoNotOptimize(sac.act(obs, agents::ActMode::stochastic, gen).data_ptr<float>());
  state.counters["rows/s"] = benchmark::Counter(1700.0 * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["roofline_ratio"] =
      benchmark::Counter(actor_forward_roofline_s(1700, p) * state.iterations(), benchmark::Counter::kIsRate);
}

// The planner's terminal value: min(Q1, Q2) of the online critic on K = 1700 rows.
void BM_QMinK1700Hopper(benchmark::State& state) {
  configure_runtime(1);
  const Preset p = hopper();
  agents::Sac sac({p.S, p.A}, p.config, 0);
  auto gen = nn::make_generator(8);
  const auto obs = at::randn({1700, p.S}, gen), act = at::rand({1700, p.A}, gen) * 2 - 1;
  c10::InferenceMode inference;  // as the planner computes its terminal values (fused critic)
  for (auto _ : state) benchmark::DoNotOptimize(sac.q_min(obs, act).data_ptr<float>());
  state.counters["rows/s"] = benchmark::Counter(1700.0 * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["roofline_ratio"] =
      benchmark::Counter(2 * q_forward_roofline_s(1700, p) * state.iterations(), benchmark::Counter::kIsRate);
}

// Twin-critic layout: a critic training step (forward, MSE to a target, backward, Adam) and a
// forward at K = 1700, for the stacked module and for two separate MLPs of the same sizes.
struct TwoMlps {
  nn::Mlp q1, q2;
  TwoMlps(int in, int h)
      : q1(nn::MlpSpec::uniform(in, 1, h, 2, nn::Activation::relu)),
        q2(nn::MlpSpec::uniform(in, 1, h, 2, nn::Activation::relu)) {
    auto gen = nn::make_generator(5);
    nn::init_xavier(*q1, gen);
    nn::init_xavier(*q2, gen);
  }
  at::Tensor forward(const at::Tensor& s, const at::Tensor& a) {
    const auto x = torch::cat({s, a}, -1);
    return torch::stack({q1->forward(x), q2->forward(x)});
  }
  std::vector<at::Tensor> parameters() const {
    auto p = q1->parameters();
    for (auto& t : q2->parameters()) p.push_back(t);
    return p;
  }
};

template <class Critic>
void CriticStep(benchmark::State& state, Critic& critic, std::vector<at::Tensor> params, const Preset& p) {
  torch::optim::Adam opt(params, torch::optim::AdamOptions(1e-3));
  const std::int64_t b = p.config.batch;
  auto gen = nn::make_generator(6);
  const auto s = at::randn({b, p.S}, gen), a = at::rand({b, p.A}, gen), y = at::randn({b, 1}, gen);
  for (auto _ : state) {
    const auto loss = (critic.forward(s, a) - y).square().mean({1, 2}).sum();
    opt.zero_grad();
    loss.backward();
    opt.step();
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

template <class Critic>
void CriticForwardK1700(benchmark::State& state, Critic& critic, const Preset& p) {
  torch::NoGradGuard no_grad;
  auto gen = nn::make_generator(7);
  const auto s = at::randn({1700, p.S}, gen), a = at::rand({1700, p.A}, gen);
  for (auto _ : state) {
    const at::Tensor q = critic.forward(s, a);
    benchmark::DoNotOptimize(q.data_ptr<float>());
  }
  state.counters["rows/s"] = benchmark::Counter(1700.0 * state.iterations(), benchmark::Counter::kIsRate);
}

struct Stacked {
  agents::TwinQ q;
  at::Tensor forward(const at::Tensor& s, const at::Tensor& a) { return q->forward(s, a); }
};

void TwinLayout(benchmark::State& state, const Preset& p, bool stacked, bool train) {
  configure_runtime(1);
  if (stacked) {
    Stacked c{agents::TwinQ(p.S, p.A, p.config.hidden)};
    auto gen = nn::make_generator(5);
    c.q->reset_parameters(gen);
    train ? CriticStep(state, c, c.q->parameters(), p) : CriticForwardK1700(state, c, p);
  } else {
    TwoMlps c(p.S + p.A, p.config.hidden);
    train ? CriticStep(state, c, c.parameters(), p) : CriticForwardK1700(state, c, p);
  }
}
void BM_CriticStepCartPole_Stacked(benchmark::State& s) { TwinLayout(s, cartpole(), true, true); }
void BM_CriticStepCartPole_TwoMlps(benchmark::State& s) { TwinLayout(s, cartpole(), false, true); }
void BM_CriticStepHopper_Stacked(benchmark::State& s) { TwinLayout(s, hopper(), true, true); }
void BM_CriticStepHopper_TwoMlps(benchmark::State& s) { TwinLayout(s, hopper(), false, true); }
void BM_CriticForwardK1700Hopper_Stacked(benchmark::State& s) { TwinLayout(s, hopper(), true, false); }
void BM_CriticForwardK1700Hopper_TwoMlps(benchmark::State& s) { TwinLayout(s, hopper(), false, false); }

// The whole CartPole experiment loop (envs-and-cartpole.md §7.3): SAC acting, one update per
// step, the env step, in the real stochastic CartPole and inside an N-ODE (4 x 100, untrained:
// the cost does not depend on the weights), from a buffer already past the batch size.
// Reported as training env steps per second.
void SacCartPoleLoop(benchmark::State& state, bool learned) {
  auto real = envs::make_env("stoch-cartpole", 1);
  std::unique_ptr<envs::Env> env;
  if (learned) {
    dynamics::NeuralOdeConfig ode_config;
    ode_config.n_hidden = 4;
    auto ode = std::make_shared<dynamics::NeuralOde>(dynamics::ModelDims{4, 1, 0.02}, ode_config);
    auto gen = nn::make_generator(2);
    nn::init_default(*ode, gen);
    env = std::make_unique<dynamics::LearnedEnv>(envs::make_env("stoch-cartpole", 3), ode, envs::TaskOptions{}, false, 4);
  } else {
    env = envs::make_env("stoch-cartpole", 3);
  }
  agents::Sac agent(agents::SacDims::from_env(real->spec()), agents::SacConfig::cartpole(), 5);
  agents::SacCartPoleLoopConfig loop;
  loop.n_episodes = 1000000;
  loop.random_episodes = 0;
  loop.monitor_every = 0;
  loop.final_eval_episodes = 0;
  loop.max_env_steps = 2000;
  std::int64_t steps = 0;
  for (auto _ : state) {
    const auto r = agents::train_sac_cartpole(agent, *env, *real, loop);
    steps += r.env_steps;
  }
  state.counters["env_steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
void BM_SacCartPoleLoopReal(benchmark::State& s) { SacCartPoleLoop(s, false); }
void BM_SacCartPoleLoopInNeuralOde(benchmark::State& s) { SacCartPoleLoop(s, true); }
}  // namespace

BENCHMARK(BM_SacCartPoleLoopReal)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_SacCartPoleLoopInNeuralOde)->Unit(benchmark::kMillisecond)->Iterations(2);

BENCHMARK(BM_SacUpdateCartPole)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SacUpdateHopper)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ActorSampleK1700Hopper)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QMinK1700Hopper)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CriticStepCartPole_Stacked)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CriticStepCartPole_TwoMlps)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CriticStepHopper_Stacked)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CriticStepHopper_TwoMlps)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CriticForwardK1700Hopper_Stacked)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CriticForwardK1700Hopper_TwoMlps)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
