#include "core/config.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/rng.h"

namespace lagea {
namespace {

struct InnerConfig {
  double lr = 1e-4;
  int64_t batch = 256;
  template <class V>
  void visit(V& v) {
    v("lr", lr, "step size", above(0));
    v("batch", batch, "rows per update", at_least(1));
  }
};

struct OuterConfig {
  std::string method = "sac";
  std::string model = "m";
  bool verbose = false;
  float tau = 0.01f;
  int seed = 0;
  InnerConfig inner;
  template <class V>
  void visit(V& v) {
    v.choice("method", method, {"sac", "lagea"}, "which learner");
    v("model", model, "free text");
    v("verbose", verbose, "print more");
    v("tau", tau, "Polyak rate", within(0, 1));
    v("seed", seed, "run seed", at_least(0));
    v.section("inner", inner);
  }
};

TEST(ConfigTest, OverridesParseEachType) {
  OuterConfig c;
  apply_overrides(
      c, {"method=lagea", "verbose=true", "tau=0.5", "seed=7", "inner.lr=3e-4", "inner.batch=64"});
  EXPECT_EQ(c.method, "lagea");
  EXPECT_TRUE(c.verbose);
  EXPECT_FLOAT_EQ(c.tau, 0.5f);
  EXPECT_EQ(c.seed, 7);
  EXPECT_DOUBLE_EQ(c.inner.lr, 3e-4);
  EXPECT_EQ(c.inner.batch, 64);
}

TEST(ConfigTest, BadKeysAndValuesAreRefusedWithTheirNames) {
  OuterConfig c;
  auto expect_error = [&](const std::string& a, const std::string& fragment) {
    try {
      apply_overrides(c, {a});
      FAIL() << a;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_error("inner.lrr=1", "unknown config key 'inner.lrr'");
  expect_error("inner.lrr=1", "(did you mean 'inner.lr'?)");
  expect_error("seed=seven", "'seven' is not an integer");
  expect_error("seed=1.5", "'1.5' is not an integer");
  expect_error("tau=nan", "'nan' is not a finite number");
  expect_error("verbose=maybe", "not a boolean");
  expect_error("method=ppo", "'ppo' is not one of sac|lagea");
  expect_error("seed", "not of the form key=value");
}

// A list with one bad assignment changes nothing, also the good ones before it.
TEST(ConfigTest, OverridesApplyAllOrNothing) {
  OuterConfig c;
  EXPECT_THROW(apply_overrides(c, {"seed=7", "inner.batch=32", "tau=nan"}), Error);
  EXPECT_EQ(c.seed, 0);
  EXPECT_EQ(c.inner.batch, 256);
  apply_overrides(c, {"seed=7", "inner.batch=32"});
  EXPECT_EQ(c.seed, 7);
  EXPECT_EQ(c.inner.batch, 32);
}

struct RenamedConfig {
  int lag = 1;
  template <class V>
  void visit(V& v) {
    v("lag", lag, "episodes of delay");
    v.renamed("old.lag", "lag");
  }
};

// A moved key names its new home, from --set and from a TOML file alike, and is not written out.
TEST(ConfigTest, RenamedKeysPointToTheirNewName) {
  RenamedConfig c;
  auto fields = config_fields(c);
  try {
    apply_toml_text(fields, "[old]\nlag = 2\n", "run.toml");
    FAIL() << "a renamed key was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'old.lag' is now 'lag'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(apply_overrides(c, {"old.lag=2"}), Error);
  EXPECT_EQ(c.lag, 1);
  EXPECT_EQ(to_toml(fields).find("old"), std::string::npos);
  EXPECT_EQ(describe(fields).find("old"), std::string::npos);
}

struct RegistryConfig {
  std::string name = "a";
  template <class V>
  void visit(V& v) {
    v.choice("name", name, std::vector<std::string>{"a", "b-1"}, "a registered name");
  }
};

TEST(ConfigTest, ChoicesCanComeFromARegistry) {
  RegistryConfig c;
  apply_overrides(c, {"name=b-1"});
  EXPECT_EQ(c.name, "b-1");
  EXPECT_THROW(apply_overrides(c, {"name=c"}), Error);
  EXPECT_EQ(config_fields(c)[0].choices, (std::vector<std::string>{"a", "b-1"}));
}

TEST(ConfigTest, TomlRoundTripThroughTheSameFields) {
  OuterConfig c;
  apply_overrides(c, {"method=lagea", "inner.batch=32", "tau=0.25"});
  auto fields = config_fields(c);
  std::string text = to_toml(fields);
  OuterConfig d;
  auto dfields = config_fields(d);
  apply_toml_text(dfields, text, "effective.toml");
  EXPECT_EQ(d.method, "lagea");
  EXPECT_EQ(d.inner.batch, 32);
  EXPECT_FLOAT_EQ(d.tau, 0.25f);
  EXPECT_NE(text.find("[inner]"), std::string::npos);
  EXPECT_NE(text.find("# rows per update"), std::string::npos);
}

TEST(ConfigTest, ValuesOutsideAKeysRangeAreRefusedWhereverTheyAreSet) {
  OuterConfig c;
  auto error = [&](const std::string& a) {
    try {
      apply_overrides(c, {a});
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("inner.lr=-0.1"), "config key 'inner.lr': -0.1 must be > 0");
  EXPECT_EQ(error("inner.lr=0"), "config key 'inner.lr': 0 must be > 0");
  EXPECT_EQ(error("inner.batch=0"), "config key 'inner.batch': 0 must be >= 1");
  EXPECT_EQ(error("tau=1.5"), "config key 'tau': 1.5 must be in [0, 1]");
  EXPECT_NE(error("seed=99999999999999999999").find("out of range"), std::string::npos);
  EXPECT_EQ(error("tau=1"), "");
  EXPECT_EQ(error("seed=2147483647"), "");
  EXPECT_EQ(c.seed, 2147483647);
  EXPECT_EQ(c.tau, 1.0f);
  auto fields = config_fields(c);
  EXPECT_THROW(apply_toml_text(fields, "[inner]\nbatch = -3\n", "bad.toml"), Error);
  c.inner.lr = -1;  // set in code: check_ranges catches it
  auto coded = config_fields(c);
  EXPECT_THROW(check_ranges(coded), Error);
  EXPECT_NE(describe(coded).find("inner.batch = 256 (>= 1)"), std::string::npos);
}

// config.toml is read back on --resume and by `lagea eval`: every string must survive it.
TEST(ConfigTest, HostileStringsRoundTripThroughToml) {
  for (std::string hostile :
       {std::string("my\"model"), std::string("back\\slash\\"), std::string("  spaced  "),
        std::string("\"quoted\""), std::string("new\nline\ttab"), std::string("a'b''c"),
        std::string("# not a comment"), std::string("")}) {
    OuterConfig c;
    c.model = hostile;
    auto fields = config_fields(c);
    std::string text = to_toml(fields);
    OuterConfig back;
    auto back_fields = config_fields(back);
    apply_toml_text(back_fields, text, "config.toml");
    EXPECT_EQ(back.model, hostile) << text;
  }
}

TEST(ConfigTest, ADirectoryIsNoConfigFile) {
  OuterConfig c;
  auto fields = config_fields(c);
  try {
    apply_toml_file(fields, testing::TempDir());
    FAIL() << "a directory was read as an empty config";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}

TEST(ConfigTest, TomlErrorsNameTheFileAndKey) {
  OuterConfig c;
  auto fields = config_fields(c);
  EXPECT_THROW(apply_toml_text(fields, "seed = = 3", "bad.toml"), Error);
  try {
    apply_toml_text(fields, "[inner]\nnope = 1\n", "bad.toml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.toml: unknown config key 'inner.nope'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(apply_toml_file(fields, "/nonexistent.toml"), Error);
}

TEST(RngTest, SameSeedSameStreamAndStateRoundTrips) {
  Rng a(42), b(42);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(a.next_u64(), b.next_u64());
  std::string state = a.save();
  double next = a.uniform();
  Rng c;
  c.restore(state);
  EXPECT_EQ(c.uniform(), next);
  EXPECT_THROW(c.restore("garbage"), Error);
}

TEST(RngTest, DerivedStreamsDiffer) {
  Rng s0 = Rng::derive(1, 0), s1 = Rng::derive(1, 1), t0 = Rng::derive(2, 0);
  EXPECT_NE(s0.next_u64(), s1.next_u64());
  EXPECT_NE(Rng::derive(1, 0).next_u64(), t0.next_u64());
  EXPECT_EQ(Rng::derive(1, 0).next_u64(), Rng::derive(1, 0).next_u64());
}

}  // namespace
}  // namespace lagea
