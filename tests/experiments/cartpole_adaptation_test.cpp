#include <gtest/gtest.h>
#include <torch/torch.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "ndrl/agents/sac_cartpole_loop.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/envs/registry.hpp"
#include "ndrl/experiments/cartpole_adaptation.hpp"

namespace ndrl::experiments {

TEST(CartpoleAdaptationConfig, SettingsGiveTheSpecSweepsAndSources) {
  const auto det = resolve_cartpole_adaptation_config(YAML::Load("setting: deterministic"));
  EXPECT_EQ(det.fit.env, "det-cartpole");
  EXPECT_EQ(det.target_env, "det-cartpole-varlen");
  ASSERT_EQ(det.pole_lengths.size(), 12u);  // 1.0, 1.2, ..., 3.2
  EXPECT_DOUBLE_EQ(det.pole_lengths.front(), 1.0);
  EXPECT_DOUBLE_EQ(det.pole_lengths[5], 2.0);
  EXPECT_DOUBLE_EQ(det.pole_lengths.back(), 3.2);
  EXPECT_EQ(det.policies, (std::vector<AdaptPolicy>{AdaptPolicy::source, AdaptPolicy::ode, AdaptPolicy::ens, AdaptPolicy::scratch}));
  EXPECT_EQ(det.fit.model, train::ModelKind::ode);
  EXPECT_EQ(det.remap_wgan.iterations, 8000);
  EXPECT_DOUBLE_EQ(det.remap_wgan.critic_lr, 8e-5);
  EXPECT_EQ(det.remap_fit.max_epochs, 500);
  EXPECT_EQ(det.inverse.env_steps, 10000);
  EXPECT_EQ(det.eval_episodes, 1000);

  const auto stoch = resolve_cartpole_adaptation_config(YAML::Load("setting: stochastic"));
  EXPECT_EQ(stoch.fit.env, "stoch-cartpole-f10s2");
  EXPECT_EQ(stoch.target_env, "stoch-cartpole-varlen");
  ASSERT_EQ(stoch.pole_lengths.size(), 15u);
  EXPECT_DOUBLE_EQ(stoch.pole_lengths.back(), 3.8);
  EXPECT_EQ(stoch.fit.model, train::ModelKind::sde);
  // The code's mismatched source (D3) is one key away.
  EXPECT_EQ(resolve_cartpole_adaptation_config(YAML::Load("{setting: stochastic, env: stoch-cartpole}")).fit.env,
            "stoch-cartpole");
}

// A stochastic run saves its source N-ODE and N-SDE together (model sde); a run that reuses them
// for the N-ODE and ensemble policies only must load them in that layout, not as a lone N-ODE.
TEST(CartpoleAdaptationConfig, ReusedSourcesKeepTheModelKindTheyWereSavedAs) {
  EXPECT_EQ(resolve_cartpole_adaptation_config(YAML::Load("{setting: stochastic, policies: [ode, ens]}")).fit.model,
            train::ModelKind::ode);
  const auto dir = std::filesystem::temp_directory_path() / ("ndrl-adaptation-sources-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "config.yaml") << "experiment: cartpole-adaptation\nsetting: stochastic\nmodel: sde\n";
  }
  const std::string reuse = "{setting: stochastic, policies: [ode, ens], sources_from: '" + dir.string() + "'}";
  EXPECT_EQ(resolve_cartpole_adaptation_config(YAML::Load(reuse)).fit.model, train::ModelKind::sde);
  {
    std::ofstream(dir / "config.yaml") << "experiment: cartpole-adaptation\nsetting: deterministic\nmodel: ode\n";
  }
  EXPECT_EQ(resolve_cartpole_adaptation_config(YAML::Load(reuse)).fit.model, train::ModelKind::ode);
  // A reused run whose config.yaml is not YAML is bad input naming the field and the file.
  {
    std::ofstream(dir / "config.yaml") << "model: [sde\n";
  }
  try {
    resolve_cartpole_adaptation_config(YAML::Load(reuse));
    ADD_FAILURE() << "a malformed config.yaml in sources_from was accepted";
  } catch (const BadInput& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("sources_from: ", 0), 0U) << what;
    EXPECT_NE(what.find((dir / "config.yaml").string()), std::string::npos) << what;
  }
  std::filesystem::remove_all(dir);
  // Given explicitly, sde is allowed without the sde policy.
  EXPECT_EQ(resolve_cartpole_adaptation_config(YAML::Load("{policies: [source, ode], model: sde}")).fit.model, train::ModelKind::sde);
}

TEST(CartpoleAdaptationConfig, BadValuesNameTheField) {
  auto message = [](const char* yaml) {
    try {
      resolve_cartpole_adaptation_config(YAML::Load(yaml));
    } catch (const BadInput& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("setting: windy").find("setting"), std::string::npos);
  EXPECT_NE(message("policies: [source, mpc]").find("policies"), std::string::npos);
  EXPECT_NE(message("pole_lengths: [-1]").find("pole_lengths"), std::string::npos);
  EXPECT_NE(message("target_env: hopper-gauss-wind").find("target_env"), std::string::npos);
  EXPECT_NE(message("{setting: stochastic, model: ode}").find("model"), std::string::npos);
  EXPECT_NE(message("{policies: [ode], model: lode}").find("field 'model' = lode: must be ode, or sde"),
            std::string::npos);
  EXPECT_NE(message("inverse: {batch: 0}").find("inverse.batch"), std::string::npos);
  EXPECT_NE(message("remap: {widht: 3}").find("widht"), std::string::npos);
}

// envs-and-cartpole.md §9.7: the scratch SAC stops after 2,001 target transitions and updates
// before each step once the buffer exceeds the batch of 32: 2001 - 33 = 1,968 updates.
TEST(CartpoleAdaptation, ScratchBudgetGivesTheReferenceUpdateCount) {
  auto env = envs::make_env("det-cartpole-varlen", YAML::Load("pole_length: 2.0"), 0);
  agents::Sac agent(agents::SacDims::from_env(env->spec()), agents::SacConfig::cartpole(), 1);
  agents::SacCartPoleLoopConfig loop;
  loop.n_episodes = std::numeric_limits<int>::max() - 1;
  loop.max_env_steps = 2001;
  loop.monitor_every = 0;
  loop.final_eval_episodes = 0;
  const auto r = agents::train_sac_cartpole(agent, *env, *env, loop);
  EXPECT_EQ(r.env_steps, 2001);
  EXPECT_EQ(r.updates, 1968);
  EXPECT_TRUE(r.budget_reached);
}

}  // namespace ndrl::experiments
