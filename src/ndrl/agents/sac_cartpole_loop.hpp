// The CartPole SAC training loop with the reference code's exact counting
// (envs-and-cartpole.md §7.3; utils/utils_train_sac.py): episodes are counted, not steps.
//
//   for episode = 0, 1, ... while episode <= n_episodes:          (501 episodes by default)
//     reset; for t < max_episode_steps until terminated or truncated:
//       a = uniform random (episode < random_episodes) or a ~ pi(.|s)
//       if |buffer| > batch: one SAC update                         (before the env step)
//       step the env, store (s, a, r, s', 1 - terminated)
//     every monitor_every-th finished episode: monitor_episodes deterministic episodes in
//       the evaluation env, logged
//   final evaluation: final_eval_episodes deterministic episodes in the evaluation env
//
// The training env is any Env: the real one, or a learned-model env (§7.1). The evaluation env
// is the real one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ndrl/agents/sac.hpp"

namespace ndrl {
class MetricsLog;
}
namespace ndrl::envs {
class Env;
}

namespace ndrl::agents {

struct SacCartPoleLoopConfig {
  int n_episodes = 500;          // the loop stops once the episode counter exceeds this
  int max_episode_steps = 500;   // the loop's own cap, on top of the env's truncation
  int random_episodes = 1;       // episodes with uniform random actions (warm-up)
  int monitor_every = 10;        // 0 = no monitoring
  int monitor_episodes = 25;
  int final_eval_episodes = 1000;
  std::int64_t max_env_steps = 0;  // budget of training env steps (0 = none); ends the loop early
  std::uint64_t seed = 0;          // exploration, replay sampling and policy noise streams

  template <class V>
  void fields(V& v) {
    v("n_episodes", n_episodes);
    v("max_episode_steps", max_episode_steps);
    v("random_episodes", random_episodes);
    v("monitor_every", monitor_every);
    v("monitor_episodes", monitor_episodes);
    v("final_eval_episodes", final_eval_episodes);
    v("max_env_steps", max_env_steps);
    v("seed", seed);
  }
  void validate(const std::string& prefix) const;
};

struct PolicyEvaluation {
  std::vector<double> returns;  // one per episode
  std::vector<int> lengths;
  double mean_return = 0.0;
  double std_return = 0.0;  // population std (ddof 0)
  double mean_length = 0.0;
};

// Mean, population std (ddof 0) and mean length of the recorded episodes.
void summarise(PolicyEvaluation& e);

// `episodes` episodes with the deterministic action tanh(mean), each until termination or
// truncation (or `max_steps` steps when > 0). The env continues its reset stream.
PolicyEvaluation evaluate_policy(Sac& agent, envs::Env& env, int episodes, int max_steps = 0);

struct SacCartPoleResult {
  int episodes = 0;             // training episodes run
  std::int64_t env_steps = 0;   // training env steps
  std::int64_t updates = 0;
  bool budget_reached = false;  // max_env_steps ended the loop
  PolicyEvaluation final_eval;
};

// Trains `agent` in `env`. Metrics (when given): per episode "train" episode_return,
// episode_length and the episode's mean critic_loss, actor_loss, alpha, entropy; per monitoring
// "monitor" mean_return, mean_length; at the end "final" mean_return, std_return; all at the
// training env-step count. Its episodes are shown as the progress phase `label`.
SacCartPoleResult train_sac_cartpole(Sac& agent, envs::Env& env, envs::Env& eval_env,
                                     const SacCartPoleLoopConfig& config, MetricsLog* metrics = nullptr,
                                     const std::string& label = "SAC");

}  // namespace ndrl::agents
