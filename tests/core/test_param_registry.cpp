#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>

#include "core/enum_names.hpp"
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

}  // namespace
}  // namespace omtscan
