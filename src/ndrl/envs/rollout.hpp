// Episodes of an env under a fixed (non-learned) policy: random, zero, or a replayed action
// sequence; optionally recorded step by step.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "ndrl/envs/env.hpp"

namespace ndrl::envs {

enum class RolloutPolicy { random, zero, replay };
inline constexpr std::array<std::pair<RolloutPolicy, const char*>, 3> enum_names(RolloutPolicy) {
  return {{{RolloutPolicy::random, "random"}, {RolloutPolicy::zero, "zero"}, {RolloutPolicy::replay, "replay"}}};
}

struct RolloutOptions {
  RolloutPolicy policy = RolloutPolicy::random;
  int episodes = 10;
  std::uint64_t seed = 0;
  std::vector<Action> actions;  // replay: one action per step, the same in every episode
};

struct EpisodeSummary {
  int episode = 0;
  double episode_return = 0.0;
  int length = 0;
  bool terminated = false;
  bool truncated = false;
};

// CSV of every step: episode, t, obs_*, action_*, reward, terminated, truncated, where obs is
// the observation the action was taken in.
class TrajectoryRecorder {
 public:
  explicit TrajectoryRecorder(const EnvSpec& spec);
  void add(int episode, int t, const Obs& obs, const Action& action, const StepResult& result);
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

// Runs the episodes: the env is reset with `seed` before the first one and continues its
// streams after that; random actions come from their own stream derived from `seed`.
std::vector<EpisodeSummary> run_rollouts(Env& env, const RolloutOptions& options,
                                         TrajectoryRecorder* recorder = nullptr);

// Reads an action sequence: header "t,action_0,...,action_{A-1}", one row per step, t = 0, 1, ...
std::vector<Action> read_action_csv(const std::filesystem::path& path, int act_dim);

}  // namespace ndrl::envs
