// The environment interface, with Gymnasium semantics.
//
// Physics runs in double; observations go out as float32. Every env owns two seeded streams,
// one for resets and one for process noise, both derived from the seed it was built or reset
// with, so one seed reproduces an episode exactly.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ndrl/core/rng.hpp"

namespace ndrl::envs {

using Obs = std::vector<float>;
using Action = std::vector<float>;

// What an observation dimension is, for masks, models and planners.
enum class DimKind { position, angle, velocity, angular_velocity };
const char* dim_kind_name(DimKind kind);

// Which task functions (envs/task_fns.hpp) and presets apply to an env; `other` for an env that
// has none (a test's, a user's).
enum class Family { other, cartpole, swimmer, hopper, walker2d };
inline constexpr std::array<std::pair<Family, const char*>, 5> enum_names(Family) {
  return {{{Family::other, "other"},
           {Family::cartpole, "cartpole"},
           {Family::swimmer, "swimmer"},
           {Family::hopper, "hopper"},
           {Family::walker2d, "walker2d"}}};
}
const char* family_name(Family family);
inline bool is_mujoco(Family f) { return f == Family::swimmer || f == Family::hopper || f == Family::walker2d; }

struct EnvSpec {
  std::string name;
  Family family = Family::other;
  int obs_dim = 0;
  int act_dim = 0;
  double dt_s = 0.0;
  int max_episode_steps = 0;
  std::vector<std::string> obs_labels;  // [obs_dim], e.g. "x", "theta_dot"
  std::vector<DimKind> obs_kinds;       // [obs_dim]
  std::vector<int> full_obs_index;      // [obs_dim]: index in the fully observed vector
  int full_obs_dim = 0;                 // dims of the fully observed variant
  std::vector<int> masked_dims;         // full-observation indices hidden by a POMDP mask
  std::vector<float> act_low, act_high;  // [act_dim]
  bool can_terminate = true;            // false: episodes end only by truncation

  // Index in this (possibly masked) observation of full-observation index `full`, or -1.
  int obs_index_of(int full) const;
};

struct StepResult {
  Obs obs;
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
};

// An action drawn uniformly inside the spec's bounds, one draw per dimension in order.
Action uniform_action(const EnvSpec& spec, Rng& rng);

class Env {
 public:
  virtual ~Env() = default;
  virtual const EnvSpec& spec() const = 0;
  // Starts an episode. With a seed, both streams are re-derived from it first (Gymnasium's
  // reset(seed=...)); without one they continue.
  virtual Obs reset(std::optional<std::uint64_t> seed = std::nullopt) = 0;
  // One env step. `action` has act_dim entries; it is used as given (MuJoCo clamps it to the
  // control range internally, as Gymnasium does).
  virtual StepResult step(const Action& action) = 0;
  // Steps taken since the last reset.
  virtual int elapsed_steps() const = 0;
};

}  // namespace ndrl::envs
