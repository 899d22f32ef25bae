#include "ndrl/core/error.hpp"

#include <gtest/gtest.h>

namespace ndrl {

TEST(EditDistance, MatchesHandCountedEdits) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // k->s, e->i, +g
  EXPECT_EQ(edit_distance("hopper", "hoper"), 1u);
  EXPECT_EQ(edit_distance("flaw", "lawn"), 2u);
}

TEST(NearestName, SuggestsOnlyPlausibleTypos) {
  const std::vector<std::string> names{"force_mag", "noise_std", "pole_length"};
  EXPECT_EQ(nearest_name("force_mgn", names), "force_mag");
  EXPECT_EQ(nearest_name("pole_lenght", names), "pole_length");
  EXPECT_EQ(nearest_name("zzz", names), "");
}

TEST(BadValue, OneLineMessageNamesFieldValueAndAllowed) {
  try {
    throw_bad_value("env.force_mag", "-3", "must be > 0");
    FAIL();
  } catch (const BadInput& e) {
    EXPECT_EQ(std::string(e.what()), "field 'env.force_mag' = -3: must be > 0");
    EXPECT_EQ(e.code(), ExitCode::bad_input);
  }
}

TEST(UnknownName, SuggestsNearestAndListsKnown) {
  try {
    throw_unknown_name("env", "det-cartpol", {"det-cartpole", "stoch-cartpole"});
    FAIL();
  } catch (const BadInput& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("did you mean 'det-cartpole'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("known: det-cartpole, stoch-cartpole"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos);
  }
}

}  // namespace ndrl
