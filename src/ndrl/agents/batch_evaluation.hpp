// Many evaluation episodes advanced together: one policy call per time step on the rows of the
// episodes still running, one env per episode. The adaptation experiment evaluates each policy
// on 1,000 episodes (envs-and-cartpole.md §9.6); stepping them one by one would cost one small
// forward pass per env step.
#pragma once

#include <ATen/core/Tensor.h>

#include <cstdint>
#include <functional>
#include <string>
#include <memory>

#include "ndrl/agents/sac_cartpole_loop.hpp"

namespace ndrl::envs {
class Env;
}

namespace ndrl::agents {

// Raw observations [B, S] -> actions [B, A], without gradients.
using BatchPolicy = std::function<at::Tensor(const at::Tensor& obs)>;

// The env of episode `e` (each with its own seed, so the result of an episode does not depend
// on which others run beside it).
using EpisodeEnvFactory = std::function<std::unique_ptr<envs::Env>(int episode)>;

// `episodes` episodes, each until termination or truncation (or `max_steps` steps when > 0),
// `chunk` episodes at a time (0 = all at once). Actions are clipped to the action box. The
// finished episodes are shown as the progress phase `label`.
PolicyEvaluation evaluate_batched(const BatchPolicy& policy, const EpisodeEnvFactory& make_env, int episodes,
                                  int max_steps = 0, int chunk = 1000, const std::string& label = "evaluation");

// The deterministic SAC policy tanh(mean) as a BatchPolicy.
BatchPolicy deterministic_policy(Sac& agent);

}  // namespace ndrl::agents
