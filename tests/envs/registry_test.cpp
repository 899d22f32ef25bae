#include "ndrl/envs/registry.hpp"

#include <gtest/gtest.h>

#include "ndrl/core/error.hpp"

namespace ndrl::envs {

TEST(Registry, ListsEveryVariantOfThePaper) {
  const auto names = env_names();
  for (const char* expected :
       {"det-cartpole", "stoch-cartpole", "stoch-cartpole-f10s2", "det-cartpole-varlen", "stoch-cartpole-varlen",
        "swimmer-stiff", "swimmer-stiff-no-pos", "swimmer-stiff-no-vel", "hopper-gauss-wind",
        "hopper-gauss-wind-no-pos", "hopper-gauss-wind-no-vel", "walker2d-gauss-wind", "walker2d-gauss-wind-no-pos",
        "walker2d-gauss-wind-no-vel"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  for (const auto& name : names) {
    const auto env = make_env(name, 0);
    EXPECT_EQ(env->spec().name, name);
    EXPECT_EQ(static_cast<int>(env->reset().size()), env->spec().obs_dim) << name;
  }
}

TEST(Registry, UnknownNameSuggestsTheNearest) {
  try {
    make_env("hopper-gauss-wnd", 0);
    FAIL();
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'hopper-gauss-wind'"), std::string::npos) << e.what();
  }
}

TEST(Registry, UnknownOptionKeyIsBadInputWithTheFullPath) {
  try {
    make_env("det-cartpole", YAML::Load("pole_lenght: 2"), 0);
    FAIL();
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'env_options.pole_length'"), std::string::npos) << e.what();
  }
}

}  // namespace ndrl::envs
