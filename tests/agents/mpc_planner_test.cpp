// The MPC planner (mujoco-pipeline.md §5, §11 items 7-8): argmax selection, discounting and the
// terminal value against hand computations on a hand-made model, the terminal action per model
// kind, the faithful and corrected planning rewards, the real models end to end, and config checks.
//
// Latent filtering with the deterministic step (§4) is the models' job and is tested there:
// LatentModels.SdeFilterIsTheDeterministicLatentOdeStep (tests/dynamics/latent_models_test.cpp).
#include "ndrl/agents/mpc_planner.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "ndrl/agents/sac.hpp"
#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/dynamics/latent_ode.hpp"
#include "ndrl/dynamics/latent_sde.hpp"
#include "ndrl/dynamics/neural_ode.hpp"
#include "ndrl/dynamics/neural_sde.hpp"
#include "ndrl/envs/registry.hpp"
#include "ndrl/nn/fused.hpp"
#include "ndrl/nn/init.hpp"

namespace ndrl::agents {
namespace {

using dynamics::ModelDims;
using dynamics::ModelState;

// s'[0] = s[0] + dt (a[0] + s[1]), s'[1] = s[1] + 1, the other features held: the planning
// reward's forward term (s'[0] - s[0]) / dt is a[0] + s[1], known in closed form at every step.
// Deterministic; `kind` decides only which terminal action the planner's "code" mode picks.
class ShiftModel : public dynamics::TransitionModel {
 public:
  ShiftModel(ModelDims dims, std::string kind) : TransitionModel(dims), kind_(std::move(kind)) {}
  std::string kind() const override { return kind_; }
  // Stands in for the model it names: the planner asks the capability, not the kind.
  bool latent() const override { return kind_ == "lode" || kind_ == "lsde"; }
  ModelState step(const ModelState& state, const at::Tensor& action, c10::optional<at::Generator>) override {
    auto next = state.obs.clone();  // [K, S]
    next.select(1, 0).add_(dims().dt_s * (action.select(1, 0) + state.obs.select(1, 1)));
    next.select(1, 1).add_(1.0);
    return {next, state.latent};
  }

 private:
  std::string kind_;
};

const envs::EnvSpec& hopper_spec() {
  static const envs::EnvSpec spec = envs::make_env("hopper-gauss-wind", 0)->spec();
  return spec;
}

ModelDims dims_of(const envs::EnvSpec& spec) { return {spec.obs_dim, spec.act_dim, spec.dt_s}; }

std::unique_ptr<Sac> small_sac(const envs::EnvSpec& spec, std::uint64_t seed) {
  auto config = SacConfig::mujoco(spec.family);
  config.hidden = 32;
  return std::make_unique<Sac>(SacDims::from_env(spec), config, seed);
}

// min(Q1, Q2) = `value` everywhere.
void make_critic_constant(Sac& agent, double value) {
  torch::NoGradGuard no_grad;
  agent.critic()->weights().back().zero_();
  agent.critic()->biases().back().fill_(value);
}

// min(Q1, Q2)(s, a) = a[0]: hidden unit 0 of both networks carries a[0] + 10 (positive, so the
// ReLUs pass it) and the output removes the offset.
void make_critic_read_first_action(Sac& agent, int obs_dim) {
  torch::NoGradGuard no_grad;
  const auto& w = agent.critic()->weights();  // [2, in, out] per layer
  const auto& b = agent.critic()->biases();   // [2, 1, out] per layer
  for (const auto& t : w) t.zero_();
  for (const auto& t : b) t.zero_();
  w[0].select(1, obs_dim).select(1, 0).fill_(1.0);
  b[0].select(2, 0).fill_(10.0);
  w[1].select(1, 0).select(1, 0).fill_(1.0);
  w[2].select(1, 0).select(1, 0).fill_(1.0);
  b[2].fill_(-10.0);
}

// pi(.|s) = N(atanh(mean_action), exp(log_std)^2) for every s.
void make_actor_constant(Sac& agent, const std::vector<float>& mean_action, double log_std) {
  torch::NoGradGuard no_grad;
  auto& mean = agent.actor()->mean_head();
  mean->weight.zero_();
  mean->bias.copy_(torch::atanh(torch::tensor(mean_action)));
  auto& spread = agent.actor()->log_std_head();
  spread->weight.zero_();
  spread->bias.fill_(log_std);
}

MpcConfig config_of(int population, int horizon, double gamma) {
  MpcConfig c;
  c.population = population;
  c.horizon = horizon;
  c.gamma = gamma;
  return c;
}

at::Tensor start_obs(int obs_dim, double s0, double s1) {
  auto obs = torch::zeros({1, obs_dim});
  obs[0][0] = s0;
  obs[0][1] = s1;
  return obs;
}

// Hopper's planning reward with forward term `forward`: forward + 1 - 1e-3 ||a||^2.
double hopper_reward(double forward, const at::Tensor& action) {
  return forward + 1.0 - 1e-3 * action.square().sum().item<double>();
}

// H = 1: G[k] = (a_k[0] + s[1]) + 1 - 1e-3 ||a_k||^2 + gamma c over the K first actions, which
// an identically seeded generator reproduces (the plan's first draws are the actor's [K, A]).
TEST(MpcPlanner, PicksTheFirstActionOfTheBestCandidate) {
  const auto& spec = hopper_spec();
  const int K = 64;
  const double gamma = 0.9, critic_value = 2.0, s1 = 0.3;
  auto agent = small_sac(spec, 1);
  make_critic_constant(*agent, critic_value);
  ShiftModel model(dims_of(spec), "ode");
  MpcPlanner planner(config_of(K, 1, gamma), spec);
  const auto obs = start_obs(spec.obs_dim, 0.0, s1);
  const auto stats = nn::Standardizer::identity(spec.obs_dim, spec.act_dim);

  auto plan_gen = nn::make_generator(7), replay_gen = nn::make_generator(7);
  const auto result = planner.plan(model, {obs, {}}, *agent, stats, plan_gen);
  const auto candidates = agent->act(obs.expand({K, spec.obs_dim}), ActMode::stochastic, replay_gen);  // [K, A]

  std::vector<double> values(K);
  double mean_value = 0.0;
  for (int k = 0; k < K; ++k) {
    const auto a = candidates[k];
    values[k] = hopper_reward(a[0].item<double>() + s1, a) + gamma * critic_value;
    mean_value += values[k] / K;
  }
  const int best = static_cast<int>(std::max_element(values.begin(), values.end()) - values.begin());
  auto sorted = values;
  std::sort(sorted.rbegin(), sorted.rend());
  ASSERT_GT(sorted[0] - sorted[1], 1e-4) << "the best candidate must be unambiguous";
  ASSERT_NE(best, 0) << "a planner returning candidate 0 must not pass by chance";

  ASSERT_EQ(result.action.sizes(), (std::vector<std::int64_t>{1, spec.act_dim}));
  EXPECT_FALSE(result.action.is_inference());
  EXPECT_TRUE(torch::allclose(result.action[0], candidates[best], 0.0, 1e-6));
  EXPECT_NEAR(result.best_value, values[best], 1e-4);
  EXPECT_NEAR(result.mean_value, mean_value, 1e-4);
}

// All candidates identical (the actor's spread exp(-20) is below float resolution), H = 3,
// gamma = 0.9: G = sum_h gamma^h r_h + gamma^3 c with r_h = a[0] + (s[1] + h) + 1 - 1e-3 ||a||^2,
// the step index entering through the model's counter feature so that a reversed or missing
// discount shows.
TEST(MpcPlanner, DiscountedSumAndTerminalValueMatchHandComputation) {
  const auto& spec = hopper_spec();
  const int H = 3;
  const double gamma = 0.9, critic_value = -1.5, s1 = 0.25;
  auto agent = small_sac(spec, 2);
  make_actor_constant(*agent, {0.6f, -0.4f, 0.2f}, -20.0);
  make_critic_constant(*agent, critic_value);
  ShiftModel model(dims_of(spec), "ode");
  MpcPlanner planner(config_of(16, H, gamma), spec);
  const auto obs = start_obs(spec.obs_dim, 0.0, s1);
  auto gen = nn::make_generator(3);
  const auto result =
      planner.plan(model, {obs, {}}, *agent, nn::Standardizer::identity(spec.obs_dim, spec.act_dim), gen);

  const auto a = agent->act(obs, ActMode::deterministic)[0];
  double expected = 0.0;
  for (int h = 0; h < H; ++h) expected += std::pow(gamma, h) * hopper_reward(a[0].item<double>() + s1 + h, a);
  expected += std::pow(gamma, H) * critic_value;
  EXPECT_NEAR(result.best_value, expected, 1e-4);
  EXPECT_NEAR(result.mean_value, expected, 1e-4);
  EXPECT_TRUE(torch::allclose(result.action[0], a, 0.0, 1e-6));
}

// min(Q1, Q2)(s, a) = a[0] and pi = N(0, 1) before the squash, K = 1, H = 1: the terminal term
// best_value - r_0 is gamma tanh(0) = 0 at the mean action and gamma a_H[0] at a sample, where
// a_H is the plan's second actor draw.
TEST(MpcPlanner, TerminalActionIsTheMeanForStateModelsAndASampleForLatentModels) {
  const auto& spec = hopper_spec();
  const double gamma = 0.8, s1 = 0.1;
  auto agent = small_sac(spec, 4);
  make_actor_constant(*agent, {0.0f, 0.0f, 0.0f}, 0.0);
  make_critic_read_first_action(*agent, spec.obs_dim);
  const auto obs = start_obs(spec.obs_dim, 0.0, s1);
  const auto stats = nn::Standardizer::identity(spec.obs_dim, spec.act_dim);

  struct Case {
    std::string kind, terminal_action;
    bool sampled;
  };
  const Case cases[] = {{"ode", "code", false},  {"sde", "code", false},   {"lode", "code", true},
                        {"lsde", "code", true},  {"ode", "sample", true},  {"lsde", "mean", false}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.kind + " " + c.terminal_action);
    ShiftModel model(dims_of(spec), c.kind);
    auto config = config_of(1, 1, gamma);
    config.terminal_action = parse_enum<TerminalAction>("planning.terminal_action", c.terminal_action);
    MpcPlanner planner(config, spec);
    auto plan_gen = nn::make_generator(11), replay_gen = nn::make_generator(11);
    const auto result = planner.plan(model, {obs, {}}, *agent, stats, plan_gen);
    const auto first = agent->act(obs, ActMode::stochastic, replay_gen)[0];
    const auto second = agent->act(obs, ActMode::stochastic, replay_gen)[0];
    ASSERT_TRUE(torch::allclose(result.action[0], first, 0.0, 1e-6));
    ASSERT_GT(std::fabs(second[0].item<double>()), 1e-2) << "a sample must differ from the mean action 0";
    const double terminal = result.best_value - hopper_reward(first[0].item<double>() + s1, first);
    EXPECT_NEAR(terminal, c.sampled ? gamma * second[0].item<double>() : 0.0, 1e-5);
  }
}

// faithful reads the forward term on model coordinates; corrected maps them to raw units
// (x = mean + std s): with std_x = 3 the forward term triples. In the no-pos variant feature 0
// is the torso angle, and corrected reads the observed raw x-velocity (v_t + v_{t+1}) / 2, which
// the model holds constant.
TEST(MpcPlanner, CorrectedRewardUsesRawUnitsAndTheTrueForwardVelocity) {
  const double gamma = 0.9, critic_value = 0.5, s1 = 0.2;
  const std::vector<float> action{0.5f, 0.1f, -0.3f};
  struct Case {
    std::string env;
    int vx_index;  // index of the x-velocity in this variant's observation
  };
  for (const Case& c : {Case{"hopper-gauss-wind", 6}, Case{"hopper-gauss-wind-no-pos", 4}}) {
    SCOPED_TRACE(c.env);
    const auto spec = envs::make_env(c.env, 0)->spec();
    ASSERT_EQ(spec.obs_labels[static_cast<std::size_t>(c.vx_index)], "x_dot");
    auto agent = small_sac(spec, 5);
    make_actor_constant(*agent, action, -20.0);
    make_critic_constant(*agent, critic_value);
    ShiftModel model(dims_of(spec), "ode");
    auto obs = start_obs(spec.obs_dim, 0.0, s1);
    obs[0][c.vx_index] = 0.7;
    auto stats = nn::Standardizer::identity(spec.obs_dim, spec.act_dim);
    stats.obs_mean = torch::linspace(-1.0, 1.0, spec.obs_dim);
    stats.obs_std = torch::linspace(3.0, 0.5, spec.obs_dim);

    auto faithful_config = config_of(8, 1, gamma), corrected_config = faithful_config;
    corrected_config.reward = envs::RewardFeature::corrected;
    MpcPlanner faithful(faithful_config, spec), corrected(corrected_config, spec);
    auto gen = nn::make_generator(6);
    const double faithful_value = faithful.plan(model, {obs, {}}, *agent, stats, gen).best_value;
    const double corrected_value = corrected.plan(model, {obs, {}}, *agent, stats, gen).best_value;

    const auto a = agent->act(obs, ActMode::deterministic)[0];
    const double model_forward = a[0].item<double>() + s1;
    const double raw_forward = c.vx_index == 6
                                   ? stats.obs_std[0].item<double>() * model_forward
                                   : stats.obs_mean[c.vx_index].item<double>() + stats.obs_std[c.vx_index].item<double>() * 0.7;
    EXPECT_NEAR(faithful_value, hopper_reward(model_forward, a) + gamma * critic_value, 1e-4);
    EXPECT_NEAR(corrected_value, hopper_reward(raw_forward, a) + gamma * critic_value, 1e-4);
  }
}

// The four model kinds at hopper sizes: shapes, bounds, finiteness, and one seed giving one plan.
TEST(MpcPlanner, PlansWithEveryModelKind) {
  const auto& spec = hopper_spec();
  const auto dims = dims_of(spec);
  auto init_gen = nn::make_generator(20);
  auto ode = std::make_shared<dynamics::NeuralOde>(dims, dynamics::NeuralOdeConfig{});
  auto lode = std::make_shared<dynamics::LatentOde>(dims, dynamics::LatentOdeConfig{});
  nn::init_default(*ode, init_gen);
  nn::init_default(*lode, init_gen);
  auto sde = std::make_shared<dynamics::NeuralSde>(ode, dynamics::NeuralSdeConfig{});
  sde->init_generator(init_gen);
  auto lsde = std::make_shared<dynamics::LatentSde>(lode, dynamics::LatentSdeConfig{});
  lsde->init_generator(init_gen);
  const std::vector<std::shared_ptr<dynamics::TransitionModel>> models{ode, sde, lode, lsde};

  auto agent = small_sac(spec, 7);
  MpcPlanner planner(config_of(32, 4, 0.99), spec);
  const auto obs = at::normal(0.0, 1.0, {1, spec.obs_dim}, init_gen);
  for (const auto& model : models) {
    SCOPED_TRACE(model->kind());
    const auto stats = model->standardizer();
    auto plan_once = [&](std::uint64_t seed) {
      auto gen = nn::make_generator(seed);
      const auto start = model->init(obs, gen);
      return planner.plan(*model, start, *agent, stats, gen);
    };
    const auto first = plan_once(30), again = plan_once(30);
    ASSERT_EQ(first.action.sizes(), (std::vector<std::int64_t>{1, spec.act_dim}));
    EXPECT_TRUE(first.action.abs().le(1.0).all().item<bool>());
    EXPECT_TRUE(std::isfinite(first.best_value) && std::isfinite(first.mean_value));
    EXPECT_GE(first.best_value, first.mean_value);
    EXPECT_TRUE(torch::equal(first.action, again.action));
    EXPECT_EQ(first.best_value, again.best_value);
  }
}

// An N-SDE on its N-ODE (default initialisation from `seed`), a small SAC and a start
// observation, at hopper's sizes.
struct SdeSetup {
  const envs::EnvSpec& spec = hopper_spec();
  std::shared_ptr<dynamics::NeuralSde> sde;
  std::unique_ptr<Sac> agent;
  nn::Standardizer stats;
  at::Tensor obs;
  SdeSetup(std::uint64_t seed, std::uint64_t agent_seed) {
    auto init_gen = nn::make_generator(seed);
    auto ode = std::make_shared<dynamics::NeuralOde>(dims_of(spec), dynamics::NeuralOdeConfig{});
    nn::init_default(*ode, init_gen);
    sde = std::make_shared<dynamics::NeuralSde>(ode, dynamics::NeuralSdeConfig{});
    sde->init_generator(init_gen);
    agent = small_sac(spec, agent_seed);
    stats = sde->standardizer();
    obs = at::normal(0.0, 1.0, {1, spec.obs_dim}, init_gen);
  }
};

// bf16 plans (nn/fused.hpp) on the real N-SDE: compare_f32 runs an f32 plan on the same draws
// beside it and leaves the executed bf16 plan, and the generator's stream after it, untouched.
TEST(MpcPlanner, Bf16ComparisonSeesTheSameDrawsAndChangesNothingExecuted) {
  if (!nn::cpu_runs_bf16() || !nn::fused_inference_enabled()) GTEST_SKIP() << "no native bf16 here";
  const SdeSetup setup(21, 8);
  const auto& [spec, sde, agent, stats, obs] = setup;
  auto planner_with = [&](const std::string& precision, bool compare) {
    auto config = config_of(256, 5, 0.99);
    config.precision = nn::parse_precision(precision, "planning.precision");
    config.compare_f32 = compare;
    return std::make_unique<MpcPlanner>(config, spec);
  };
  auto plan_on = [&](MpcPlanner& planner) {
    auto gen = nn::make_generator(31);
    auto result = planner.plan(*sde, sde->init(obs, gen), *agent, stats, gen);
    return std::make_pair(result, at::normal(0.0, 1.0, {4}, gen));  // the stream after the plan
  };
  auto f32_planner = planner_with("f32", false), bf16_planner = planner_with("bf16", false);
  auto compared = planner_with("bf16", true);
  const auto [f32, f32_after] = plan_on(*f32_planner);
  const auto [bf16, bf16_after] = plan_on(*bf16_planner);
  const auto [both, both_after] = plan_on(*compared);
  EXPECT_TRUE(torch::equal(both.action, bf16.action));
  EXPECT_EQ(both.best_value, bf16.best_value);
  EXPECT_TRUE(torch::equal(both_after, bf16_after));
  EXPECT_TRUE(torch::equal(bf16_after, f32_after));  // bf16 draws as many numbers as f32
  ASSERT_EQ(compared->comparison().plans, 1);
  EXPECT_EQ(compared->comparison().same_choice, bf16.best == f32.best ? 1 : 0);
  EXPECT_GE(compared->comparison().value_lost, 0.0);
  if (bf16.best == f32.best) EXPECT_EQ(compared->comparison().value_lost, 0.0);
  // bf16 values are f32's to within bf16's rounding carried through a short horizon.
  EXPECT_NEAR(bf16.mean_value, f32.mean_value, 0.05 * std::abs(f32.mean_value) + 0.05);
}

// On two threads the population is split in two halves with a generator each: the same seed
// gives the same plan on every run, and each half is what a one-thread plan of that half with
// the half's generator gives.
TEST(MpcPlanner, TwoThreadPlansAreReproducibleAndSplitThePopulation) {
  const SdeSetup setup(22, 9);
  const auto& [spec, sde, agent, stats, obs] = setup;
  const int threads_before = at::get_num_threads();
  auto plan_on = [&](int threads, int population, std::uint64_t seed) {
    at::set_num_threads(threads);
    MpcPlanner planner(config_of(population, 4, 0.99), spec);
    auto gen = nn::make_generator(seed);
    const auto start = sde->init(obs, gen);
    auto result = planner.plan(*sde, start, *agent, stats, gen);
    at::set_num_threads(threads_before);
    return result;
  };
  const auto first = plan_on(2, 200, 40), again = plan_on(2, 200, 40);
  EXPECT_TRUE(torch::equal(first.action, again.action));
  EXPECT_EQ(first.best_value, again.best_value);
  EXPECT_EQ(first.best, again.best);
  // The halves: seeds drawn from the plan's generator after the start state's draws.
  auto gen = nn::make_generator(40);
  sde->init(obs, gen);
  const auto seeds = at::randint(std::numeric_limits<std::int64_t>::max(), {2}, gen, at::kLong);
  double best = -1e300, mean = 0;
  for (int half = 0; half < 2; ++half) {
    at::set_num_threads(1);
    MpcPlanner planner(config_of(100, 4, 0.99), spec);
    auto half_gen = nn::make_generator(static_cast<std::uint64_t>(seeds[half].item<std::int64_t>()));
    const auto r = planner.plan(*sde, sde->init(obs, gen), *agent, stats, half_gen);
    at::set_num_threads(threads_before);
    best = std::max(best, r.best_value);
    mean += r.mean_value / 2;
  }
  EXPECT_NEAR(first.best_value, best, 1e-4 * std::abs(best) + 1e-5);
  EXPECT_NEAR(first.mean_value, mean, 1e-4 * std::abs(mean) + 1e-5);
}

TEST(MpcPlanner, BadConfigValuesNameTheField) {
  struct Case {
    const char* field;
    void (*spoil)(MpcConfig&);
  };
  const Case cases[] = {
      {"planning.population", [](MpcConfig& c) { c.population = 0; }},
      {"planning.horizon", [](MpcConfig& c) { c.horizon = 0; }},
      {"planning.gamma", [](MpcConfig& c) { c.gamma = 1.5; }},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.field);
    MpcConfig config;
    c.spoil(config);
    try {
      MpcPlanner planner(config, hopper_spec());
      ADD_FAILURE() << "no error";
    } catch (const BadInput& e) {
      EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(MpcPlanner(MpcConfig{}, hopper_spec()));
  // The enum settings are refused when read, naming the field.
  for (const auto& [yaml, field] : {std::pair<const char*, const char*>{"{reward: 'true'}", "planning.reward"},
                                    {"{terminal_action: median}", "planning.terminal_action"}}) {
    MpcConfig config;
    try {
      ConfigReader::read(YAML::Load(yaml), "planning", config);
      ADD_FAILURE() << yaml << ": no error";
    } catch (const BadInput& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("field '") + field + "'"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace ndrl::agents
