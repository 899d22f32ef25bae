#include "ndrl/envs/rollout.hpp"

#include <cmath>

#include "ndrl/core/csv.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/rng.hpp"

namespace ndrl::envs {

TrajectoryRecorder::TrajectoryRecorder(const EnvSpec& spec) {
  text_ = "episode,t";
  for (int i = 0; i < spec.obs_dim; ++i) text_ += ",obs_" + std::to_string(i);
  for (int i = 0; i < spec.act_dim; ++i) text_ += ",action_" + std::to_string(i);
  text_ += ",reward,terminated,truncated\n";
}

void TrajectoryRecorder::add(int episode, int t, const Obs& obs, const Action& action, const StepResult& result) {
  text_ += csv_row(episode, t, obs, action, result.reward, result.terminated ? 1 : 0, result.truncated ? 1 : 0);
}

std::vector<EpisodeSummary> run_rollouts(Env& env, const RolloutOptions& options, TrajectoryRecorder* recorder) {
  const EnvSpec& spec = env.spec();
  if (options.episodes < 1) throw_bad_value("episodes", std::to_string(options.episodes), "must be >= 1");
  if (options.policy == RolloutPolicy::replay && options.actions.empty())
    throw BadInput("policy 'replay' needs a non-empty action sequence");
  Rng policy_rng = Rng::derive(options.seed, "rollout.policy");
  std::vector<EpisodeSummary> summaries;
  Action action(static_cast<std::size_t>(spec.act_dim), 0.0f);
  for (int episode = 0; episode < options.episodes; ++episode) {
    Obs obs = episode == 0 ? env.reset(options.seed) : env.reset();
    EpisodeSummary summary;
    summary.episode = episode;
    for (int t = 0;; ++t) {
      if (options.policy == RolloutPolicy::replay) {
        if (t >= static_cast<int>(options.actions.size())) break;
        action = options.actions[static_cast<std::size_t>(t)];
      } else if (options.policy == RolloutPolicy::random) {
        action = uniform_action(spec, policy_rng);
      }
      StepResult result = env.step(action);
      if (recorder) recorder->add(episode, t, obs, action, result);
      summary.episode_return += result.reward;
      summary.length = t + 1;
      summary.terminated = result.terminated;
      summary.truncated = result.truncated;
      if (result.terminated || result.truncated) break;
      obs = std::move(result.obs);
    }
    summaries.push_back(summary);
  }
  return summaries;
}

std::vector<Action> read_action_csv(const std::filesystem::path& path, int act_dim) {
  const CsvTable table = read_numeric_csv(path);
  std::vector<std::string> expected{"t"};
  for (int i = 0; i < act_dim; ++i) expected.push_back("action_" + std::to_string(i));
  if (table.header != expected) {
    std::string want;
    for (const auto& h : expected) want += (want.empty() ? "" : ",") + h;
    throw BadInput(path.string() + ": header must be '" + want + "' for this env (" + std::to_string(act_dim) +
                   " action dims)");
  }
  if (table.rows.empty()) throw BadInput(path.string() + ": no action rows");
  std::vector<Action> actions;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    if (row[0] != static_cast<double>(r))
      throw BadInput(path.string() + ": row " + std::to_string(r + 1) + " has t = " + format_double(row[0]) +
                     ", expected " + std::to_string(r));
    for (std::size_t j = 1; j < row.size(); ++j)
      if (!std::isfinite(row[j]))
        throw BadInput(path.string() + ": row " + std::to_string(r + 1) + " column 'action_" + std::to_string(j - 1) +
                       "' = " + format_double(row[j]) + ": actions must be finite numbers");
    actions.emplace_back(row.begin() + 1, row.end());
  }
  return actions;
}

}  // namespace ndrl::envs
