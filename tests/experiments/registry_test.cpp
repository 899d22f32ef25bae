#include "ndrl/experiments/registry.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"

namespace ndrl::experiments {
namespace fs = std::filesystem;

// Every shipped experiment config, resolved, reads back to the same config.yaml text: what lets
// a run directory written by an older build (lacking options added since) resume under this one
// (RunDir::open's reresolve). Some override, an empty env_options map among them, must survive.
TEST(ExperimentConfigs, EveryShippedConfigReadsBackToItself) {
  int n = 0;
  for (const auto& entry : fs::recursive_directory_iterator(data_path("configs"))) {
    if (entry.path().extension() != ".yaml") continue;
    Config config = Config::from_file(entry.path().string());
    if (!config.root()["experiment"]) continue;  // a sweep file
    config.apply_override("seed=3");
    const std::string name = config.root()["experiment"].Scalar();
    std::string text;
    ASSERT_NO_THROW(text = resolved_config_text(config.root())) << entry.path();
    EXPECT_EQ(config_reresolver(name)(text), text) << entry.path();
    ++n;
  }
  EXPECT_GE(n, 8 + 9 * 6);  // configs/cartpole and configs/mujoco
}

TEST(ExperimentConfigs, ReresolveFillsNewDefaultsAndRejectsOtherRuns) {
  Config config = Config::from_string("experiment: cartpole-adaptation\nsetting: stochastic\n");
  const std::string text = resolved_config_text(config.root());
  const auto reresolve = config_reresolver("cartpole-adaptation");
  // An older config.yaml without a key (here inverse.delta_action) means its default.
  std::string older = text;
  const auto at = older.find("  delta_action: false\n");
  ASSERT_NE(at, std::string::npos);
  older.erase(at, std::string("  delta_action: false\n").size());
  EXPECT_EQ(reresolve(older), text);
  // A config.yaml naming a key this build does not know is bad input, not the same run.
  EXPECT_THROW(reresolve(text + "no_such_key: 1\n"), BadInput);
  EXPECT_THROW(resolved_config_text(YAML::Load("experiment: juggling")), BadInput);
}

// One key scheme: mujoco-planning's window and warm-up steps sit under `data.` as in every other
// experiment. The old keys are refused with a message naming the new key; a run directory's
// config.yaml written with the old keys still re-resolves to the same run.
TEST(ExperimentConfigs, RenamedKeysAreRefusedNamingTheNewKeyAndOldRunDirectoriesStillResume) {
  auto message = [](const std::string& yaml) {
    try {
      resolved_config_text(Config::from_string(yaml).root());
    } catch (const BadInput& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  for (const std::string key : {"window", "warmup_train_steps", "warmup_val_steps"}) {
    const auto what = message("experiment: mujoco-planning\n" + key + ": 5\n");
    EXPECT_NE(what.find("'data." + key + "'"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  const std::string text =
      resolved_config_text(Config::from_string("experiment: mujoco-planning\ndata: {window: 7, warmup_val_steps: 50}\n").root());
  const YAML::Node resolved = YAML::Load(text);
  EXPECT_EQ(resolved["data"]["window"].as<int>(), 7);
  EXPECT_EQ(resolved["data"]["warmup_val_steps"].as<int>(), 50);
  EXPECT_EQ(resolved["data"]["warmup_train_steps"].as<int>(), 1500);
  EXPECT_FALSE(resolved["window"]);
  // The same config as an older build stored it: the three keys at the top level.
  YAML::Node older = YAML::Clone(resolved);
  for (const char* key : {"window", "warmup_train_steps", "warmup_val_steps"}) older[key] = older["data"][key];
  older.remove("data");
  EXPECT_EQ(config_reresolver("mujoco-planning")(yaml_text(older)), text);
}

// Every experiment takes `env` as a name or as a map {name, options...}, and the keys that
// choose defaults are read with the typed checks: a wrong type names the field.
TEST(ExperimentConfigs, EveryExperimentTakesAnEnvMapAndTypedHeadKeys) {
  const std::pair<const char*, const char*> cases[] = {
      {"cartpole-transition", "stoch-cartpole"},
      {"cartpole-policy-in-model", "stoch-cartpole"},
      {"cartpole-adaptation", "det-cartpole"},
      {"fit-model", "stoch-cartpole"},
      {"mujoco-planning", "hopper-gauss-wind"},
  };
  for (const auto& [experiment, env] : cases) {
    const std::string as_name = std::string("experiment: ") + experiment + "\nenv: " + env + "\n";
    const std::string as_map = std::string("experiment: ") + experiment + "\nenv: {name: " + env + "}\n";
    EXPECT_EQ(resolved_config_text(Config::from_string(as_map).root()),
              resolved_config_text(Config::from_string(as_name).root()))
        << experiment;
    try {
      resolved_config_text(Config::from_string(std::string("experiment: ") + experiment + "\nenv: [1, 2]\n").root());
      ADD_FAILURE() << experiment << ": no error";
    } catch (const BadInput& e) {
      EXPECT_NE(std::string(e.what()).find("field 'env'"), std::string::npos) << e.what();
    }
  }
  try {
    resolved_config_text(Config::from_string("experiment: cartpole-transition\nenv: {fluid_density: 1}\n").root());
    ADD_FAILURE() << "no error";
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("env.name"), std::string::npos) << e.what();
  }
  const auto with_option = YAML::Load(resolved_config_text(
      Config::from_string("experiment: mujoco-planning\nenv: {name: hopper-gauss-wind, fluid_density: 1}\n").root()));
  EXPECT_EQ(with_option["env_options"]["fluid_density"].as<double>(), 1.0);
  try {
    resolved_config_text(Config::from_string("experiment: mujoco-planning\nmethod: [sac]\n").root());
    ADD_FAILURE() << "no error";
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("field 'method'"), std::string::npos) << e.what();
  }
}

}  // namespace ndrl::experiments
