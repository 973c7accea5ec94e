// Scene specs of sweep files: shared:/${OMTSCAN_SHARED_DATA} resolution, benchmark:NAME expansion,
// and the shipped sweeps and benchmark sets (experiments/configs, experiments/benchmarks).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <tuple>

#include "core/error.hpp"
#include "experiments/sweep.hpp"
#include "run/run_spec.hpp"
#include "scanner/loop/run_config.hpp"

namespace omtscan {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const fs::path kSource = OMTSCAN_SOURCE_DIR;

class SweepScenesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("omtscan_sweep_scenes_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "benchmarks");
    fs::create_directories(dir_ / "configs");
    write("benchmarks/benchmark-small.yaml",
          "name: small\nscenes:\n  - apartment:7:40\n  - builtin:narrow_cross\n  - "
          "shared:worlds/w.world\n");
    write("benchmarks/tiny.yaml", "scenes: [builtin:empty_square]\n");
    opts_.shared_data = "/data/shared";
    opts_.benchmark_dirs = {dir_ / "benchmarks"};
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& rel, const std::string& text) { std::ofstream(dir_ / rel) << text; }

  SweepConfig sweep(const std::string& scenes, const std::string& file = "s.yaml") {
    return load_sweep_text("name: s\nprofiles:\n  quick:\n    methods: [full]\n    scenes: " +
                               scenes + "\n    robots: [2]\n    seeds: [1]\n",
                           file, opts_);
  }

  fs::path dir_;
  SweepLoadOptions opts_;
};

TEST_F(SweepScenesTest, SharedPrefixAndVariableResolveToSharedData) {
  EXPECT_EQ(resolve_scene_spec("shared:worlds/a/b.world", "/d/x"), "/d/x/worlds/a/b.world");
  EXPECT_EQ(resolve_scene_spec("shared:/worlds/b.world", "/d/x"), "/d/x/worlds/b.world");
  EXPECT_EQ(resolve_scene_spec("${OMTSCAN_SHARED_DATA}/worlds/b.world", "/d/x/"),
            "/d/x/worlds/b.world");
  EXPECT_EQ(resolve_scene_spec("shared:worlds/b.world", "/proj/../shared/data"),
            "/shared/data/worlds/b.world");
  // A relative shared folder is made absolute, so the run works from any directory.
  const std::string rel = resolve_scene_spec("shared:w.world", "rel/data");
  EXPECT_TRUE(fs::path(rel).is_absolute()) << rel;
  EXPECT_THAT(rel, ::testing::EndsWith("rel/data/w.world"));
  // Everything else is left alone.
  for (const std::string s :
       {"builtin:narrow_cross", "apartment:3:120", "meshes/room.obj", "../x/shared:y"}) {
    EXPECT_EQ(resolve_scene_spec(s, "/d"), s);
  }
}

TEST_F(SweepScenesTest, SweepScenesAreResolvedWhenLoaded) {
  const SweepConfig s = sweep(
      "[shared:worlds/h.world, '${OMTSCAN_SHARED_DATA}/worlds/g.world', builtin:empty_square]");
  EXPECT_THAT(s.profiles.at("quick").scenes,
              ElementsAre("/data/shared/worlds/h.world", "/data/shared/worlds/g.world",
                          "builtin:empty_square"));
  const auto runs = expand_sweep(s, "quick");
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].scene, "/data/shared/worlds/h.world");
  EXPECT_THAT(runs[0].scan_args("out"), ::testing::Contains("/data/shared/worlds/h.world"));
}

TEST_F(SweepScenesTest, DefaultSharedDataIsTheEnvironmentThenTheBuildsFolder) {
  const char* old = std::getenv("OMTSCAN_SHARED_DATA");
  const std::string saved = old ? old : "";
  ::setenv("OMTSCAN_SHARED_DATA", (dir_ / "data").c_str(), 1);
  EXPECT_EQ(default_shared_data(), dir_ / "data");
  EXPECT_EQ(load_sweep_text("profiles:\n  q:\n    methods: [full]\n    scenes: [shared:w.world]\n"
                            "    robots: [1]\n    seeds: [0]\n",
                            "x.yaml")
                .profiles.at("q")
                .scenes.front(),
            (dir_ / "data" / "w.world").string());
  ::unsetenv("OMTSCAN_SHARED_DATA");
  EXPECT_EQ(fs::path(default_shared_data()).lexically_normal(),
            fs::path(OMTSCAN_SHARED_DATA_DEFAULT).lexically_normal());
  if (old) ::setenv("OMTSCAN_SHARED_DATA", saved.c_str(), 1);
}

TEST_F(SweepScenesTest, BenchmarkExpandsInPlaceWithoutDuplicates) {
  const SweepConfig s =
      sweep("[builtin:narrow_cross, benchmark:small, benchmark:tiny, builtin:empty_square]");
  EXPECT_THAT(s.profiles.at("quick").scenes,
              ElementsAre("builtin:narrow_cross", "apartment:7:40", "/data/shared/worlds/w.world",
                          "builtin:empty_square"));
  EXPECT_EQ(expand_sweep(s, "quick").size(), 4u);
  // Both spellings of a set's name find the same file.
  EXPECT_EQ(find_benchmark("small", opts_.benchmark_dirs),
            dir_ / "benchmarks" / "benchmark-small.yaml");
  EXPECT_EQ(find_benchmark("benchmark-small", opts_.benchmark_dirs),
            dir_ / "benchmarks" / "benchmark-small.yaml");
  EXPECT_THAT(benchmark_names(opts_.benchmark_dirs), ElementsAre("small", "tiny"));
}

TEST_F(SweepScenesTest, UnknownBenchmarkNamesTheLineAndTheValidSets) {
  try {
    sweep("[benchmark:nope]");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("s.yaml:5"));
    EXPECT_THAT(e.what(), HasSubstr("unknown benchmark 'nope'"));
    EXPECT_THAT(e.what(), HasSubstr("valid: small, tiny"));
  }
}

TEST_F(SweepScenesTest, BenchmarkFileIsRelativeToTheSweepFile) {
  write("configs/b.yaml", "scenes: [apartment:9:50]\n");
  const SweepConfig s = sweep("[benchmark:b.yaml]", (dir_ / "configs" / "s.yaml").string());
  EXPECT_THAT(s.profiles.at("quick").scenes, ElementsAre("apartment:9:50"));
  EXPECT_THROW(sweep("[benchmark:missing.yaml]", (dir_ / "configs" / "s.yaml").string()),
               ConfigError);
}

TEST_F(SweepScenesTest, BadBenchmarkFilesAreErrors) {
  write("benchmarks/nested.yaml", "scenes: [benchmark:small]\n");
  write("benchmarks/empty.yaml", "name: e\nscenes: []\n");
  write("benchmarks/typo.yaml", "name: t\nscene: [builtin:empty_square]\n");
  EXPECT_THROW(sweep("[benchmark:nested]"), ConfigError);
  EXPECT_THROW(sweep("[benchmark:empty]"), ConfigError);
  try {
    sweep("[benchmark:typo]");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("typo.yaml:2"));
    EXPECT_THAT(e.what(), HasSubstr("valid: name, description, scenes"));
  }
}

TEST_F(SweepScenesTest, DefaultBenchmarkFoldersStartBesideTheSweepFile) {
  const auto dirs = default_benchmark_dirs(dir_ / "configs" / "s.yaml");
  ASSERT_GE(dirs.size(), 2u);
  EXPECT_TRUE(std::find(dirs.begin(), dirs.end(), dir_ / "configs" / ".." / "benchmarks") !=
              dirs.end());
  // A sweep in configs/ finds benchmarks/ beside it without any option.
  std::ofstream(dir_ / "configs" / "s.yaml")
      << "profiles:\n  q:\n    methods: [full]\n    scenes: [benchmark:tiny]\n"
         "    robots: [1]\n    seeds: [0]\n";
  EXPECT_THAT(load_sweep(dir_ / "configs" / "s.yaml").profiles.at("q").scenes,
              ElementsAre("builtin:empty_square"));
}

// ---- the shipped files -------------------------------------------------------------------------

TEST(ShippedBenchmarks, Benchmark80SpreadsEightyFixedApartmentsOverThePapersAreas) {
  const Benchmark b = load_benchmark(kSource / "experiments/benchmarks/benchmark-80.yaml", "/sd");
  std::set<int> seeds;
  std::vector<double> areas;
  std::set<std::string> others;
  for (const auto& s : b.scenes) {
    int seed = 0;
    double area = 0;
    if (std::sscanf(s.c_str(), "apartment:%d:%lf", &seed, &area) == 2) {
      seeds.insert(seed);
      areas.push_back(area);
    } else {
      others.insert(s);
    }
  }
  ASSERT_EQ(areas.size(), 80u);
  EXPECT_EQ(seeds.size(), 80u) << "every apartment has its own seed";
  std::sort(areas.begin(), areas.end());
  EXPECT_GE(areas.front(), 35.0);
  EXPECT_LE(areas.back(), 300.0);
  EXPECT_LE(areas.front(), 40.0);
  EXPECT_GE(areas.back(), 290.0);
  // Spread, not clustered: every 50 m^2 band of 35-300 holds some scenes.
  for (double lo = 35; lo < 300; lo += 50) {
    EXPECT_TRUE(std::any_of(areas.begin(), areas.end(), [&](double a) {
      return a >= lo && a < lo + 50;
    })) << lo;
  }
  EXPECT_TRUE(others.count("builtin:suncg1_like"));
  EXPECT_TRUE(others.count("builtin:mp3d1_like"));
  EXPECT_TRUE(others.count("/sd/worlds/aws_small_house/worlds/small_house.world"));
  EXPECT_TRUE(others.count("/sd/worlds/turtlebot3/worlds/turtlebot3_house.world"));
}

TEST(ShippedBenchmarks, QuickIsASubsetOfBenchmark80WithoutSharedData) {
  const Benchmark full =
      load_benchmark(kSource / "experiments/benchmarks/benchmark-80.yaml", "/sd");
  const Benchmark quick =
      load_benchmark(kSource / "experiments/benchmarks/benchmark-quick.yaml", "/sd");
  ASSERT_FALSE(quick.scenes.empty());
  for (const auto& s : quick.scenes) {
    EXPECT_TRUE(std::find(full.scenes.begin(), full.scenes.end(), s) != full.scenes.end()) << s;
    EXPECT_FALSE(s.starts_with("/sd")) << "CI must not need the shared data: " << s;
  }
}

// The paper profiles' scenes: twenty benchmark-80 apartments from its smallest to its largest,
// spread (no 50 m^2 band of 35-300 empty), and the four reference scenes.
TEST(ShippedBenchmarks, PaperIsTwentyBenchmark80ApartmentsSpanningItsAreasAndTheReferenceScenes) {
  const Benchmark full =
      load_benchmark(kSource / "experiments/benchmarks/benchmark-80.yaml", "/sd");
  const Benchmark paper =
      load_benchmark(kSource / "experiments/benchmarks/benchmark-paper.yaml", "/sd");
  std::vector<double> areas;
  std::vector<std::string> others;
  for (const auto& s : paper.scenes) {
    EXPECT_TRUE(std::find(full.scenes.begin(), full.scenes.end(), s) != full.scenes.end()) << s;
    int seed = 0;
    double area = 0;
    if (std::sscanf(s.c_str(), "apartment:%d:%lf", &seed, &area) == 2)
      areas.push_back(area);
    else
      others.push_back(s);
  }
  ASSERT_EQ(areas.size(), 20u);
  EXPECT_EQ(*std::min_element(areas.begin(), areas.end()), 35.0);
  EXPECT_EQ(*std::max_element(areas.begin(), areas.end()), 300.0);
  for (double lo = 35; lo < 300; lo += 50) {
    EXPECT_TRUE(std::any_of(areas.begin(), areas.end(), [&](double a) {
      return a >= lo && a < lo + 50;
    })) << lo;
  }
  EXPECT_THAT(others, ::testing::UnorderedElementsAre(
                          "builtin:suncg1_like", "builtin:mp3d1_like",
                          "/sd/worlds/aws_small_house/worlds/small_house.world",
                          "/sd/worlds/turtlebot3/worlds/turtlebot3_house.world"));
}

// Every shipped sweep loads, has quick and full profiles, and every run resolves against the real
// schema (so a misspelt parameter such as tasks.kapa fails here, not an hour into a sweep).
TEST(ShippedSweeps, EverySweepResolvesAndQuickProfilesFitTheCiBudget) {
  const std::vector<fs::path> search{kSource / "configs"};
  SweepLoadOptions opts;
  opts.shared_data = "/sd";
  std::set<std::string> names;
  std::size_t quick_runs = 0;
  for (const auto& e : fs::directory_iterator(kSource / "experiments/configs")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const SweepConfig s = load_sweep(e.path(), opts);
    names.insert(s.name);
    EXPECT_EQ(s.name, e.path().stem().string());
    ASSERT_TRUE(s.profiles.count("quick"));
    ASSERT_TRUE(s.profiles.count("full"));
    for (const std::string profile : {"quick", "full"}) {
      const auto runs = expand_sweep(s, profile);
      ASSERT_FALSE(runs.empty());
      std::set<std::tuple<std::string, int, std::vector<std::string>>> configs;
      for (const auto& r : runs) configs.insert({r.method, r.robots, r.overrides});
      for (const auto& [method, robots, overrides] : configs) {
        RunSpec spec;
        spec.method = method;
        spec.robots = robots;
        spec.overrides = overrides;
        EXPECT_NO_THROW(resolve_run_config(spec, run_config_schema(), search)) << method;
      }
      if (profile == "quick") {
        quick_runs += runs.size();
        for (const auto& r : runs) {
          EXPECT_TRUE(r.scene.starts_with("builtin:") || r.scene.starts_with("apartment:"))
              << r.scene;
          EXPECT_LE(r.robots, 10);
        }
      }
    }
  }
  EXPECT_EQ(names, (std::set<std::string>{"ablation", "comparison", "delta", "diminishing_returns",
                                          "eleven_methods", "four_scenes", "gallery",
                                          "initialisations", "kappa", "large_teams", "refinement",
                                          "robot_count", "termination", "timing"}));
  // The CI budget (about 10 minutes on 2 cores): runs of 5-15 s each.
  EXPECT_LE(quick_runs, 110u);
}

}  // namespace
}  // namespace omtscan
