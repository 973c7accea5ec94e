#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/config.hpp"
#include "core/enum_names.hpp"
#include "core/error.hpp"
#include "core/registry.hpp"

namespace omtscan {
namespace {

using ::testing::HasSubstr;

struct Widget {
  virtual ~Widget() = default;
  virtual double value() const = 0;
};

struct Scaled : Widget {
  explicit Scaled(const ParamSet& p) : gain(p.get_double("gain")), steps(p.get_int("steps")) {}
  double value() const override { return gain * static_cast<double>(steps); }
  double gain;
  std::int64_t steps;
};

struct Constant : Widget {
  double value() const override { return 1.0; }
};

Registry<Widget> make_registry() {
  Registry<Widget> r("widget");
  r.add({"scaled",
         "gain times steps",
         {ParamSpec::real("gain", 2.0, 0.0, 10.0, "multiplier"),
          ParamSpec::integer("steps", 3, 1, 100, "how many"),
          ParamSpec::text("mode", "fast", {"fast", "exact"}, "how")}},
        [](const ParamSet& p) { return std::make_unique<Scaled>(p); });
  r.add({"constant", "always one", {}},
        [](const ParamSet&) { return std::make_unique<Constant>(); });
  return r;
}

// robots.speeds (issue 20): each element range-checked, printed canonically, read from YAML.
TEST(ParamSpec, RealListChecksEachElementAndRoundTrips) {
  const ParamSpec s = ParamSpec::real_list("speeds", {}, 0.001, 10.0, "");
  EXPECT_EQ(s.check(std::vector<double>{0.3, 0.5}), "");
  EXPECT_THAT(s.check(std::vector<double>{0.3, 20.0}),
              HasSubstr("each must be in [0.001, 10], got 20.0"));
  EXPECT_EQ(s.check(std::string("fast")), "expected a list of numbers");
  EXPECT_EQ(format_value(std::vector<double>{0.3, 1.0}), "[0.3, 1.0]");
  ConfigSchema schema;
  schema.add_section("robots", "", {s});
  const ResolvedConfig c = load_config_text("robots:\n  speeds: [0.25, 1]\n", "a.yaml", schema);
  EXPECT_EQ(c.params("robots").get_reals("speeds"), (std::vector<double>{0.25, 1.0}));
  EXPECT_EQ(load_config_text(c.to_yaml(), "b.yaml", schema), c);
  EXPECT_THAT(c.to_yaml(), HasSubstr("speeds: [0.25, 1.0]"));
  EXPECT_THROW(load_config_text("robots:\n  speeds: [0.3, x]\n", "c.yaml", schema), ConfigError);
}

TEST(Registry, CreatesWithDefaults) {
  const auto r = make_registry();
  EXPECT_EQ(r.names(), (std::vector<std::string>{"scaled", "constant"}));
  EXPECT_DOUBLE_EQ(r.create("scaled")->value(), 6.0);
  EXPECT_DOUBLE_EQ(r.create("constant")->value(), 1.0);
}

TEST(Registry, PassesParametersAndAcceptsIntForDouble) {
  const auto r = make_registry();
  EXPECT_DOUBLE_EQ(
      r.create("scaled", {{"gain", std::int64_t{4}}, {"steps", std::int64_t{5}}})->value(), 20.0);
}

TEST(Registry, UnknownNameListsValidOnes) {
  const auto r = make_registry();
  try {
    r.create("scaler");
    FAIL() << "expected UnknownNameError";
  } catch (const UnknownNameError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown widget 'scaler'"));
    EXPECT_THAT(e.what(), HasSubstr("valid: scaled, constant"));
  }
}

TEST(Registry, RejectsDuplicateNames) {
  auto r = make_registry();
  EXPECT_THROW(r.add({"constant", "again", {}},
                     [](const ParamSet&) { return std::make_unique<Constant>(); }),
               InvalidArgument);
}

TEST(Registry, RejectsDefaultsOutsideTheirRange) {
  Registry<Widget> r("widget");
  EXPECT_THROW(r.add({"bad", "", {ParamSpec::real("gain", 20.0, 0.0, 10.0, "")}},
                     [](const ParamSet&) { return std::make_unique<Constant>(); }),
               InvalidArgument);
  EXPECT_THROW(
      r.add({"dup", "", {ParamSpec::real("a", 1, {}, {}, ""), ParamSpec::real("a", 1, {}, {}, "")}},
            [](const ParamSet&) { return std::make_unique<Constant>(); }),
      InvalidArgument);
}

TEST(Registry, EnforcesRangesTypesAndChoices) {
  const auto r = make_registry();
  try {
    r.create("scaled", {{"gain", 11.0}});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "gain");
    EXPECT_THAT(e.what(), HasSubstr("must be in [0, 10], got 11.0"));
  }
  EXPECT_THROW(r.create("scaled", {{"steps", 2.5}}), ConfigError);
  EXPECT_THROW(r.create("scaled", {{"steps", std::int64_t{0}}}), ConfigError);
  try {
    r.create("scaled", {{"mode", std::string("slow")}});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("valid: fast, exact"));
  }
  try {
    r.create("constant", {{"gain", 1.0}});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown parameter of 'constant'"));
  }
}

TEST(ParamSpec, SummaryNamesTypeRangeAndDefault) {
  EXPECT_EQ(ParamSpec::real("x", 1.0, 0.0, {}, "").summary(), "double in [0, inf], default 1.0");
  EXPECT_EQ(ParamSpec::text("m", "a", {"a", "b"}, "").summary(), "string of {a, b}, default a");
}

enum class Color { kRed, kGreen };

TEST(EnumNames, ParsesAndRejectsWithValidList) {
  const EnumNames<Color> names("color", {{Color::kRed, "red"}, {Color::kGreen, "green"}});
  EXPECT_EQ(names.parse("green"), Color::kGreen);
  EXPECT_EQ(names.name(Color::kRed), "red");
  try {
    names.parse("blue");
    FAIL();
  } catch (const UnknownNameError& e) {
    EXPECT_STREQ(e.what(), "unknown color 'blue'; valid: red, green");
  }
}

// A family that takes fallback chains: each gadget remembers which fallbacks were attached.
struct Gadget {
  explicit Gadget(std::string n) : name(std::move(n)) {}
  void set_fallbacks(std::vector<std::unique_ptr<Gadget>> chain) { fallbacks = std::move(chain); }
  std::string name;
  double gain = 0.0;
  std::vector<std::unique_ptr<Gadget>> fallbacks;
};

Registry<Gadget> make_gadgets() {
  Registry<Gadget> r("gadget");
  auto factory = [](std::string name) {
    return [name](const ParamSet& p) {
      auto g = std::make_unique<Gadget>(name);
      if (p.has("gain")) g->gain = p.get_double("gain");
      return g;
    };
  };
  r.add({"always", "chain always on request", {ParamSpec::real("gain", 1.0, 0.0, 10.0, "")}},
        factory("always"), FallbackChain{{"simple", "last"}, {}});
  r.add({"switched",
         "chain switched by a parameter",
         {ParamSpec::boolean("fallback", true, "fall back"),
          ParamSpec::real("gain", 1.0, 0.0, 10.0, "")}},
        factory("switched"), FallbackChain{{"simple"}, "fallback"});
  r.add({"simple", "", {ParamSpec::real("gain", 5.0, 0.0, 10.0, "")}}, factory("simple"));
  r.add({"last", "", {}}, factory("last"));
  r.add({"dangling", "", {}}, factory("dangling"), FallbackChain{{"nowhere"}, {}});
  return r;
}

TEST(RegistryFallbacks, CreateAttachesOnlySwitchedChainsCreateWithFallbacksAll) {
  const auto r = make_gadgets();
  EXPECT_TRUE(r.create("always")->fallbacks.empty());
  const auto always = r.create_with_fallbacks("always", ParamSet{{"gain", 9.0}});
  ASSERT_EQ(always->fallbacks.size(), 2u);
  EXPECT_EQ(always->gain, 9.0);
  EXPECT_EQ(always->fallbacks[0]->name, "simple");
  EXPECT_EQ(always->fallbacks[0]->gain, 5.0) << "fallbacks take their default parameters";
  EXPECT_TRUE(always->fallbacks[0]->fallbacks.empty());
  EXPECT_EQ(always->fallbacks[1]->name, "last");
  for (bool request : {false, true}) {
    auto make = [&](const ParamSet& p) {
      return request ? r.create_with_fallbacks("switched", p) : r.create("switched", p);
    };
    EXPECT_EQ(make({})->fallbacks.size(), 1u);
    EXPECT_TRUE(make(ParamSet{{"fallback", false}})->fallbacks.empty());
  }
  EXPECT_EQ(r.fallbacks("always").backends, (std::vector<std::string>{"simple", "last"}));
  EXPECT_EQ(r.fallbacks("switched").switch_param, "fallback");
  EXPECT_THROW((void)r.create_with_fallbacks("dangling"), UnknownNameError);
}

TEST(RegistryFallbacks, RejectsInconsistentDeclarations) {
  Registry<Gadget> r("gadget");
  auto make = [](const ParamSet&) { return std::make_unique<Gadget>("x"); };
  EXPECT_THROW(r.add({"self", "", {}}, make, FallbackChain{{"self"}, {}}), InvalidArgument);
  EXPECT_THROW(r.add({"noswitch", "", {}}, make, FallbackChain{{"x"}, "fallback"}),
               InvalidArgument);
  EXPECT_THROW(r.add({"textswitch", "", {ParamSpec::text("fallback", "yes", {}, "")}}, make,
                     FallbackChain{{"x"}, "fallback"}),
               InvalidArgument);
  // A family without set_fallbacks cannot declare a chain.
  Registry<Widget> w("widget");
  EXPECT_THROW(w.add(
                   {"c", "", {}}, [](const ParamSet&) { return std::make_unique<Constant>(); },
                   FallbackChain{{"d"}, {}}),
               InvalidArgument);
}

}  // namespace
}  // namespace omtscan
