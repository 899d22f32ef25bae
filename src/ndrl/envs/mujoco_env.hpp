// Stochastic MuJoCo Swimmer, Hopper and Walker2d with Gymnasium v4 semantics, full
// observations (x, and y or z, kept) and the paper's POMDP masks (envs-and-cartpole.md §1.2-1.6).
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ndrl/core/rng.hpp"
#include "ndrl/envs/env.hpp"

struct mjModel_;
struct mjData_;

namespace ndrl::envs {

enum class MujocoTask { swimmer, hopper, walker2d };
enum class ObsMask { full, no_pos, no_vel };

struct MujocoParams {
  // Process noise: swimmer = std of the stiffness of joint 3 (motor1_rot) redrawn before every
  // frame; hopper and walker2d = std of the wind (one draw on all three axes) redrawn before
  // every frame. 0 turns the noise off.
  double noise_std = 0.0;
  // Fluid density set in the model: hopper 0 as in the authors' code (the wind then has no
  // effect; 1.0 gives the stochastic hopper the paper describes), walker2d 1.0 (the code sets
  // it at every step and never changes it, so the env sets it once, when built), swimmer 4000
  // (its swimming medium, as in the MJCF).
  double fluid_density = 0.0;
  double reset_noise_scale = 0.0;
  int frame_skip = 4;
  int max_episode_steps = 1000;

  template <class V>
  void fields(V& v) {
    v("noise_std", noise_std);
    v("fluid_density", fluid_density);
    v("reset_noise_scale", reset_noise_scale);
    v("frame_skip", frame_skip);
    v("max_episode_steps", max_episode_steps);
  }
  void validate(const std::string& prefix) const;
};

// The task's defaults (paper values, code defaults): noise, density, reset scale.
MujocoParams default_mujoco_params(MujocoTask task);

class MujocoEnv final : public Env {
 public:
  MujocoEnv(std::string name, MujocoTask task, ObsMask mask, MujocoParams params, std::uint64_t seed);
  ~MujocoEnv() override;
  MujocoEnv(const MujocoEnv&) = delete;
  MujocoEnv& operator=(const MujocoEnv&) = delete;

  const EnvSpec& spec() const override { return spec_; }
  Obs reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  StepResult step(const Action& action) override;
  int elapsed_steps() const override { return steps_; }

  MujocoTask task() const { return task_; }
  ObsMask mask() const { return mask_; }
  const MujocoParams& params() const { return params_; }
  // The simulator, for tests and benchmarks (read it; change state only through set_state).
  const mjModel_* model() const { return model_; }
  const mjData_* data() const { return data_; }
  // Sets qpos and qvel (sizes nq, nv), runs mj_forward; the step counter is kept.
  void set_state(const std::vector<double>& qpos, const std::vector<double>& qvel);
  // The unmasked observation of the current state.
  std::vector<double> full_observation() const;
  bool healthy() const;

 private:
  void reseed(std::uint64_t seed);
  void inject_frame_noise();
  Obs observe() const;
  // Entry k of the unmasked observation (qpos, then qvel clipped where the task clips it).
  double full_value(int k) const;

  EnvSpec spec_;
  MujocoTask task_;
  ObsMask mask_;
  MujocoParams params_;
  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
  Rng reset_rng_, noise_rng_;
  std::vector<double> init_qpos_, init_qvel_;
  int steps_ = 0;
  int noise_joint_ = -1;  // swimmer: the joint whose stiffness is the process noise
  const mjModel_* nominal_ = nullptr;  // the shared, unmodified model (noise-free field values)
};

// Registered names: "<task>[-no-pos|-no-vel]" with task swimmer-stiff, hopper-gauss-wind,
// walker2d-gauss-wind.
struct MujocoVariant {
  std::string name;
  std::string description;
  MujocoTask task;
  ObsMask mask;
};
const std::vector<MujocoVariant>& mujoco_variants();

// Builds a registered variant with `options` (MujocoParams keys) over its defaults, or nullptr
// for a name that is not a MuJoCo env.
std::unique_ptr<MujocoEnv> make_mujoco_env(const std::string& name, const YAML::Node& options,
                                           std::uint64_t seed);

// The MJCF file of a task, found through ndrl::data_path("assets/mjcf/<task>.xml").
std::string mjcf_path(MujocoTask task);

}  // namespace ndrl::envs
