#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>

#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/stats.hpp"
#include "ndrl/experiments/mujoco_planning.hpp"
#include "ndrl/loop/phases.hpp"

namespace ndrl::experiments {

// Every shipped config (9 env settings x methods) resolves and validates, with the spec's
// per-env defaults.
TEST(MujocoPlanningConfig, EveryShippedConfigValidates) {
  const auto root = data_path("configs/mujoco");
  int n = 0;
  for (const auto& dir : std::filesystem::directory_iterator(root))
    for (const auto& file : std::filesystem::directory_iterator(dir.path())) {
      const Config config = Config::from_file(file.path().string());
      MujocoPlanningConfig c;
      ASSERT_NO_THROW(c = resolve_mujoco_planning_config(config.root())) << file.path();
      EXPECT_EQ(enum_name(c.method), file.path().stem().string()) << file.path();
      const bool swimmer = c.fit.env.rfind("swimmer", 0) == 0;
      EXPECT_EQ(c.planning.population, swimmer ? 1000 : 1700) << file.path();
      EXPECT_DOUBLE_EQ(c.sac.alpha, swimmer || c.method == loop::Method::mbpo ? 0.2 : 0.25) << file.path();
      EXPECT_EQ(c.planning.horizon, 10);
      EXPECT_EQ(c.epochs, 100);
      EXPECT_EQ(c.epoch_length, 5000);
      EXPECT_EQ(c.fit.data.warmup_train_steps, 1500);
      EXPECT_EQ(c.fit.data.window, 10);
      ++n;
    }
  EXPECT_EQ(n, 9 * 6);
}

TEST(MujocoPlanningConfig, EnvMapTakesOptionsAndBadValuesNameTheField) {
  const auto c = resolve_mujoco_planning_config(YAML::Load("{method: sde, env: {name: hopper-gauss-wind, fluid_density: 1}}"));
  EXPECT_EQ(c.fit.env, "hopper-gauss-wind");
  EXPECT_EQ(c.fit.env_options["fluid_density"].as<double>(), 1.0);
  auto message = [](const char* yaml) {
    try {
      resolve_mujoco_planning_config(YAML::Load(yaml));
    } catch (const BadInput& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("method: mpc").find("method"), std::string::npos);
  EXPECT_NE(message("env: det-cartpole").find("env"), std::string::npos);
  EXPECT_NE(message("epochs: 0").find("epochs"), std::string::npos);
  EXPECT_NE(message("planning: {population: 0}").find("planning.population"), std::string::npos);
  EXPECT_NE(message("env: {name: hopper-gauss-wind, fluid_densty: 1}").find("fluid_densty"), std::string::npos);
}

// For one dimension the energy distance equals the independent O(n log n) 1-D implementation;
// for two Gaussians shifted by d in D dims it grows with d and is 0 for identical samples.
TEST(EnergyDistance, MatchesTheOneDimensionalFormAndSeparatesShiftedSamples) {
  auto gen = torch::make_generator<at::CPUGeneratorImpl>(3);
  const auto x = torch::randn({300, 1}, gen), y = torch::randn({250, 1}, gen) * 1.5 + 0.4;
  std::vector<double> xv(x.data_ptr<float>(), x.data_ptr<float>() + 300), yv(y.data_ptr<float>(), y.data_ptr<float>() + 250);
  EXPECT_NEAR(loop::energy_distance(x, y), stats::energy_distance(xv, yv), 1e-6);
  EXPECT_DOUBLE_EQ(loop::energy_distance(x, x), 0.0);
  const auto a = torch::randn({200, 5}, gen), b = torch::randn({200, 5}, gen);
  EXPECT_LT(loop::energy_distance(a, b), loop::energy_distance(a, b + 1.0));
  EXPECT_LT(loop::energy_distance(a, b + 1.0), loop::energy_distance(a, b + 3.0));
}

}  // namespace ndrl::experiments
