#include "ndrl/core/config.hpp"

#include <gtest/gtest.h>

namespace ndrl {
namespace {

struct Inner {
  int horizon = 10;
  std::string mode = "faithful";
  template <class V>
  void fields(V& v) {
    v("horizon", horizon);
    v("mode", mode);
  }
};

struct Outer {
  double lr = 1e-3;
  bool flag = false;
  std::uint64_t seed = 0;
  std::vector<double> lengths{1.0, 1.2};
  Inner planning;
  template <class V>
  void fields(V& v) {
    v("lr", lr);
    v("flag", flag);
    v("seed", seed);
    v("lengths", lengths);
    v("planning", planning);
  }
};

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const BadInput& e) {
    return e.what();
  }
  return "<no error>";
}

}  // namespace

TEST(Config, MissingKeysKeepDefaults) {
  Outer o;
  ConfigReader::read(Config::from_string("lr: 0.5").root(), "", o);
  EXPECT_DOUBLE_EQ(o.lr, 0.5);
  EXPECT_EQ(o.planning.horizon, 10);
  EXPECT_EQ(o.lengths, (std::vector<double>{1.0, 1.2}));
}

TEST(Config, OverridesReachNestedKeysAndKeepTypes) {
  Config c = Config::from_string("planning:\n  horizon: 5\n");
  c.apply_overrides({"planning.mode=corrected", "seed=7", "lengths=[2, 3.5]", "flag=true", "planning.horizon=12"});
  Outer o;
  ConfigReader::read(c.root(), "", o);
  EXPECT_EQ(o.planning.mode, "corrected");
  EXPECT_EQ(o.planning.horizon, 12);
  EXPECT_EQ(o.seed, 7u);
  EXPECT_TRUE(o.flag);
  EXPECT_EQ(o.lengths, (std::vector<double>{2.0, 3.5}));
}

TEST(Config, OverrideCreatesMissingSections) {
  Config c;
  c.apply_override("planning.horizon=3");
  Outer o;
  ConfigReader::read(c.root(), "", o);
  EXPECT_EQ(o.planning.horizon, 3);
}

TEST(Config, UnknownKeySuggestsNearestWithFullPath) {
  Config c = Config::from_string("planning:\n  horizn: 5\n");
  Outer o;
  const std::string msg = message_of([&] { ConfigReader::read(c.root(), "", o); });
  EXPECT_NE(msg.find("unknown config key 'planning.horizn'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'planning.horizon'"), std::string::npos) << msg;
}

TEST(Config, WrongTypesAreBadInputNamingTheField) {
  Outer o;
  EXPECT_EQ(message_of([&] { ConfigReader::read(Config::from_string("lr: fast").root(), "", o); }),
            "field 'lr' = fast: must be a number");
  EXPECT_EQ(message_of([&] { ConfigReader::read(Config::from_string("planning: {horizon: 2.5}").root(), "", o); }),
            "field 'planning.horizon' = 2.5: must be an integer in [-2147483648, 2147483647]");
  EXPECT_EQ(message_of([&] { ConfigReader::read(Config::from_string("flag: maybe").root(), "", o); }),
            "field 'flag' = maybe: must be true or false");
  EXPECT_EQ(message_of([&] { ConfigReader::read(Config::from_string("seed: -1").root(), "", o); }),
            "field 'seed' = -1: must be an integer in [0, 18446744073709551615]");
  EXPECT_EQ(message_of([&] { ConfigReader::read(Config::from_string("seed: 18446744073709551616").root(), "", o); }),
            "field 'seed' = 18446744073709551616: must be an integer in [0, 18446744073709551615]");
  EXPECT_EQ(message_of([&] { ConfigReader::read(Config::from_string("planning: {horizon: 3000000000}").root(), "", o); }),
            "field 'planning.horizon' = 3000000000: must be an integer in [-2147483648, 2147483647]");
  EXPECT_EQ(message_of([&] { ConfigReader::read(Config::from_string("lr: .nan").root(), "", o); }),
            "field 'lr' = .nan: must be a finite number");
}

TEST(Config, MalformedInputIsBadInput) {
  Config c;
  EXPECT_NE(message_of([&] { c.apply_override("noequals"); }).find("key=value"), std::string::npos);
  EXPECT_NE(message_of([&] { c.apply_override("a..b=1"); }).find("empty key"), std::string::npos);
  EXPECT_NE(message_of([] { Config::from_string("a: [1, 2"); }).find("not valid YAML"), std::string::npos);
  EXPECT_NE(message_of([] { Config::from_string("- 1\n- 2\n"); }).find("must be a map"), std::string::npos);
}

TEST(Config, WrittenConfigReadsBackToTheSameValues) {
  Outer o;
  o.lr = 0.1 + 0.2;  // not exactly representable in short decimal
  o.seed = 123456789012345ULL;
  o.planning.mode = "corrected";
  o.lengths = {1.0, 1.0 / 3.0};
  const std::string text = yaml_text(ConfigWriter::to_yaml(o));
  Outer back;
  back.lr = 0;
  back.lengths.clear();
  ConfigReader::read(Config::from_string(text).root(), "", back);
  EXPECT_EQ(back.lr, o.lr);
  EXPECT_EQ(back.seed, o.seed);
  EXPECT_EQ(back.planning.mode, "corrected");
  EXPECT_EQ(back.lengths, o.lengths);
  EXPECT_EQ(yaml_text(ConfigWriter::to_yaml(back)), text);
}

TEST(Config, TheWholeUnsignedRangeReads) {
  Outer o;
  ConfigReader::read(Config::from_string("seed: 18446744073709551615").root(), "", o);
  EXPECT_EQ(o.seed, 18446744073709551615ULL);
  EXPECT_EQ(parse_u64("--seed", "10000000000000000000"), 10000000000000000000ULL);
  for (const char* bad : {"", "-0", "+1", "1.0", "0x10", " 1", "1 "})
    EXPECT_NE(message_of([&] { parse_u64("--seed", bad); }).find("must be an integer in [0, 18446744073709551615]"),
              std::string::npos)
        << "'" << bad << "'";
}

TEST(Config, QuotedNumbersAndBooleansAreRefused) {
  Outer o;
  EXPECT_EQ(message_of([&] { ConfigReader::read(Config::from_string("lr: \"0.9\"").root(), "", o); }),
            "field 'lr' = \"0.9\": must be a number, not a quoted string");
  EXPECT_EQ(message_of([&] { ConfigReader::read(Config::from_string("flag: 'true'").root(), "", o); }),
            "field 'flag' = \"true\": must be true or false, not a quoted string");
  EXPECT_NE(message_of([&] { ConfigReader::read(Config::from_string("seed: \"3\"").root(), "", o); }).find("not a quoted string"),
            std::string::npos);
  // A quoted string where a string belongs is fine.
  ConfigReader::read(Config::from_string("planning: {mode: \"corrected\"}").root(), "", o);
  EXPECT_EQ(o.planning.mode, "corrected");
}

TEST(Config, RepeatedKeysAreRefusedAtEveryDepth) {
  EXPECT_EQ(message_of([] { Config::from_string("seed: 5\nseed: 0\n", "a.yaml"); }),
            "'a.yaml' sets 'seed' twice (line 2); keep one");
  EXPECT_EQ(message_of([] { Config::from_string("planning:\n  horizon: 1\n  horizon: 2\n", "b.yaml"); }),
            "'b.yaml' sets 'planning.horizon' twice (line 3); keep one");
  EXPECT_NE(message_of([] { Config::from_string("cells: [{seed: 1, seed: 2}]", "c.yaml"); }).find("'cells[0].seed' twice"),
            std::string::npos);
}

TEST(Config, AnEmptyOverrideIsAnErrorAndTheLaterOfTwoWins) {
  Config c;
  c.apply_override("planning.horizon=2");
  EXPECT_EQ(message_of([&] { c.apply_override("planning.horizon="); }),
            "override 'planning.horizon=' has no value; give one (e.g. planning.horizon=3), or leave the key out for its "
            "default");
  EXPECT_NE(message_of([&] { c.apply_override("planning.horizon=null"); }).find("has a null value"), std::string::npos);
  c.apply_override("planning.horizon=4");
  Outer o;
  ConfigReader::read(c.root(), "", o);
  EXPECT_EQ(o.planning.horizon, 4);
}

TEST(Config, RequireOneOfSuggests) {
  EXPECT_EQ(message_of([] { require_one_of("policy", "randm", {"random", "zero"}); }),
            "field 'policy' = randm: must be one of random, zero (did you mean 'random'?)");
}

}  // namespace ndrl
