#include "ndrl/agents/sac_cartpole_loop.hpp"

#include <torch/torch.h>

#include <cmath>

#include "ndrl/core/config.hpp"
#include "ndrl/core/metrics.hpp"
#include "ndrl/core/progress.hpp"
#include "ndrl/core/rng.hpp"
#include "ndrl/envs/env.hpp"
#include "ndrl/envs/tensor_io.hpp"
#include "ndrl/nn/init.hpp"

namespace ndrl::agents {

void SacCartPoleLoopConfig::validate(const std::string& prefix) const {
  require(n_episodes >= 0, join_field(prefix, "n_episodes"), n_episodes, "must be >= 0");
  require(max_episode_steps >= 1, join_field(prefix, "max_episode_steps"), max_episode_steps, "must be >= 1");
  require(random_episodes >= 0, join_field(prefix, "random_episodes"), random_episodes, "must be >= 0");
  require(monitor_every >= 0, join_field(prefix, "monitor_every"), monitor_every, "must be >= 0 (0 = off)");
  require(monitor_episodes >= 1, join_field(prefix, "monitor_episodes"), monitor_episodes, "must be >= 1");
  require(final_eval_episodes >= 0, join_field(prefix, "final_eval_episodes"), final_eval_episodes, "must be >= 0");
  require(max_env_steps >= 0, join_field(prefix, "max_env_steps"), max_env_steps, "must be >= 0 (0 = no budget)");
}

void summarise(PolicyEvaluation& e) {
  const auto n = static_cast<double>(e.returns.size());
  e.mean_return = e.std_return = e.mean_length = 0.0;
  if (e.returns.empty()) return;
  double sum = 0.0, sum_len = 0.0;
  for (std::size_t i = 0; i < e.returns.size(); ++i) {
    sum += e.returns[i];
    sum_len += e.lengths[i];
  }
  e.mean_return = sum / n;
  e.mean_length = sum_len / n;
  double sq = 0.0;
  for (double r : e.returns) sq += (r - e.mean_return) * (r - e.mean_return);
  e.std_return = std::sqrt(sq / n);
}

PolicyEvaluation evaluate_policy(Sac& agent, envs::Env& env, int episodes, int max_steps) {
  PolicyEvaluation e;
  progress::Phase bar("evaluation", episodes, "episodes");
  for (int i = 0; i < episodes; ++i) {
    bar.update(i);
    auto obs = env.reset();
    double ret = 0.0;
    int len = 0;
    while (max_steps <= 0 || len < max_steps) {
      const auto r = env.step(envs::to_action(agent.act(envs::obs_row(obs), ActMode::deterministic)));
      ret += r.reward;
      ++len;
      obs = r.obs;
      if (r.terminated || r.truncated) break;
    }
    e.returns.push_back(ret);
    e.lengths.push_back(len);
  }
  summarise(e);
  return e;
}

SacCartPoleResult train_sac_cartpole(Sac& agent, envs::Env& env, envs::Env& eval_env,
                                     const SacCartPoleLoopConfig& config, MetricsLog* metrics,
                                     const std::string& label) {
  config.validate("sac_loop");
  const envs::EnvSpec& spec = env.spec();
  require(spec.obs_dim == agent.dims().obs_dim && spec.act_dim == agent.dims().act_dim, "env", spec.name,
          "has other observation or action dims than the SAC agent");
  const std::int64_t batch = agent.config().batch;
  ReplayBuffer buffer(agent.config().buffer_capacity, spec.obs_dim, spec.act_dim);
  Rng explore = Rng::derive(config.seed, "sac.explore");
  Rng replay = Rng::derive(config.seed, "sac.replay");
  auto policy_gen = nn::make_generator(Rng::derive(config.seed, "sac.policy").next_u64());

  SacCartPoleResult result;
  // Its unit is the run's current one (a policy of the policy-in-model, a cell's source policy).
  // Counted in env steps when a step budget ends the loop (the scratch SAC's episode cap is
  // effectively unbounded), else in episodes.
  const bool by_steps = config.max_env_steps > 0;
  progress::Phase bar(label, by_steps ? config.max_env_steps : config.n_episodes + 1.0, by_steps ? "steps" : "episodes",
                      progress::Share::run);
  for (int episode = 0; episode <= config.n_episodes && !result.budget_reached; ++episode) {
    auto obs = env.reset();
    double episode_return = 0.0;
    int steps = 0;
    SacLosses sums;
    int updates = 0;
    while (steps < config.max_episode_steps) {
      // The action is chosen before the update, as in the reference loop.
      const envs::Action action = episode < config.random_episodes
                                      ? envs::uniform_action(spec, explore)
                                      : envs::to_action(agent.act(envs::obs_row(obs), ActMode::stochastic, policy_gen));
      if (buffer.size() > batch) {
        const auto l = agent.update(buffer.sample(batch, replay), policy_gen);
        sums.critic_loss += l.critic_loss;
        sums.actor_loss += l.actor_loss;
        sums.alpha += l.alpha;
        sums.entropy += l.entropy;
        ++updates;
      }
      const auto r = env.step(action);
      buffer.push(obs, action, r.reward, r.obs, r.terminated);
      episode_return += r.reward;
      ++steps;
      ++result.env_steps;
      obs = r.obs;
      if (config.max_env_steps > 0 && result.env_steps >= config.max_env_steps) result.budget_reached = true;
      if (r.terminated || r.truncated || result.budget_reached) break;
    }
    ++result.episodes;
    bar.update(static_cast<double>(by_steps ? result.env_steps : result.episodes));
    result.updates += updates;
    if (metrics) {
      const auto at = result.env_steps;
      metrics->add(at, "train", "episode_return", episode_return);
      metrics->add(at, "train", "episode_length", steps);
      if (updates > 0) {
        metrics->add(at, "train", "critic_loss", sums.critic_loss / updates);
        metrics->add(at, "train", "actor_loss", sums.actor_loss / updates);
        metrics->add(at, "train", "alpha", sums.alpha / updates);
        metrics->add(at, "train", "entropy", sums.entropy / updates);
      }
    }
    if (config.monitor_every > 0 && result.episodes % config.monitor_every == 0 && !result.budget_reached) {
      const auto m = evaluate_policy(agent, eval_env, config.monitor_episodes);
      if (metrics) {
        metrics->add(result.env_steps, "monitor", "mean_return", m.mean_return);
        metrics->add(result.env_steps, "monitor", "mean_length", m.mean_length);
      }
    }
  }
  result.final_eval = evaluate_policy(agent, eval_env, config.final_eval_episodes);
  if (metrics && config.final_eval_episodes > 0) {
    metrics->add(result.env_steps, "final", "mean_return", result.final_eval.mean_return);
    metrics->add(result.env_steps, "final", "std_return", result.final_eval.std_return);
  }
  return result;
}

}  // namespace ndrl::agents
