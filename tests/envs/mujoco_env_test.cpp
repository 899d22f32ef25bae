#include "ndrl/envs/mujoco_env.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "ndrl/core/error.hpp"
#include "ndrl/core/rng.hpp"

namespace ndrl::envs {
namespace {

std::unique_ptr<MujocoEnv> make(const std::string& name, const std::string& options = "", std::uint64_t seed = 0) {
  auto env = make_mujoco_env(name, options.empty() ? YAML::Node() : YAML::Load(options), seed);
  if (!env) throw std::runtime_error("not a MuJoCo env: " + name);
  return env;
}

std::vector<double> qpos_of(const MujocoEnv& env) {
  return {env.data()->qpos, env.data()->qpos + env.model()->nq};
}
std::vector<double> qvel_of(const MujocoEnv& env) {
  return {env.data()->qvel, env.data()->qvel + env.model()->nv};
}

Action random_action(Rng& rng, int dim, double bound = 1.0) {
  Action a(static_cast<std::size_t>(dim));
  for (auto& v : a) v = static_cast<float>(rng.uniform(-bound, bound));
  return a;
}

// One episode (or `max_steps` steps) with actions from a fixed stream, recorded in full.
struct Episode {
  std::vector<Obs> obs;
  std::vector<double> rewards;
  std::vector<std::vector<double>> qpos;
  bool terminated = false, truncated = false;
};
Episode run(MujocoEnv& env, std::optional<std::uint64_t> reset_seed, int max_steps, std::uint64_t action_seed = 99) {
  Rng actions(action_seed);
  Episode e;
  e.obs.push_back(env.reset(reset_seed));
  for (int t = 0; t < max_steps && !e.terminated && !e.truncated; ++t) {
    const auto r = env.step(random_action(actions, env.spec().act_dim));
    e.obs.push_back(r.obs);
    e.rewards.push_back(r.reward);
    e.qpos.push_back(qpos_of(env));
    e.terminated = r.terminated;
    e.truncated = r.truncated;
  }
  return e;
}

bool bit_identical(const Episode& a, const Episode& b) {
  return a.obs == b.obs && a.rewards == b.rewards && a.qpos == b.qpos;
}

// The spec's healthy rules (§1.4, §1.5), written out independently of the env.
bool hopper_healthy(const std::vector<double>& qpos, const std::vector<double>& qvel) {
  for (std::size_t i = 2; i < qpos.size(); ++i)
    if (!(std::fabs(qpos[i]) < 100.0)) return false;
  for (double v : qvel)
    if (!(std::fabs(v) < 100.0)) return false;
  return qpos[1] > 0.7 && std::fabs(qpos[2]) < 0.2;
}
bool walker_healthy(const std::vector<double>& qpos) {
  return qpos[1] > 0.8 && qpos[1] < 2.0 && qpos[2] > -1.0 && qpos[2] < 1.0;
}

const char* const kTasks[] = {"swimmer-stiff", "hopper-gauss-wind", "walker2d-gauss-wind"};

}  // namespace

TEST(MujocoSpec, DimsMasksAndKindsOfAllNineVariants) {
  struct Expected {
    std::string name, family;
    int obs, full, act;
    double dt;
    std::vector<int> hidden;
    bool can_terminate;
  };
  const std::vector<Expected> table = {
      {"swimmer-stiff", "swimmer", 10, 10, 2, 0.04, {}, false},
      {"swimmer-stiff-no-pos", "swimmer", 7, 10, 2, 0.04, {0, 1, 2}, false},
      {"swimmer-stiff-no-vel", "swimmer", 7, 10, 2, 0.04, {5, 6, 7}, false},
      {"hopper-gauss-wind", "hopper", 12, 12, 3, 0.008, {}, true},
      {"hopper-gauss-wind-no-pos", "hopper", 10, 12, 3, 0.008, {0, 1}, true},
      {"hopper-gauss-wind-no-vel", "hopper", 11, 12, 3, 0.008, {8}, true},
      {"walker2d-gauss-wind", "walker2d", 18, 18, 6, 0.008, {}, true},
      {"walker2d-gauss-wind-no-pos", "walker2d", 16, 18, 6, 0.008, {0, 1}, true},
      {"walker2d-gauss-wind-no-vel", "walker2d", 17, 18, 6, 0.008, {11}, true},
  };
  ASSERT_EQ(mujoco_variants().size(), table.size());
  for (std::size_t v = 0; v < table.size(); ++v) {
    const Expected& x = table[v];
    SCOPED_TRACE(x.name);
    EXPECT_EQ(mujoco_variants()[v].name, x.name);
    auto env = make(x.name, "", 3);
    const EnvSpec& s = env->spec();
    EXPECT_EQ(s.name, x.name);
    EXPECT_EQ(family_name(s.family), x.family);
    EXPECT_EQ(s.obs_dim, x.obs);
    EXPECT_EQ(s.full_obs_dim, x.full);
    EXPECT_EQ(s.act_dim, x.act);
    EXPECT_NEAR(s.dt_s, x.dt, 1e-15);
    EXPECT_EQ(s.max_episode_steps, 1000);
    EXPECT_EQ(s.masked_dims, x.hidden);
    EXPECT_EQ(s.can_terminate, x.can_terminate);
    EXPECT_EQ(s.act_low, std::vector<float>(static_cast<std::size_t>(x.act), -1.0f));
    EXPECT_EQ(s.act_high, std::vector<float>(static_cast<std::size_t>(x.act), 1.0f));
    ASSERT_EQ(s.obs_labels.size(), static_cast<std::size_t>(x.obs));
    ASSERT_EQ(s.obs_kinds.size(), static_cast<std::size_t>(x.obs));
    // The kept indices are the complement of the hidden ones, in order.
    std::vector<int> kept;
    for (int k = 0; k < x.full; ++k)
      if (std::find(x.hidden.begin(), x.hidden.end(), k) == x.hidden.end()) kept.push_back(k);
    EXPECT_EQ(s.full_obs_index, kept);
    // First half of the full observation is qpos, second half qvel.
    for (int i = 0; i < s.obs_dim; ++i) {
      const int k = kept[static_cast<std::size_t>(i)];
      const DimKind kind = s.obs_kinds[static_cast<std::size_t>(i)];
      const bool is_velocity = kind == DimKind::velocity || kind == DimKind::angular_velocity;
      EXPECT_EQ(is_velocity, k >= x.full / 2) << "obs " << i;
      // x (and y or z) are positions; everything else in qpos is an angle.
      const bool is_translation = k % (x.full / 2) < 2;
      EXPECT_EQ(kind == DimKind::position || kind == DimKind::velocity, is_translation) << "obs " << i;
    }
    // The masked observation is the full one at the kept indices.
    const Obs obs = env->reset();
    const auto full = env->full_observation();
    ASSERT_EQ(obs.size(), static_cast<std::size_t>(x.obs));
    ASSERT_EQ(full.size(), static_cast<std::size_t>(x.full));
    for (int i = 0; i < x.obs; ++i)
      EXPECT_EQ(obs[static_cast<std::size_t>(i)], static_cast<float>(full[static_cast<std::size_t>(kept[static_cast<std::size_t>(i)])]));
  }
  EXPECT_EQ(make("hopper-gauss-wind-no-vel")->spec().obs_index_of(8), -1);
  EXPECT_EQ(make("hopper-gauss-wind-no-vel")->spec().obs_index_of(9), 8);
  EXPECT_EQ(make_mujoco_env("det-cartpole", YAML::Node(), 0), nullptr);
}

TEST(MujocoModel, DerivedMassesAndFrictionsMatchTheSpec) {
  const std::map<std::string, std::map<std::string, double>> masses = {
      {"swimmer-stiff", {{"torso", 35.6047}, {"mid", 35.6047}, {"back", 35.6047}}},
      {"hopper-gauss-wind", {{"torso", 3.66519}, {"thigh", 4.05789}, {"leg", 2.78136}, {"foot", 5.31557}}},
      {"walker2d-gauss-wind",
       {{"torso", 3.66519}, {"thigh", 4.05789}, {"leg", 2.78136}, {"foot", 3.16673},
        {"thigh_left", 4.05789}, {"leg_left", 2.78136}, {"foot_left", 3.16673}}},
  };
  const std::map<std::string, double> totals = {
      {"swimmer-stiff", 106.814}, {"hopper-gauss-wind", 15.8200}, {"walker2d-gauss-wind", 23.6771}};
  for (const auto& [name, bodies] : masses) {
    SCOPED_TRACE(name);
    auto env = make(name);
    const mjModel* m = env->model();
    EXPECT_EQ(m->nbody, static_cast<int>(bodies.size()) + 1);
    double total = 0.0;
    for (const auto& [body, mass] : bodies) {
      const int id = mj_name2id(m, mjOBJ_BODY, body.c_str());
      ASSERT_GE(id, 0) << body;
      EXPECT_NEAR(m->body_mass[id], mass, 1e-4 * mass) << body;
      total += m->body_mass[id];
    }
    EXPECT_NEAR(total, totals.at(name), 1e-4 * totals.at(name));
  }
  auto swimmer = make("swimmer-stiff");
  const mjModel* s = swimmer->model();
  const int torso = mj_name2id(s, mjOBJ_BODY, "torso");
  EXPECT_NEAR(s->body_inertia[3 * torso + 0], 3.91757, 1e-4 * 3.91757);
  EXPECT_NEAR(s->body_inertia[3 * torso + 2], 0.173835, 1e-4 * 0.173835);
  EXPECT_STREQ(mj_id2name(s, mjOBJ_JOINT, 3), "motor1_rot");  // jnt_stiffness[3] is the noise
  EXPECT_DOUBLE_EQ(s->opt.density, 4000.0);
  EXPECT_DOUBLE_EQ(s->opt.viscosity, 0.1);

  auto walker = make("walker2d-gauss-wind");
  const mjModel* w = walker->model();
  EXPECT_DOUBLE_EQ(w->geom_friction[3 * mj_name2id(w, mjOBJ_GEOM, "foot_geom")], 0.9);
  EXPECT_DOUBLE_EQ(w->geom_friction[3 * mj_name2id(w, mjOBJ_GEOM, "foot_left_geom")], 1.9);
  EXPECT_DOUBLE_EQ(w->opt.density, 1.0);
  EXPECT_DOUBLE_EQ(make("hopper-gauss-wind")->model()->opt.density, 0.0);
  EXPECT_DOUBLE_EQ(make("hopper-gauss-wind", "fluid_density: 1.0")->model()->opt.density, 1.0);
}

TEST(MujocoReward, EqualsForwardVelocityFromQposPlusHealthyMinusCtrlCostOfTheRawAction) {
  struct Weights {
    const char* name;
    double dt, ctrl_weight, healthy;
  };
  for (const Weights& w : {Weights{"swimmer-stiff", 0.04, 1e-4, 0.0}, Weights{"hopper-gauss-wind", 0.008, 1e-3, 1.0},
                           Weights{"walker2d-gauss-wind", 0.008, 1e-3, 1.0}}) {
    SCOPED_TRACE(w.name);
    auto env = make(w.name, "", 5);
    env->reset();
    Rng rng(11);
    for (int t = 0; t < 20; ++t) {
      // Beyond the control range: MuJoCo clamps the control, the cost sees the raw value.
      const Action a = random_action(rng, env->spec().act_dim, 2.0);
      const double x_before = env->data()->qpos[0];
      const auto r = env->step(a);
      double sq = 0.0;
      for (float v : a) sq += double(v) * double(v);
      const double expected = (env->data()->qpos[0] - x_before) / w.dt + w.healthy - w.ctrl_weight * sq;
      EXPECT_NEAR(r.reward, expected, 1e-9 * std::max(1.0, std::fabs(expected))) << "step " << t;
      if (r.terminated) break;
    }
  }
}

TEST(MujocoReward, ActionsBeyondTheControlRangeActAsTheClampedAction) {
  for (const char* name : kTasks) {
    SCOPED_TRACE(name);
    auto raw = make(name, "", 4);
    auto clamped = make(name, "", 4);
    raw->reset();
    clamped->reset();
    const int dim = raw->spec().act_dim;
    Action big(static_cast<std::size_t>(dim)), unit(static_cast<std::size_t>(dim));
    for (int i = 0; i < dim; ++i) {
      big[static_cast<std::size_t>(i)] = i % 2 ? -3.0f : 1.5f;
      unit[static_cast<std::size_t>(i)] = i % 2 ? -1.0f : 1.0f;
    }
    for (int t = 0; t < 5; ++t) {
      const auto a = raw->step(big);
      const auto b = clamped->step(unit);
      EXPECT_EQ(a.obs, b.obs);
      EXPECT_LT(a.reward, b.reward);  // the cost of the raw action is larger
    }
  }
}

TEST(MujocoTermination, HopperRulesAreStrictOnZAngleAndStateRange) {
  auto env = make("hopper-gauss-wind");
  const std::vector<double> q0 = {0, 1.25, 0, 0, 0, 0}, v0(6, 0.0);
  auto healthy_with = [&](std::vector<double> q, std::vector<double> v) {
    env->set_state(q, v);
    return env->healthy();
  };
  EXPECT_TRUE(healthy_with(q0, v0));
  auto q = q0;
  q[1] = 0.7;
  EXPECT_FALSE(healthy_with(q, v0));
  q[1] = std::nextafter(0.7, 1.0);
  EXPECT_TRUE(healthy_with(q, v0));
  q = q0;
  q[2] = 0.2;
  EXPECT_FALSE(healthy_with(q, v0));
  q[2] = -0.2;
  EXPECT_FALSE(healthy_with(q, v0));
  q[2] = 0.199;
  EXPECT_TRUE(healthy_with(q, v0));
  for (int j = 0; j < 6; ++j) {  // every velocity, x's included, is in the range test
    auto v = v0;
    v[static_cast<std::size_t>(j)] = 100.0;
    EXPECT_FALSE(healthy_with(q0, v)) << "qvel " << j;
    v[static_cast<std::size_t>(j)] = -99.9;
    EXPECT_TRUE(healthy_with(q0, v)) << "qvel " << j;
  }
  q = q0;
  q[0] = 1000.0;  // x is not in the range test
  EXPECT_TRUE(healthy_with(q, v0));

  // Through step(): a tilted torso, and a torso flying at 150 m/s (observed clipped to 10).
  q = q0;
  q[2] = 0.5;
  env->set_state(q, v0);
  EXPECT_TRUE(env->step({0, 0, 0}).terminated);
  auto v = v0;
  v[0] = 150.0;
  env->set_state(q0, v);
  const auto r = env->step({0, 0, 0});
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.obs[6], 10.0f);
  EXPECT_GT(env->data()->qvel[0], 100.0);
}

TEST(MujocoTermination, WalkerRulesAreStrictOnZAndAngleWithNoStateRange) {
  auto env = make("walker2d-gauss-wind");
  const std::vector<double> q0 = {0, 1.25, 0, 0, 0, 0, 0, 0, 0}, v0(9, 0.0);
  auto healthy_with = [&](std::vector<double> q, std::vector<double> v) {
    env->set_state(q, v);
    return env->healthy();
  };
  EXPECT_TRUE(healthy_with(q0, v0));
  auto q = q0;
  for (double z : {0.8, 2.0, 0.5, 2.5}) {
    q[1] = z;
    EXPECT_FALSE(healthy_with(q, v0)) << "z " << z;
  }
  for (double z : {std::nextafter(0.8, 1.0), std::nextafter(2.0, 1.0)}) {
    q[1] = z;
    EXPECT_TRUE(healthy_with(q, v0)) << "z " << z;
  }
  q = q0;
  for (double angle : {1.0, -1.0}) {
    q[2] = angle;
    EXPECT_FALSE(healthy_with(q, v0)) << "angle " << angle;
  }
  q[2] = -0.999;
  EXPECT_TRUE(healthy_with(q, v0));
  EXPECT_TRUE(healthy_with(q0, std::vector<double>(9, 500.0)));  // no state-range test
  const auto full = env->full_observation();  // observed velocities clipped to +-10
  EXPECT_EQ(std::vector<double>(full.begin() + 9, full.end()), std::vector<double>(9, 10.0));

  q = q0;
  q[2] = 1.3;
  env->set_state(q, v0);
  EXPECT_TRUE(env->step(Action(6, 0.0f)).terminated);
}

TEST(MujocoTermination, TerminatedMatchesTheSpecRulesAlongRandomEpisodes) {
  for (const char* name : {"hopper-gauss-wind", "walker2d-gauss-wind"}) {
    SCOPED_TRACE(name);
    auto env = make(name, "", 8);
    Rng rng(21);
    int episodes_ended = 0;
    for (int episode = 0; episode < 5; ++episode) {
      env->reset();
      for (int t = 0; t < 1000; ++t) {
        const auto r = env->step(random_action(rng, env->spec().act_dim));
        const auto q = qpos_of(*env), v = qvel_of(*env);
        const bool expected = std::string(name) == "hopper-gauss-wind" ? !hopper_healthy(q, v) : !walker_healthy(q);
        ASSERT_EQ(r.terminated, expected) << "episode " << episode << " step " << t;
        if (r.terminated) {
          ++episodes_ended;
          break;
        }
      }
    }
    EXPECT_EQ(episodes_ended, 5);  // random actions topple both within 1000 steps
  }
}

TEST(MujocoTermination, SwimmerNeverTerminatesAndTruncatesAtExactly1000Steps) {
  auto env = make("swimmer-stiff", "", 2);
  env->reset();
  Rng rng(3);
  for (int t = 1; t <= 1000; ++t) {
    const auto r = env->step(random_action(rng, 2));
    ASSERT_FALSE(r.terminated) << "step " << t;
    ASSERT_EQ(r.truncated, t == 1000) << "step " << t;
    ASSERT_EQ(env->elapsed_steps(), t);
  }
  // A state the hopper or walker rules would reject is healthy for the swimmer.
  env->set_state({0, 0, 3.0, 1.5, -1.5}, {0, 0, 0, 0, 0});
  EXPECT_TRUE(env->healthy());
  env->set_state({0, 0, 0, 0, 0}, {0, 0, 0, 25.0, -30.0});  // the swimmer clips nothing
  EXPECT_EQ(env->full_observation()[8], 25.0);
  EXPECT_EQ(env->full_observation()[9], -30.0);
  EXPECT_FALSE(env->step({0, 0}).terminated);
  env->reset();
  EXPECT_EQ(env->elapsed_steps(), 0);
}

TEST(MujocoTermination, TruncationCounterFollowsMaxEpisodeSteps) {
  for (const char* name : {"hopper-gauss-wind", "walker2d-gauss-wind"}) {
    SCOPED_TRACE(name);
    auto env = make(name, "max_episode_steps: 7");
    EXPECT_EQ(env->spec().max_episode_steps, 7);
    for (int episode = 0; episode < 2; ++episode) {  // the counter restarts at reset
      env->reset();
      for (int t = 1; t <= 7; ++t) {
        const auto r = env->step(Action(static_cast<std::size_t>(env->spec().act_dim), 0.0f));
        EXPECT_FALSE(r.terminated) << t;
        EXPECT_EQ(r.truncated, t == 7) << t;
        EXPECT_EQ(env->elapsed_steps(), t);
      }
    }
  }
}

TEST(MujocoReset, StateIsInitPlusUniformNoiseWithinTheScale) {
  struct Case {
    const char* name;
    double c;
    std::vector<double> init_qpos;
  };
  const std::vector<Case> cases = {
      {"swimmer-stiff", 0.1, std::vector<double>(5, 0.0)},
      {"hopper-gauss-wind", 0.005, {0, 1.25, 0, 0, 0, 0}},
      {"walker2d-gauss-wind", 0.005, {0, 1.25, 0, 0, 0, 0, 0, 0, 0}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    auto env = make(c.name, "", 17);
    // Extremes of the deviations from init: [0] qpos, [1] qvel.
    double lowest[2] = {0.0, 0.0}, highest[2] = {0.0, 0.0};
    for (int episode = 0; episode < 20; ++episode) {
      const Obs obs = env->reset();
      const auto q = qpos_of(*env), v = qvel_of(*env);
      for (std::size_t i = 0; i < q.size(); ++i) {
        const double dev = q[i] - c.init_qpos[i];
        EXPECT_LE(std::fabs(dev), c.c) << "qpos " << i;
        lowest[0] = std::min(lowest[0], dev);
        highest[0] = std::max(highest[0], dev);
      }
      for (std::size_t i = 0; i < v.size(); ++i) {
        EXPECT_LE(std::fabs(v[i]), c.c) << "qvel " << i;
        lowest[1] = std::min(lowest[1], v[i]);
        highest[1] = std::max(highest[1], v[i]);
      }
      EXPECT_EQ(obs[1], static_cast<float>(q[1]));
      EXPECT_EQ(env->elapsed_steps(), 0);
    }
    // U(-c, c) fills both sides of its range (100+ draws a side: each bound is reached within 10%).
    for (int g = 0; g < 2; ++g) {
      EXPECT_LT(lowest[g], -0.9 * c.c) << (g ? "qvel" : "qpos");
      EXPECT_GT(highest[g], 0.9 * c.c) << (g ? "qvel" : "qpos");
    }
    auto exact = make(c.name, "reset_noise_scale: 0");
    exact->reset();
    EXPECT_EQ(qpos_of(*exact), c.init_qpos);
    EXPECT_EQ(qvel_of(*exact), std::vector<double>(c.init_qpos.size(), 0.0));
  }
}

TEST(MujocoNoise, WalkerWindChangesTrajectories) {
  auto windy = make("walker2d-gauss-wind", "", 6);
  auto calm = make("walker2d-gauss-wind", "noise_std: 0", 6);
  const Episode a = run(*windy, std::nullopt, 100), b = run(*calm, std::nullopt, 100);
  ASSERT_EQ(a.obs.front(), b.obs.front());  // same reset; only the wind differs
  EXPECT_FALSE(bit_identical(a, b));
  EXPECT_NE(windy->model()->opt.wind[0], 0.0);
  EXPECT_EQ(windy->model()->opt.wind[0], windy->model()->opt.wind[2]);  // one draw, all axes
  EXPECT_EQ(calm->model()->opt.wind[0], 0.0);
}

TEST(MujocoNoise, HopperWindActsOnlyWithAFluidDensity) {
  auto windy = make("hopper-gauss-wind", "", 6);
  auto calm = make("hopper-gauss-wind", "noise_std: 0", 6);
  const Episode a = run(*windy, std::nullopt, 200), b = run(*calm, std::nullopt, 200);
  EXPECT_NE(windy->model()->opt.wind[1], 0.0);  // the wind is set ...
  EXPECT_TRUE(bit_identical(a, b));             // ... and does nothing at density 0 (D1)

  auto windy_fluid = make("hopper-gauss-wind", "fluid_density: 1.0", 6);
  auto calm_fluid = make("hopper-gauss-wind", "{fluid_density: 1.0, noise_std: 0}", 6);
  EXPECT_FALSE(bit_identical(run(*windy_fluid, std::nullopt, 200), run(*calm_fluid, std::nullopt, 200)));
}

TEST(MujocoNoise, SwimmerStiffnessNoiseChangesTrajectoriesThroughJoint3Only) {
  auto noisy = make("swimmer-stiff", "", 6);
  auto clean = make("swimmer-stiff", "noise_std: 0", 6);
  const Episode a = run(*noisy, std::nullopt, 50), b = run(*clean, std::nullopt, 50);
  ASSERT_EQ(a.obs.front(), b.obs.front());
  EXPECT_FALSE(bit_identical(a, b));
  const mjModel* m = noisy->model();
  EXPECT_NE(m->jnt_stiffness[3], 0.0);
  for (int j = 0; j < m->njnt; ++j)
    if (j != 3) EXPECT_EQ(m->jnt_stiffness[j], 0.0) << "joint " << j;
  EXPECT_EQ(clean->model()->jnt_stiffness[3], 0.0);
  // The draws have the configured scale: over many frames |k| averages 500 * sqrt(2 / pi).
  double sum_abs = 0.0;
  const int n = 4000;
  for (int t = 0; t < n; ++t) {
    noisy->step({0, 0});
    sum_abs += std::fabs(m->jnt_stiffness[3]);  // the last of each step's 4 frames
  }
  EXPECT_NEAR(sum_abs / n, 500.0 * std::sqrt(2.0 / M_PI), 500.0 * 0.05);
}

TEST(MujocoDeterminism, SameSeedSameEpisodeOtherSeedOtherEpisode) {
  for (const char* name : kTasks) {
    SCOPED_TRACE(name);
    auto a = make(name, "", 42), b = make(name, "", 42), c = make(name, "", 43);
    const Episode ea = run(*a, std::nullopt, 300), eb = run(*b, std::nullopt, 300), ec = run(*c, std::nullopt, 300);
    EXPECT_TRUE(bit_identical(ea, eb));
    EXPECT_FALSE(bit_identical(ea, ec));
    EXPECT_NE(ea.obs.front(), ec.obs.front());  // different reset draws

    // reset(seed) re-derives both streams: the same episode again, on a used env, and on an env
    // built with another seed.
    EXPECT_TRUE(bit_identical(run(*a, 42, 300), ea));
    EXPECT_TRUE(bit_identical(run(*c, 42, 300), ea));
  }
}

TEST(MujocoDeterminism, ProcessNoiseComesFromTheEnvsOwnStream) {
  // Same reset state (no reset noise), different seeds: the noise alone makes them differ, and
  // an env stepped in between does not disturb another's stream.
  auto a = make("walker2d-gauss-wind", "reset_noise_scale: 0", 1);
  auto b = make("walker2d-gauss-wind", "reset_noise_scale: 0", 2);
  auto a2 = make("walker2d-gauss-wind", "reset_noise_scale: 0", 1);
  const Episode ea = run(*a, std::nullopt, 100);
  const Episode eb = run(*b, std::nullopt, 100);
  EXPECT_EQ(ea.obs.front(), eb.obs.front());
  EXPECT_FALSE(bit_identical(ea, eb));
  EXPECT_TRUE(bit_identical(run(*a2, std::nullopt, 100), ea));
}

TEST(MujocoSimulator, AnUnstableStateIsResetByMujocoAndItsWarningLeavesNoFileBehind) {
  namespace fs = std::filesystem;
  const fs::path before = fs::current_path();
  const fs::path dir = fs::temp_directory_path() / ("ndrl_mujoco_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::current_path(dir);
  auto env = make("swimmer-stiff");
  env->reset();
  env->set_state({0, 0, 0, 0, 0}, {1e12, 0, 0, 0, 0});  // beyond MuJoCo's bound on velocities
  env->step({0, 0});
  const bool warned = env->data()->warning[mjWARN_BADQVEL].number > 0;
  const bool log_file = fs::exists(dir / "MUJOCO_LOG.TXT");
  fs::current_path(before);
  fs::remove_all(dir);
  EXPECT_TRUE(warned);
  EXPECT_FALSE(log_file);
  EXPECT_LT(std::fabs(env->data()->qvel[0]), 1e3);  // reset by MuJoCo, then stepped from rest
}

TEST(MujocoOptions, BadValuesAreBadInputNamingTheField) {
  const std::pair<const char*, const char*> bad[] = {
      {"noise_std: -1", "env_options.noise_std"},
      {"fluid_density: -0.5", "env_options.fluid_density"},
      {"reset_noise_scale: -0.1", "env_options.reset_noise_scale"},
      {"frame_skip: 0", "env_options.frame_skip"},
      {"max_episode_steps: 0", "env_options.max_episode_steps"},
      {"noise_sd: 3", "env_options.noise_std"},  // unknown key: the nearest is suggested
      {"frame_skip: two", "env_options.frame_skip"},
  };
  for (const auto& [options, field] : bad) {
    SCOPED_TRACE(options);
    try {
      make("hopper-gauss-wind", options);
      ADD_FAILURE() << "accepted";
    } catch (const BadInput& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
  auto env = make("hopper-gauss-wind", "frame_skip: 2");
  EXPECT_NEAR(env->spec().dt_s, 0.004, 1e-15);
}

}  // namespace ndrl::envs
