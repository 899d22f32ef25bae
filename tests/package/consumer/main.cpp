// Steps ndrl's stochastic hopper and scores the step with its batched reward.
#include <cstdio>

#include "ndrl/envs/registry.hpp"
#include "ndrl/envs/task_fns.hpp"

int main() {
  auto env = ndrl::envs::make_env("hopper-gauss-wind", 3);
  const auto obs = env->reset(3);
  const auto step = env->step({0.1f, -0.2f, 0.3f});
  ndrl::envs::TaskFns fns(env->spec(), {});
  std::printf("obs %zu reward %.6f terminated %d\n", obs.size(), step.reward, static_cast<int>(step.terminated));
  return fns.spec().obs_dim == 12 ? 0 : 1;
}
