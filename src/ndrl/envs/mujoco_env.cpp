#include "ndrl/envs/mujoco_env.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <mutex>

#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/log.hpp"
#include "ndrl/envs/task_facts.hpp"

namespace ndrl::envs {
namespace {

// What differs between the three tasks lives in envs/task_facts.hpp; the step logic is shared.
Family family_of(MujocoTask task) {
  switch (task) {
    case MujocoTask::swimmer: return Family::swimmer;
    case MujocoTask::hopper: return Family::hopper;
    case MujocoTask::walker2d: return Family::walker2d;
  }
  throw Error(ExitCode::failure, "unknown MuJoCo task");
}

const TaskFacts& facts(MujocoTask task) { return *mujoco_task_facts(family_of(task)); }

// MuJoCo's warnings (e.g. an unstable simulation it resets) go to our log, instead of to
// stdout and a MUJOCO_LOG.TXT in whatever directory the program runs in.
void log_mujoco_warning(const char* message) { logger()->warn("MuJoCo: {}", message); }

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};

// Each task's model is parsed once per process; every env works on its own copy, because the
// process noise writes model fields (wind, stiffness).
const mjModel& base_model(MujocoTask task) {
  static std::mutex mutex;
  static std::array<std::unique_ptr<mjModel, ModelDeleter>, 3> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[static_cast<std::size_t>(task)];
  if (!slot) {
    if (!mju_user_warning) mju_user_warning = log_mujoco_warning;
    const std::string path = mjcf_path(task);
    std::array<char, 1000> error{};
    mjModel* model = mj_loadXML(path.c_str(), nullptr, error.data(), static_cast<int>(error.size()));
    if (!model)
      throw Error(ExitCode::failure, "cannot load MuJoCo model '" + path + "': " + error.data());
    slot.reset(model);
    const TaskFacts& f = facts(task);
    if (model->nq != f.nq || model->nv != f.nv || model->nu != f.nu) {
      const std::string got = std::to_string(model->nq) + "/" + std::to_string(model->nv) + "/" +
                              std::to_string(model->nu);
      slot.reset();
      throw Error(ExitCode::failure, "MuJoCo model '" + path + "' has nq/nv/nu = " + got + ", expected " +
                                         std::to_string(f.nq) + "/" + std::to_string(f.nv) + "/" +
                                         std::to_string(f.nu) + " for " + family_name(f.family));
    }
  }
  return *slot;
}

const char* task_prefix(MujocoTask task) {
  switch (task) {
    case MujocoTask::swimmer: return "swimmer-stiff";
    case MujocoTask::hopper: return "hopper-gauss-wind";
    case MujocoTask::walker2d: return "walker2d-gauss-wind";
  }
  return "?";
}

DimKind velocity_kind(DimKind position_kind) {
  return position_kind == DimKind::position ? DimKind::velocity : DimKind::angular_velocity;
}

}  // namespace

void MujocoParams::validate(const std::string& prefix) const {
  require(noise_std >= 0, join_field(prefix, "noise_std"), noise_std, "must be >= 0");
  require(fluid_density >= 0, join_field(prefix, "fluid_density"), fluid_density,
          "must be >= 0 (kg/m^3)");
  require(reset_noise_scale >= 0, join_field(prefix, "reset_noise_scale"), reset_noise_scale,
          "must be >= 0");
  require(frame_skip >= 1 && frame_skip <= 1000, join_field(prefix, "frame_skip"), frame_skip,
          "must be in [1, 1000]");
  require(max_episode_steps >= 1, join_field(prefix, "max_episode_steps"), max_episode_steps,
          "must be >= 1");
}

MujocoParams default_mujoco_params(MujocoTask task) {
  MujocoParams p;
  switch (task) {
    case MujocoTask::swimmer:
      p.noise_std = 500.0;  // std_k of the experiments (spec §1.3)
      p.fluid_density = 4000.0;
      p.reset_noise_scale = 0.1;
      break;
    case MujocoTask::hopper:
      p.noise_std = 5.0;
      p.fluid_density = 0.0;  // D1: as coded, so the wind has no effect
      p.reset_noise_scale = 5e-3;
      break;
    case MujocoTask::walker2d:
      p.noise_std = 5.0;
      p.fluid_density = 1.0;
      p.reset_noise_scale = 5e-3;
      break;
  }
  return p;
}

const std::vector<MujocoVariant>& mujoco_variants() {
  static const std::vector<MujocoVariant> variants = [] {
    struct TaskText {
      MujocoTask task;
      const char* what;
    };
    const TaskText tasks[] = {
        {MujocoTask::swimmer, "Swimmer, joint-1 stiffness noise std 500 per frame"},
        {MujocoTask::hopper, "Hopper, wind noise std 5 per frame (no effect at fluid_density 0, D1)"},
        {MujocoTask::walker2d, "Walker2d, wind noise std 5 per frame, fluid density 1"},
    };
    struct MaskText {
      ObsMask mask;
      const char* suffix;
      const char* what;
    };
    const MaskText masks[] = {
        {ObsMask::full, "", "fully observed"},
        {ObsMask::no_pos, "-no-pos", "positions hidden"},
        {ObsMask::no_vel, "-no-vel", "one velocity group hidden"},
    };
    std::vector<MujocoVariant> all;
    for (const auto& t : tasks)
      for (const auto& m : masks)
        all.push_back({std::string(task_prefix(t.task)) + m.suffix, std::string(t.what) + ", " + m.what,
                       t.task, m.mask});
    return all;
  }();
  return variants;
}

std::unique_ptr<MujocoEnv> make_mujoco_env(const std::string& name, const YAML::Node& options,
                                           std::uint64_t seed) {
  for (const auto& variant : mujoco_variants()) {
    if (name != variant.name) continue;
    MujocoParams params = default_mujoco_params(variant.task);
    ConfigReader::read(options, "env_options", params);
    params.validate("env_options");
    return std::make_unique<MujocoEnv>(name, variant.task, variant.mask, params, seed);
  }
  return nullptr;
}

std::string mjcf_path(MujocoTask task) {
  return data_path(std::string("assets/mjcf/") + facts(task).mjcf_file).string();
}

MujocoEnv::MujocoEnv(std::string name, MujocoTask task, ObsMask mask, MujocoParams params,
                     std::uint64_t seed)
    : task_(task), mask_(mask), params_(params), reset_rng_(0), noise_rng_(0) {
  params_.validate("env_options");
  const TaskFacts& f = facts(task);
  const mjModel& base = base_model(task);

  spec_.name = std::move(name);
  spec_.family = f.family;
  spec_.full_obs_dim = f.nq + f.nv;
  spec_.act_dim = f.nu;
  spec_.dt_s = params_.frame_skip * base.opt.timestep;
  spec_.max_episode_steps = params_.max_episode_steps;
  spec_.can_terminate = f.can_terminate;
  if (mask == ObsMask::no_pos) spec_.masked_dims = f.no_pos_hidden;
  if (mask == ObsMask::no_vel) spec_.masked_dims = f.no_vel_hidden;
  for (int k = 0; k < spec_.full_obs_dim; ++k) {
    if (std::find(spec_.masked_dims.begin(), spec_.masked_dims.end(), k) != spec_.masked_dims.end())
      continue;
    const bool is_position = k < f.nq;
    const auto q = static_cast<std::size_t>(is_position ? k : k - f.nq);
    spec_.full_obs_index.push_back(k);
    spec_.obs_labels.push_back(is_position ? f.position_labels[q] : f.position_labels[q] + "_dot");
    spec_.obs_kinds.push_back(is_position ? f.position_kinds[q] : velocity_kind(f.position_kinds[q]));
  }
  spec_.obs_dim = static_cast<int>(spec_.full_obs_index.size());
  for (int u = 0; u < f.nu; ++u) {
    spec_.act_low.push_back(static_cast<float>(base.actuator_ctrlrange[2 * u]));
    spec_.act_high.push_back(static_cast<float>(base.actuator_ctrlrange[2 * u + 1]));
  }
  init_qpos_.assign(base.qpos0, base.qpos0 + base.nq);
  init_qvel_.assign(static_cast<std::size_t>(base.nv), 0.0);
  if (task == MujocoTask::swimmer) {
    noise_joint_ = mj_name2id(&base, mjOBJ_JOINT, "motor1_rot");
    if (noise_joint_ < 0) throw Error(ExitCode::failure, "swimmer model has no joint 'motor1_rot'");
  }
  reseed(seed);

  nominal_ = &base;
  model_ = mj_copyModel(nullptr, &base);
  if (model_) data_ = mj_makeData(model_);
  if (!data_) {
    if (model_) mj_deleteModel(model_);
    throw Error(ExitCode::failure, "cannot allocate MuJoCo model and data for '" + spec_.name + "'");
  }
  // The medium is fixed for the whole run: the code sets the walker's density at every step and
  // never changes it back, so setting it once here gives the same physics, and also the same
  // reset in the first episode as in later ones.
  model_->opt.density = params_.fluid_density;
  mj_forward(model_, data_);
}

MujocoEnv::~MujocoEnv() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

void MujocoEnv::reseed(std::uint64_t seed) {
  reset_rng_ = Rng::derive(seed, "env.reset");
  noise_rng_ = Rng::derive(seed, "env.noise");
}

Obs MujocoEnv::reset(std::optional<std::uint64_t> seed) {
  if (seed) reseed(*seed);
  // The code leaves the last frame's wind or stiffness in the model. The first frame overwrites
  // it before any physics step, but the reset's forward pass would see it and leave it in the
  // constraint solver's warm start, so an episode would depend on the one before it; restoring
  // the nominal values keeps reset(seed) exact.
  mju_copy3(model_->opt.wind, nominal_->opt.wind);
  if (noise_joint_ >= 0) model_->jnt_stiffness[noise_joint_] = nominal_->jnt_stiffness[noise_joint_];
  mj_resetData(model_, data_);
  const double c = params_.reset_noise_scale;
  for (int i = 0; i < model_->nq; ++i)
    data_->qpos[i] = init_qpos_[static_cast<std::size_t>(i)] + reset_rng_.uniform(-c, c);
  for (int i = 0; i < model_->nv; ++i)
    data_->qvel[i] = init_qvel_[static_cast<std::size_t>(i)] + reset_rng_.uniform(-c, c);
  mj_forward(model_, data_);
  steps_ = 0;
  return observe();
}

void MujocoEnv::inject_frame_noise() {
  if (params_.noise_std == 0.0) return;
  const double value = params_.noise_std * noise_rng_.normal();
  if (task_ == MujocoTask::swimmer) {
    model_->jnt_stiffness[noise_joint_] = value;
  } else {
    // One draw on all three axes (D2); it acts only where the medium has density or viscosity.
    model_->opt.wind[0] = value;
    model_->opt.wind[1] = value;
    model_->opt.wind[2] = value;
  }
}

StepResult MujocoEnv::step(const Action& action) {
  if (static_cast<int>(action.size()) != model_->nu)
    throw Error(ExitCode::failure, "env '" + spec_.name + "': action has " + std::to_string(action.size()) +
                                       " entries, expected " + std::to_string(model_->nu));
  const TaskFacts& f = facts(task_);
  const double x_before = data_->qpos[0];
  // Written as given; MuJoCo clamps it to ctrlrange (ctrllimited).
  for (int u = 0; u < model_->nu; ++u) data_->ctrl[u] = action[static_cast<std::size_t>(u)];
  for (int frame = 0; frame < params_.frame_skip; ++frame) {
    inject_frame_noise();
    mj_step(model_, data_);
  }
  mj_rnePostConstraint(model_, data_);
  ++steps_;

  double ctrl_cost = 0.0;  // on the unclamped action
  for (const float a : action) ctrl_cost += static_cast<double>(a) * static_cast<double>(a);
  const double x_velocity = (data_->qpos[0] - x_before) / spec_.dt_s;

  StepResult result;
  result.reward = f.forward_reward_weight * x_velocity + f.healthy_reward - f.ctrl_cost_weight * ctrl_cost;
  result.terminated = f.can_terminate && !healthy();
  result.truncated = steps_ >= params_.max_episode_steps;
  result.obs = observe();
  return result;
}

bool MujocoEnv::healthy() const {
  const TaskFacts& f = facts(task_);
  const double* qpos = data_->qpos;
  if (f.z_range && !f.z_range->contains(qpos[1])) return false;
  if (f.angle_range && !f.angle_range->contains(qpos[2])) return false;
  if (f.state_range) {
    // Every entry of concat(qpos, qvel)[2:], unclipped.
    const auto in_range = [&](double v) { return f.state_range->contains(v); };
    if (!std::all_of(qpos + 2, qpos + model_->nq, in_range) || !std::all_of(data_->qvel, data_->qvel + model_->nv, in_range))
      return false;
  }
  return true;
}

double MujocoEnv::full_value(int k) const {
  if (k < model_->nq) return data_->qpos[k];
  const double v = data_->qvel[k - model_->nq];
  const TaskFacts& f = facts(task_);
  return f.clip_velocities ? std::clamp(v, -f.velocity_clip, f.velocity_clip) : v;
}

std::vector<double> MujocoEnv::full_observation() const {
  std::vector<double> full(static_cast<std::size_t>(spec_.full_obs_dim));
  for (int k = 0; k < spec_.full_obs_dim; ++k) full[static_cast<std::size_t>(k)] = full_value(k);
  return full;
}

Obs MujocoEnv::observe() const {
  Obs obs(static_cast<std::size_t>(spec_.obs_dim));
  for (std::size_t i = 0; i < obs.size(); ++i) obs[i] = static_cast<float>(full_value(spec_.full_obs_index[i]));
  return obs;
}

void MujocoEnv::set_state(const std::vector<double>& qpos, const std::vector<double>& qvel) {
  if (static_cast<int>(qpos.size()) != model_->nq || static_cast<int>(qvel.size()) != model_->nv)
    throw Error(ExitCode::failure, "env '" + spec_.name + "': set_state needs " + std::to_string(model_->nq) +
                                       " qpos and " + std::to_string(model_->nv) + " qvel values, got " +
                                       std::to_string(qpos.size()) + " and " + std::to_string(qvel.size()));
  std::copy(qpos.begin(), qpos.end(), data_->qpos);
  std::copy(qvel.begin(), qvel.end(), data_->qvel);
  mj_forward(model_, data_);
}

}  // namespace ndrl::envs
