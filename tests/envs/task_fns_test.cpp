#include "ndrl/envs/task_fns.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/rng.hpp"
#include "ndrl/envs/registry.hpp"

namespace ndrl::envs {
namespace {

struct Recorded {
  torch::Tensor obs, act, next_obs;  // [N, S], [N, A], [N, S]
  std::vector<double> reward;
  std::vector<bool> terminated;
  double max_abs_x = 0.0;
};

// Random-policy transitions of `episodes` episodes (each cut at `max_steps`).
Recorded record(const std::string& name, int episodes, int max_steps, std::uint64_t seed) {
  auto env = make_env(name, seed);
  const auto& spec = env->spec();
  Rng rng(seed + 100);
  std::vector<float> obs_v, act_v, next_v;
  Recorded rec;
  for (int e = 0; e < episodes; ++e) {
    Obs obs = e == 0 ? env->reset(seed) : env->reset();
    for (int t = 0; t < max_steps; ++t) {
      Action a(static_cast<std::size_t>(spec.act_dim));
      for (auto& v : a) v = static_cast<float>(rng.uniform(-1.0, 1.0));
      const StepResult r = env->step(a);
      obs_v.insert(obs_v.end(), obs.begin(), obs.end());
      act_v.insert(act_v.end(), a.begin(), a.end());
      next_v.insert(next_v.end(), r.obs.begin(), r.obs.end());
      rec.reward.push_back(r.reward);
      rec.terminated.push_back(r.terminated);
      if (spec.obs_index_of(0) == 0) rec.max_abs_x = std::max(rec.max_abs_x, std::fabs(static_cast<double>(r.obs[0])));
      if (r.terminated || r.truncated) break;
      obs = r.obs;
    }
  }
  const auto n = static_cast<std::int64_t>(rec.reward.size());
  rec.obs = torch::from_blob(obs_v.data(), {n, spec.obs_dim}).clone();
  rec.act = torch::from_blob(act_v.data(), {n, spec.act_dim}).clone();
  rec.next_obs = torch::from_blob(next_v.data(), {n, spec.obs_dim}).clone();
  return rec;
}

TaskFns task_for(const std::string& name, const std::string& reward_feature, const std::string& pomdp_termination) {
  TaskOptions options;
  options.reward_feature = parse_enum<RewardFeature>("reward_feature", reward_feature);
  options.pomdp_termination = parse_enum<PomdpTermination>("pomdp_termination", pomdp_termination);
  return TaskFns(make_env(name, 0)->spec(), options);
}

std::vector<bool> to_bools(const torch::Tensor& t) {
  const auto c = t.contiguous();
  return std::vector<bool>(c.data_ptr<bool>(), c.data_ptr<bool>() + c.numel());
}

}  // namespace

class TaskFnsAgreement : public ::testing::TestWithParam<std::string> {};

// Full and no-vel observations keep x at index 0, so the batched reward is the env's up to the
// float32 rounding of x in the observation: |error| <= 2 ulp(max |x|) / dt (plus float32 sums).
TEST_P(TaskFnsAgreement, RewardAndTerminationEqualTheEnvsOnRandomTransitions) {
  const std::string name = GetParam();
  const Recorded rec = record(name, 30, 300, 17);
  const TaskFns task = task_for(name, "faithful", "observable");
  const auto reward = task.reward(rec.obs, rec.act, rec.next_obs);
  const auto terminated = to_bools(task.terminated(rec.next_obs));
  ASSERT_EQ(reward.dim(), 1);
  const double ulp = std::nextafter(static_cast<float>(rec.max_abs_x + 1.0), 1e9f) - static_cast<float>(rec.max_abs_x + 1.0);
  const double tolerance = 2.0 * ulp / task.spec().dt_s + 1e-5 * 4;
  int n_terminated = 0;
  for (std::size_t i = 0; i < rec.reward.size(); ++i) {
    ASSERT_NEAR(reward[static_cast<std::int64_t>(i)].item<double>(), rec.reward[i], tolerance) << "transition " << i;
    ASSERT_EQ(terminated[i], rec.terminated[i]) << "transition " << i;
    n_terminated += rec.terminated[i] ? 1 : 0;
  }
  if (task.spec().can_terminate) EXPECT_GT(n_terminated, 0) << "the sample must contain terminations";
}

INSTANTIATE_TEST_SUITE_P(FullAndNoVel, TaskFnsAgreement,
                         ::testing::Values("det-cartpole", "stoch-cartpole", "stoch-cartpole-varlen", "swimmer-stiff",
                                           "swimmer-stiff-no-vel", "hopper-gauss-wind", "hopper-gauss-wind-no-vel",
                                           "walker2d-gauss-wind", "walker2d-gauss-wind-no-vel"),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (auto& c : s) if (c == '-') c = '_';
                           return s;
                         });

TEST(TaskFns, BatchesOverLeadingDimensions) {
  const TaskFns task = task_for("hopper-gauss-wind", "faithful", "never");
  const auto obs = torch::randn({5, 7, 12}) * 0.1;
  const auto act = torch::rand({5, 7, 3}) * 2 - 1;
  const auto next = obs + torch::randn({5, 7, 12}) * 0.01;
  const auto r = task.reward(obs, act, next);
  ASSERT_EQ(r.sizes(), (std::vector<std::int64_t>{5, 7}));
  const auto expected = (next.select(-1, 0) - obs.select(-1, 0)) / 0.008 + 1.0 - 1e-3 * act.square().sum(-1);
  EXPECT_TRUE(torch::allclose(r, expected));
  EXPECT_EQ(task.terminated(next).sizes(), (std::vector<std::int64_t>{5, 7}));
}

// In no-pos variants x is hidden: faithful mode reads the angle in feature 0 (the authors'
// quirk), the corrected mode the observed forward velocity averaged over the step, which can
// only approximate the displacement over the step's 4 frames. Required: it explains at least
// 90% of the true reward's variance (measured: hopper and walker2d above 99%, swimmer, whose
// stiffness noise shakes the velocity inside a 0.04 s step, 96%), and faithful mode is far off.
TEST(TaskFns, NoPosCorrectedRewardTracksTheEnvFaithfulDoesNot) {
  for (const std::string name : {"hopper-gauss-wind-no-pos", "walker2d-gauss-wind-no-pos", "swimmer-stiff-no-pos"}) {
    const Recorded rec = record(name, 20, 200, 5);
    const auto truth = torch::tensor(rec.reward, torch::kDouble).to(torch::kFloat);
    const auto corrected = task_for(name, "corrected", "never").reward(rec.obs, rec.act, rec.next_obs);
    const auto faithful = task_for(name, "faithful", "never").reward(rec.obs, rec.act, rec.next_obs);
    const double spread = truth.std().item<double>();
    const double err_corrected = (corrected - truth).square().mean().sqrt().item<double>();
    const double err_faithful = (faithful - truth).square().mean().sqrt().item<double>();
    EXPECT_LT(err_corrected * err_corrected, 0.1 * spread * spread) << name << " corrected RMSE " << err_corrected << " vs reward std " << spread;
    EXPECT_GT(err_faithful, 3.0 * err_corrected) << name;
  }
}

TEST(TaskFns, NoPosTerminationNeverOrFromObservedAngleOnly) {
  for (const std::string name : {"hopper-gauss-wind-no-pos", "walker2d-gauss-wind-no-pos"}) {
    const Recorded rec = record(name, 30, 300, 8);
    EXPECT_FALSE(task_for(name, "faithful", "never").terminated(rec.next_obs).any().item<bool>());
    const auto observable = to_bools(task_for(name, "faithful", "observable").terminated(rec.next_obs));
    int caught = 0;
    for (std::size_t i = 0; i < observable.size(); ++i) {
      if (observable[i]) EXPECT_TRUE(rec.terminated[i]) << name << ": a termination the env did not report, at " << i;
      caught += observable[i] ? 1 : 0;
    }
    EXPECT_GT(caught, 0) << name;
  }
}

// The modes are enums read once: an unknown name is refused at the read, naming the field and
// what is allowed, and the names round-trip through the config writer.
TEST(TaskFns, UnknownModesAreRefusedWhenReadAndNamesRoundTrip) {
  TaskOptions options;
  try {
    ConfigReader::read(YAML::Load("{reward_feature: faithfull}"), "task", options);
    ADD_FAILURE() << "no error";
  } catch (const BadInput& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("field 'task.reward_feature' = faithfull: must be one of faithful, corrected"), std::string::npos)
        << what;
    EXPECT_NE(what.find("did you mean 'faithful'"), std::string::npos) << what;
  }
  EXPECT_THROW(ConfigReader::read(YAML::Load("{pomdp_termination: [never]}"), "task", options), BadInput);
  ConfigReader::read(YAML::Load("{reward_feature: corrected, pomdp_termination: observable}"), "task", options);
  EXPECT_EQ(options.reward_feature, RewardFeature::corrected);
  EXPECT_EQ(options.pomdp_termination, PomdpTermination::observable);
  const YAML::Node written = ConfigWriter::to_yaml(options);
  EXPECT_EQ(written["reward_feature"].as<std::string>(), "corrected");
  EXPECT_EQ(written["pomdp_termination"].as<std::string>(), "observable");
}

}  // namespace ndrl::envs
