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

}  // namespace ndrl::experiments
