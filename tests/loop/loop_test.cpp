// The MuJoCo loop one tiny epoch at a time: each driver (Algorithm 1 over N-SDE and L-SDE, SAC,
// MBPO) runs its epoch and leaves the counters its config implies, and the named checkpoint
// gives a fresh run state back every entry.
#include <gtest/gtest.h>
#include <torch/torch.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "ndrl/core/config.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/experiments/mujoco_planning.hpp"
#include "ndrl/loop/drivers.hpp"
#include "ndrl/loop/phases.hpp"

namespace ndrl::loop {
namespace {

namespace fs = std::filesystem;

constexpr int kEpochLength = 50, kEvalEpisodes = 2, kWarmupTrain = 120, kWarmupVal = 60, kExplore = 100;

MujocoPlanningConfig tiny(const std::string& method, int epochs = 1) {
  const std::string yaml = "{method: " + method + ", env: {name: hopper-gauss-wind, fluid_density: 1}, seed: 4, epochs: " +
                           std::to_string(epochs) + ", epoch_length: " + std::to_string(kEpochLength) +
                           ", max_episode_steps: 30, data: {warmup_train_steps: " + std::to_string(kWarmupTrain) +
                           ", warmup_val_steps: " + std::to_string(kWarmupVal) + "}" +
                           ", eval_episodes: " + std::to_string(kEvalEpisodes) +
                           ", planning: {population: 16, horizon: 2}, sac: {batch: 16, hidden: 16},"
                           " ode: {width: 16}, ode_fit: {max_epochs: 2}, wgan: {iterations: 3, later_iterations: 2},"
                           " lode: {field_width: 16}, mbpo: {exploration_steps: " +
                           std::to_string(kExplore) +
                           ", retrain_every: 20, rollout_batch: 30, min_pool: 50, updates_per_step: 2},"
                           " ens: {hidden: [16, 16], weight_decay: [0.0001, 0.0001, 0.0001]}, ens_fit: {max_epochs: 2}}";
  return experiments::resolve_mujoco_planning_config(YAML::Load(yaml));
}

class LoopDir : public ::testing::TestWithParam<std::string> {
 protected:
  LoopDir() : path_(fs::temp_directory_path() / ("ndrl_loop_test_" + std::to_string(::getpid()) + "_" + GetParam())) {
    fs::remove_all(path_);
  }
  ~LoopDir() override { fs::remove_all(path_); }
  RunDir open(const MujocoPlanningConfig& c) { return RunDir::open(path_, resolved_yaml_text(c)); }
  fs::path path_;
};

bool same_parameters(torch::nn::Module& a, torch::nn::Module& b) {
  const auto pa = a.named_parameters(), pb = b.named_parameters();
  if (pa.size() != pb.size()) return false;
  for (const auto& item : pa)
    if (!torch::equal(item.value(), pb[item.key()])) return false;
  return true;
}

using Drivers = LoopDir;

// One epoch of the method's driver: the warm-up (or exploration) and one epoch of real steps,
// each step counted once; SAC updated; one evaluation of eval_episodes; a checkpoint naming
// epoch 1; the planners' predictions and MBPO's model pool.
TEST_P(Drivers, OneTinyEpochLeavesTheCountsItsConfigImplies) {
  const auto c = tiny(GetParam());
  RunState s(c);
  const RunDir dir = open(c);
  run(s, dir);
  EXPECT_EQ(s.progress.epochs_done, 1);
  EXPECT_EQ(s.progress.env_steps, kEpochLength);
  EXPECT_GE(s.progress.episodes, 2);  // episodes of at most 30 steps
  EXPECT_GT(s.progress.sac_updates, 0);
  EXPECT_LE(s.progress.sac_updates, c.mbpo_method() ? 2 * kEpochLength : kEpochLength);
  EXPECT_EQ(s.eval_rows.size(), static_cast<std::size_t>(kEvalEpisodes));
  EXPECT_TRUE(std::isfinite(s.metrics.last("eval", "mean_return")));
  const std::int64_t real_steps = kEpochLength + (c.mbpo_method() ? kExplore : c.method == Method::sac ? kWarmupTrain + kWarmupVal : 0);
  EXPECT_EQ(s.replay.size(), real_steps);
  EXPECT_EQ(fs::exists(dir.file("predictions.csv")), c.planning_model());
  EXPECT_EQ(s.model_pool != nullptr, c.mbpo_method());
  if (s.model_pool) EXPECT_GT(s.model_pool->size(), 0);
  if (c.planning_model()) EXPECT_GT(s.model_train.size(), 0);  // the warm-up's windows and the epoch's
  const YAML::Node manifest = load_yaml_file(dir.checkpoints() / "manifest.yaml");
  EXPECT_EQ(manifest["epochs_done"].as<int>(), 1);
  EXPECT_EQ(manifest["phase"].as<std::string>(), "done");
}

INSTANTIATE_TEST_SUITE_P(Methods, Drivers, ::testing::Values("sac", "sde", "lsde", "mbpo"),
                         [](const auto& info) { return info.param; });

using Checkpoint = LoopDir;

// After an epoch, a fresh state restored from the directory equals the one that saved it in
// every counter, buffer and network, and the next epoch of both draws the same numbers.
TEST_P(Checkpoint, RestoresEveryNamedEntryAndTheNextEpochAgrees) {
  const auto c = tiny(GetParam(), 2);
  const RunDir dir = open(c);
  RunState a(c);
  if (c.mbpo_method()) explore(a); else warm_up(a);
  auto streams = epoch_streams(a, 0);
  if (c.mbpo_method()) run_mbpo_epoch(a, 0, streams); else run_episodes(a, c.planning_model() ? planner_actions(a) : policy_actions(a), 0, streams);
  a.progress.epochs_done = 1;
  save_checkpoint(a, dir);

  RunState b(c);
  ASSERT_TRUE(restore_checkpoint(b, dir));
  EXPECT_EQ(b.progress.epochs_done, 1);
  EXPECT_EQ(b.progress.env_steps, a.progress.env_steps);
  EXPECT_EQ(b.progress.sac_updates, a.progress.sac_updates);
  EXPECT_EQ(b.progress.episodes, a.progress.episodes);
  EXPECT_EQ(b.stats.count(), a.stats.count());
  EXPECT_EQ(b.stats.raw_mean(), a.stats.raw_mean());
  EXPECT_EQ(b.replay.size(), a.replay.size());
  EXPECT_TRUE(torch::equal(b.replay.state().obs, a.replay.state().obs));
  EXPECT_EQ(b.model_train.size(), a.model_train.size());
  EXPECT_EQ(b.model_val.size(), a.model_val.size());
  EXPECT_EQ(b.metrics.size(), a.metrics.size());
  EXPECT_TRUE(same_parameters(*b.agent.actor(), *a.agent.actor()));
  EXPECT_TRUE(same_parameters(*b.agent.target_critic(), *a.agent.target_critic()));
  if (a.models) {
    EXPECT_TRUE(same_parameters(b.models->model(), a.models->model()));
    EXPECT_EQ(b.models->model_epochs(), a.models->model_epochs());
    EXPECT_EQ(b.models->gan_iterations(), a.models->gan_iterations());
  }
  EXPECT_EQ(b.model_pool != nullptr, a.model_pool != nullptr);
  if (a.model_pool) EXPECT_EQ(b.model_pool->size(), a.model_pool->size());

  for (RunState* s : {&a, &b}) {
    auto next = epoch_streams(*s, 1);
    if (c.planning_model()) model_round(*s, 1, next.gen);
    if (c.mbpo_method()) run_mbpo_epoch(*s, 1, next); else run_episodes(*s, c.planning_model() ? planner_actions(*s) : policy_actions(*s), 1, next);
  }
  EXPECT_EQ(b.progress.env_steps, a.progress.env_steps);
  EXPECT_EQ(b.metrics.last("train", "episode_return"), a.metrics.last("train", "episode_return"));
  EXPECT_TRUE(same_parameters(*b.agent.actor(), *a.agent.actor()));
}

INSTANTIATE_TEST_SUITE_P(Methods, Checkpoint, ::testing::Values("sac", "lsde", "mbpo"),
                         [](const auto& info) { return info.param; });

// A manifest of a format this build does not know is one BadInput line that names it.
TEST(CheckpointFormat, AnUnknownFormatIsRefusedWithOneLine) {
  const auto c = tiny("sac");
  const fs::path path = fs::temp_directory_path() / ("ndrl_loop_format_" + std::to_string(::getpid()));
  fs::remove_all(path);
  const RunDir dir = RunDir::open(path, resolved_yaml_text(c));
  write_file_atomic(dir.checkpoints() / "manifest.yaml", "format: 7\nepochs_done: 0\nstate: state-0.pt\n");
  RunState s(c);
  try {
    restore_checkpoint(s, dir);
    ADD_FAILURE() << "no error";
  } catch (const BadInput& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("format 7"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  fs::remove_all(path);
}

// mujoco-pipeline.md §9.3 and difference 21: MBPO's rollouts never terminate in a POMDP variant
// by default (the code's rule), and mbpo.pomdp_termination: observable applies the env's rules
// to what is observed. A healthy reset row and the same row with z = 0.5 (below the hopper's
// 0.7) ask the run state's task functions, on hopper no-vel (z observed) and on the full hopper.
TEST(MbpoTermination, PomdpRolloutsEndOnlyWhenTheConfigAsksAndFullEnvsAlways) {
  const auto terminated_rows = [](const std::string& env, const std::string& rule) {
    std::string yaml = "{method: mbpo, env: {name: " + env + ", fluid_density: 1}, seed: 1, sac: {batch: 16, hidden: 16}," +
                       " ens: {hidden: [16, 16], weight_decay: [0.0001, 0.0001, 0.0001]}";
    if (!rule.empty()) yaml += ", mbpo: {pomdp_termination: " + rule + "}";
    const auto c = experiments::resolve_mujoco_planning_config(YAML::Load(yaml + "}"));
    RunState s(c);
    const int z = s.spec.obs_index_of(1);
    EXPECT_GE(z, 0) << env;
    const auto healthy = torch::tensor(s.env->reset(), torch::kFloat);
    auto fallen = healthy.clone();
    fallen[z] = 0.5;
    const auto t = s.task.terminated(torch::stack({healthy, fallen}));
    return std::vector<bool>{t[0].item<bool>(), t[1].item<bool>()};
  };
  const std::vector<bool> none{false, false}, fallen_only{false, true};
  EXPECT_EQ(terminated_rows("hopper-gauss-wind-no-vel", ""), none);  // the default: never
  EXPECT_EQ(terminated_rows("hopper-gauss-wind-no-vel", "never"), none);
  EXPECT_EQ(terminated_rows("hopper-gauss-wind-no-vel", "observable"), fallen_only);
  EXPECT_EQ(terminated_rows("hopper-gauss-wind", ""), fallen_only);
  EXPECT_EQ(terminated_rows("hopper-gauss-wind", "observable"), fallen_only);
}

}  // namespace
}  // namespace ndrl::loop
