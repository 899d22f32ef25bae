// The C++ side of tests/python/test_api.py's planner check: the plan the Python API must give,
// computed here without Python. Usage: ndrl_plan_reference RUN_DIR ENV_SEED SEED
// (stoch-cartpole reset with ENV_SEED, a CartPole SAC initialised with SEED, a 64 x 5 planner,
// its draws from a generator seeded with SEED). Prints the action and the best value in C's %a.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "ndrl/agents/mpc_planner.hpp"
#include "ndrl/agents/sac.hpp"
#include "ndrl/core/torch_runtime.hpp"
#include "ndrl/envs/registry.hpp"
#include "ndrl/experiments/run_models.hpp"
#include "ndrl/nn/init.hpp"

int main(int argc, char** argv) {
  using namespace ndrl;
  if (argc != 4) {
    std::fprintf(stderr, "usage: ndrl_plan_reference RUN_DIR ENV_SEED SEED\n");
    return 2;
  }
  configure_runtime(1);
  const std::uint64_t env_seed = std::strtoull(argv[2], nullptr, 10), seed = std::strtoull(argv[3], nullptr, 10);
  auto loaded = experiments::load_run_models(argv[1]);
  auto& model = loaded.models->model();
  auto env = envs::make_env("stoch-cartpole", env_seed);
  const auto obs = env->reset(env_seed);
  agents::Sac agent(agents::SacDims::from_env(env->spec()), agents::SacConfig::cartpole(), seed);
  agents::MpcConfig config;
  config.population = 64;
  config.horizon = 5;
  agents::MpcPlanner planner(config, env->spec());
  const auto stats = model.standardizer();
  torch::NoGradGuard no_grad;
  const auto state = model.init(stats.obs_to_model(torch::tensor(obs).reshape({1, -1})), c10::nullopt);
  auto gen = nn::make_generator(seed);
  const auto r = planner.plan(model, state, agent, stats, gen);
  std::printf("%a %a\n", static_cast<double>(r.action[0][0].item<float>()), r.best_value);
  return 0;
}
