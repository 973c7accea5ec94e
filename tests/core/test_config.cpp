#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/config.hpp"
#include "core/error.hpp"

namespace omtscan {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

ConfigSchema test_schema() {
  FamilyInfo fam;
  fam.family = "assigner";
  fam.backends.push_back(
      {"lloyd",
       "",
       {ParamSpec::real("delta", 1.0, 0.0, 10.0, ""), ParamSpec::boolean("refine", true, "")}});
  fam.backends.push_back({"greedy", "", {ParamSpec::integer("targets", 1, 1, 5, "")}});
  ConfigSchema s;
  s.add_section(
      "robots", "",
      {ParamSpec::integer("count", 3, 1, 100, ""), ParamSpec::real("speed", 0.3, 0.01, 5, "")});
  s.add_family("assignment", "", fam, "lloyd");
  return s;
}

// Returns the error of loading `text`, failing the test when it loads.
ConfigError load_error(const std::string& text) {
  try {
    load_config_text(text, "test.yaml", test_schema());
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ConfigError for:\n" << text;
  return ConfigError({}, "", "none");
}

TEST(Config, DefaultsFillEverySection) {
  const ResolvedConfig c = load_config_text("", "empty.yaml", test_schema());
  EXPECT_EQ(c.params("robots").get_int("count"), 3);
  EXPECT_EQ(c.section("assignment").backend, "lloyd");
  EXPECT_DOUBLE_EQ(c.params("assignment").get_double("delta"), 1.0);
}

TEST(Config, ReadsTypedValues) {
  const ResolvedConfig c = load_config_text(
      "robots:\n  count: 6\n  speed: 0.5\nassignment:\n  backend: lloyd\n  delta: 2\n  refine: "
      "false\n",
      "a.yaml", test_schema());
  EXPECT_EQ(c.params("robots").get_int("count"), 6);
  EXPECT_DOUBLE_EQ(c.params("robots").get_double("speed"), 0.5);
  EXPECT_DOUBLE_EQ(c.params("assignment").get_double("delta"), 2.0);
  EXPECT_FALSE(c.params("assignment").get_bool("refine"));
}

TEST(ConfigErrors, WrongTypeNamesFileLineColumnAndKey) {
  const ConfigError e = load_error("robots:\n  count: many\n");
  EXPECT_EQ(e.where().file, "test.yaml");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 10);
  EXPECT_EQ(e.key(), "robots.count");
  EXPECT_THAT(e.what(),
              HasSubstr("test.yaml:2:10: 'robots.count': expected an integer, got 'many'"));
}

TEST(ConfigErrors, OutOfRange) {
  const ConfigError e = load_error("# comment\nrobots:\n  speed: 9\n");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.key(), "robots.speed");
  EXPECT_THAT(e.what(), HasSubstr("must be in [0.01, 5], got 9.0"));
}

TEST(ConfigErrors, UnknownKeyListsValidKeys) {
  const ConfigError e = load_error("assignment:\n  backend: greedy\n  delta: 1.0\n");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 3);
  EXPECT_EQ(e.key(), "assignment.delta");
  EXPECT_THAT(e.what(), HasSubstr("unknown key for assigner 'greedy'; valid keys: targets"));
}

TEST(ConfigErrors, UnknownSectionListsSections) {
  const ConfigError e = load_error("robots:\n  count: 2\nrobtos:\n  count: 3\n");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.key(), "robtos");
  EXPECT_THAT(e.what(), HasSubstr("unknown section; valid: robots, assignment"));
}

TEST(ConfigErrors, UnknownBackendListsValidNames) {
  const ConfigError e = load_error("assignment:\n  backend: lloid\n");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 12);
  EXPECT_EQ(e.key(), "assignment.backend");
  EXPECT_THAT(e.what(), HasSubstr("unknown assigner 'lloid'; valid: lloyd, greedy"));
}

TEST(ConfigErrors, SyntaxErrorHasLine) {
  try {
    load_config_text("robots:\n  count: [1, 2\n", "bad.yaml", test_schema());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "bad.yaml");
    EXPECT_GE(e.where().line, 2);
    EXPECT_THAT(e.what(), HasSubstr("YAML syntax error"));
  }
}

// Issue 20: a second document was silently ignored; yaml-cpp's LoadAll never returns on ",\n\0"
// (fuzz_config), so the documents are counted without it.
TEST(ConfigErrors, OneDocumentOnly) {
  try {
    load_config_text("robots:\n  count: 2\n---\nrobots:\n  count: 5\n", "two.yaml", test_schema());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 4);
    EXPECT_THAT(e.what(), HasSubstr("more than one YAML document"));
  }
  EXPECT_THROW(load_config_text(std::string(",\n\0", 3), "nul.yaml", test_schema()), Error);
  EXPECT_EQ(load_config_text("robots:\n  count: 2\n...\n", "end.yaml", test_schema())
                .params("robots")
                .get_int("count"),
            2);
}

TEST(ConfigErrors, NestingDeeperThanAConfigNeedsIsAnError) {
  const std::string deep = "robots: " + std::string(100, '[') + std::string(100, ']') + "\n";
  try {
    load_config_text(deep, "deep.yaml", test_schema());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("nested deeper than"));
  }
}

// Rules between values: checked at load time, reported at the value given last (a --set first).
TEST(ConfigErrors, ConstraintNamesTheValueGivenLast) {
  ConfigSchema s = test_schema();
  s.add_constraint({"robots.count", "robots.speed"}, [](const ResolvedConfig& c) -> std::string {
    return c.params("robots").get_int("count") * c.params("robots").get_double("speed") > 3.0
               ? "count x speed must be <= 3"
               : "";
  });
  try {
    load_config_text("robots:\n  count: 10\n  speed: 0.5\n", "c.yaml", s);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "robots.speed");
    EXPECT_EQ(e.where().line, 3);
    EXPECT_THAT(e.what(), HasSubstr("count x speed must be <= 3"));
  }
  ConfigLoadOptions o;
  o.overrides = {"robots.count=20"};
  try {
    load_config_text("robots:\n  speed: 0.5\n", "c.yaml", s, o);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "robots.count");
    EXPECT_THAT(e.where().file, HasSubstr("<command line: robots.count=20>"));
  }
  // Only defaults: the rule holds for them, and a rule marked runnable_only is skipped.
  s.add_constraint(
      {}, [](const ResolvedConfig&) { return std::string("not runnable"); },
      /*runnable_only=*/true);
  EXPECT_NO_THROW(default_config(s));
  EXPECT_THROW(load_config_text("", "e.yaml", s), ConfigError);
}

TEST(ConfigErrors, SectionMustBeAMapping) {
  const ConfigError e = load_error("robots: 3\n");
  EXPECT_EQ(e.where().line, 1);
  EXPECT_THAT(e.what(), HasSubstr("a section must be a mapping"));
}

// Found by fuzz_config: with a key twice, which value won was up to yaml-cpp, and the canonical
// YAML of the result did not load back to the same config.
TEST(ConfigErrors, DuplicateKeysAreRejectedWithTheirLine) {
  const ConfigError e = load_error("robots:\n  count: 2\n  count: 3\n");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_THAT(e.what(), HasSubstr("robots.count"));
  EXPECT_THAT(e.what(), HasSubstr("appears twice"));
  const ConfigError b = load_error("assignment:\n  backend: greedy\n  backend: \n");
  EXPECT_EQ(b.where().line, 3);
  const ConfigError s = load_error("robots:\n  count: 2\nrobots:\n  speed: 0.2\n");
  EXPECT_EQ(s.where().line, 3);
  EXPECT_THAT(s.what(), HasSubstr("appears twice"));
}

class ConfigFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("omtscan_config_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "methods");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

TEST_F(ConfigFiles, BaseIsInheritedAndOverridden) {
  write("methods/full.yaml",
        "robots:\n  count: 4\n  speed: 0.4\nassignment:\n  backend: lloyd\n  delta: 2.0\n");
  const fs::path child = write("child.yaml", "base: methods/full.yaml\nrobots:\n  count: 8\n");
  const ResolvedConfig c = load_config(child, test_schema());
  EXPECT_EQ(c.params("robots").get_int("count"), 8);
  EXPECT_DOUBLE_EQ(c.params("robots").get_double("speed"), 0.4);
  EXPECT_DOUBLE_EQ(c.params("assignment").get_double("delta"), 2.0);
  ASSERT_EQ(c.sources.size(), 2u);
}

TEST_F(ConfigFiles, ChangingTheBackendDropsTheBasesParameters) {
  write("base.yaml", "assignment:\n  backend: lloyd\n  delta: 2.0\n");
  const fs::path child = write("child.yaml", "base: base.yaml\nassignment:\n  backend: greedy\n");
  const ResolvedConfig c = load_config(child, test_schema());
  EXPECT_EQ(c.section("assignment").backend, "greedy");
  EXPECT_EQ(c.params("assignment").get_int("targets"), 1);
}

TEST_F(ConfigFiles, ErrorsInTheBaseNameTheBaseFile) {
  const fs::path base = write("base.yaml", "robots:\n  count: -1\n");
  const fs::path child = write("child.yaml", "base: base.yaml\n");
  try {
    load_config(child, test_schema());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(fs::path(e.where().file).filename(), "base.yaml");
    EXPECT_EQ(e.where().line, 2);
  }
}

TEST_F(ConfigFiles, MissingAndCircularBases) {
  const fs::path a = write("a.yaml", "base: b.yaml\n");
  write("b.yaml", "base: a.yaml\n");
  EXPECT_THROW(load_config(a, test_schema()), ConfigError);
  const fs::path m = write("m.yaml", "robots:\n  count: 2\nbase: nowhere.yaml\n");
  try {
    load_config(m, test_schema());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_THAT(e.what(), HasSubstr("not found"));
  }
  EXPECT_THROW(load_config(dir_ / "absent.yaml", test_schema()), InputError);
  // A name the file system refuses (ENAMETOOLONG; found by fuzz_config) is "not found" too.
  const fs::path l = write("long.yaml", "base: " + std::string(5000, 'x') + ".yaml\n");
  try {
    load_config(l, test_schema());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.where().line, 1);
    EXPECT_THAT(e.what(), HasSubstr("not found"));
  }
}

TEST_F(ConfigFiles, SearchPathsFindPresets) {
  write("methods/full.yaml", "robots:\n  count: 5\n");
  fs::create_directories(dir_ / "elsewhere");
  const fs::path child = write("elsewhere/c.yaml", "base: methods/full.yaml\n");
  ConfigLoadOptions opts;
  opts.search_paths = {dir_};
  EXPECT_EQ(load_config(child, test_schema(), opts).params("robots").get_int("count"), 5);
}

TEST(ConfigOverrides, CommandLineSetWins) {
  ConfigLoadOptions opts;
  opts.overrides = {"robots.count=9", "assignment.backend=greedy", "assignment.targets=2"};
  const ResolvedConfig c = load_config_text("robots:\n  count: 2\n", "a.yaml", test_schema(), opts);
  EXPECT_EQ(c.params("robots").get_int("count"), 9);
  EXPECT_EQ(c.section("assignment").backend, "greedy");
  EXPECT_EQ(c.params("assignment").get_int("targets"), 2);
  opts.overrides = {"robots=9"};
  EXPECT_THROW(load_config_text("", "a.yaml", test_schema(), opts), ConfigError);
}

TEST(ConfigHash, IndependentOfKeyOrder) {
  const auto a = load_config_text("robots:\n  count: 4\n  speed: 0.5\nassignment:\n  delta: 3\n",
                                  "a", test_schema());
  const auto b = load_config_text("assignment:\n  delta: 3.0\nrobots:\n  speed: 0.50\n  count: 4\n",
                                  "b", test_schema());
  EXPECT_EQ(a.to_yaml(), b.to_yaml());
  EXPECT_EQ(a.hash(), b.hash());
  EXPECT_EQ(a.hash().size(), 16u);
}

TEST(ConfigHash, ChangesWithAnyValue) {
  const auto a = load_config_text("robots:\n  count: 4\n", "a", test_schema());
  const auto b = load_config_text("robots:\n  count: 5\n", "b", test_schema());
  const auto c =
      load_config_text("robots:\n  count: 4\nassignment:\n  refine: false\n", "c", test_schema());
  EXPECT_NE(a.hash(), b.hash());
  EXPECT_NE(a.hash(), c.hash());
  // Writing a default explicitly does not change the resolved config.
  const auto d = load_config_text("robots:\n  count: 4\n  speed: 0.3\n", "d", test_schema());
  EXPECT_EQ(a.hash(), d.hash());
}

TEST(ConfigYaml, RoundTripsThroughText) {
  const auto a = load_config_text(
      "robots:\n  count: 4\n  speed: 0.1\nassignment:\n  backend: greedy\n", "a", test_schema());
  const auto b = load_config_text(a.to_yaml(), "round", test_schema());
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.hash(), b.hash());
  // Found by fuzz_config: an empty back-end (the family switched off) must survive the trip too.
  for (const char* text : {"assignment:\n  backend: \n", "assignment:\n  backend: null\n",
                           "assignment:\n  backend: ~\n"}) {
    const auto off = load_config_text(text, "off", test_schema());
    const auto again = load_config_text(off.to_yaml(), "round", test_schema());
    EXPECT_EQ(off, again) << text << "\n---\n" << off.to_yaml() << "---\n" << again.to_yaml();
  }
}

}  // namespace
}  // namespace omtscan

namespace omtscan {
namespace {

// Found by fuzz_config: complex keys ("? [x, y]") used to escape as a yaml-cpp exception.
TEST(ConfigErrors, ComplexKeyIsAConfigError) {
  const ConfigError e = load_error("robots:\n  ? [x, y]\n  : 1\n");
  EXPECT_THAT(e.what(), HasSubstr("a key must be a name"));
  EXPECT_EQ(e.where().line, 2);
}

}  // namespace
}  // namespace omtscan

namespace omtscan {
namespace {

// Found by fuzz_config: invalid UTF-8 did not survive the canonical YAML round trip.
TEST(ConfigErrors, InvalidUtf8TextIsRejected) {
  ConfigSchema s;
  s.add_section("robots", "", {ParamSpec::text("name", "a", {}, "")});
  try {
    load_config_text("robots:\n  name: \"x\xda\xda\"\n", "u.yaml", s);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("not valid UTF-8"));
    EXPECT_EQ(e.where().line, 2);
  }
  EXPECT_EQ(load_config_text("robots:\n  name: \"caf\xc3\xa9\"\n", "u.yaml", s)
                .params("robots")
                .get_string("name"),
            "caf\xc3\xa9");
}

}  // namespace
}  // namespace omtscan
