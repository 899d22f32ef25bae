#include "ndrl/envs/task_facts.hpp"

namespace ndrl::envs {

const TaskFacts* mujoco_task_facts(Family family) {
  using K = DimKind;
  static const TaskFacts swimmer{
      Family::swimmer, "swimmer.xml", 5, 5, 2,
      {"x", "y", "heading", "motor1_angle", "motor2_angle"},
      {K::position, K::position, K::angle, K::angle, K::angle},
      {0, 1, 2}, {5, 6, 7},  // D13: the paper's "5th to 8th" = v_x, v_y, heading rate
      1.0, 1e-4, 0.0, false, 10.0, false,
      std::nullopt, std::nullopt, std::nullopt};
  static const TaskFacts hopper{
      Family::hopper, "hopper.xml", 6, 6, 3,
      {"x", "z", "torso_angle", "thigh_angle", "leg_angle", "foot_angle"},
      {K::position, K::position, K::angle, K::angle, K::angle, K::angle},
      {0, 1}, {8},
      1.0, 1e-3, 1.0, true, 10.0, true,
      OpenRange{0.7}, OpenRange{-0.2, 0.2}, OpenRange{-100.0, 100.0}};
  static const TaskFacts walker{
      Family::walker2d, "walker2d.xml", 9, 9, 6,
      {"x", "z", "torso_angle", "thigh_angle", "leg_angle", "foot_angle", "thigh_left_angle",
       "leg_left_angle", "foot_left_angle"},
      {K::position, K::position, K::angle, K::angle, K::angle, K::angle, K::angle, K::angle,
       K::angle},
      {0, 1}, {11},
      1.0, 1e-3, 1.0, true, 10.0, true,
      OpenRange{0.8, 2.0}, OpenRange{-1.0, 1.0}, std::nullopt};
  switch (family) {
    case Family::swimmer: return &swimmer;
    case Family::hopper: return &hopper;
    case Family::walker2d: return &walker;
    default: return nullptr;
  }
}

}  // namespace ndrl::envs
