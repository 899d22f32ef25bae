// The facts of each MuJoCo task (spec §1.3-1.5, mujoco-pipeline.md §5): model sizes, what each
// observation dimension is, what the POMDP variants hide, the reward's weights and the healthy
// ranges that end an episode. One table, read by the simulator (envs/mujoco_env.cpp) and by the
// batched task functions the planners and MBPO use (envs/task_fns.cpp).
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "ndrl/envs/env.hpp"

namespace ndrl::envs {

// An open interval (low, high): a value is healthy strictly inside it.
struct OpenRange {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool contains(double v) const { return low < v && v < high; }
};

struct TaskFacts {
  Family family;
  const char* mjcf_file;
  int nq, nv, nu;  // what the model file must give
  // Position labels and kinds in qpos order; the velocity of each follows in qvel order.
  std::vector<std::string> position_labels;
  std::vector<DimKind> position_kinds;
  std::vector<int> no_pos_hidden, no_vel_hidden;  // full-observation indices
  // reward = forward_reward_weight * x velocity + healthy_reward - ctrl_cost_weight * |a|^2
  double forward_reward_weight;
  double ctrl_cost_weight;
  double healthy_reward;  // paid on every step, the terminating one included
  bool clip_velocities;   // observed qvel clipped to +-velocity_clip
  double velocity_clip;
  bool can_terminate;
  // Healthy while each set range holds: the height z (full index 1), the torso angle (full
  // index 2), and every entry of concat(qpos, qvel) from full index 2 on, unclipped.
  std::optional<OpenRange> z_range, angle_range, state_range;

  // The full-observation index of the forward velocity, qvel[0].
  int x_velocity_index() const { return nq; }
};

// The facts of a MuJoCo env family (swimmer, hopper, walker2d; the POMDP variants share their
// family's), or nullptr for any other family.
const TaskFacts* mujoco_task_facts(Family family);

}  // namespace ndrl::envs
