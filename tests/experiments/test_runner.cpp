#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "core/error.hpp"
#include "experiments/runner.hpp"
#include "experiments/subprocess.hpp"
#include "scanner/loop/run_config.hpp"

namespace omtscan {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class RunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("omtscan_runner_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "methods");
    // Runnable configs (a config without planner back-ends is refused at load time).
    const std::string backends = "assignment:\n  backend: greedy\nrouting:\n  backend: nearest\n";
    std::ofstream(dir_ / "methods" / "plain.yaml") << "robots:\n  speed: 0.3\n" << backends;
    std::ofstream(dir_ / "methods" / "fast.yaml") << "robots:\n  speed: 0.6\n" << backends;
  }
  void TearDown() override { fs::remove_all(dir_); }

  SweepConfig sweep(const std::string& seeds, const std::string& extra = "") {
    return load_sweep_text(
        "name: t\nprofiles:\n  quick:\n    methods: [plain, fast]\n    scenes: [builtin:a]\n"
        "    robots: [2]\n    seeds: " +
            seeds + "\n    timeout_s: 3\n" + extra,
        "t.yaml");
  }
  RunnerOptions options(int jobs = 2) {
    RunnerOptions o;
    o.jobs = jobs;
    o.scan_program = OMTSCAN_FAKE_SCAN;
    o.scan_subcommand = {};
    o.progress = false;
    return o;
  }
  fs::path dir_;
};

TEST_F(RunnerTest, SweepCompletesAndCsvMatchesRunFiles) {
  const fs::path out = dir_ / "out";
  SweepManifest m = prepare_sweep(sweep("[1, 2, 3]"), "quick", out, run_config_schema(), {dir_});
  ASSERT_EQ(m.runs.size(), 6u);
  const SweepSummary s = run_local(m, out, options());
  EXPECT_EQ(s.ok, 6);
  EXPECT_EQ(s.failed, 0);
  const fs::path csv = collect_results(out);
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_THAT(header, HasSubstr("completeness_pct"));
  EXPECT_THAT(header, HasSubstr("scene.area_m2"));
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    const std::string key = line.substr(0, line.find(','));
    std::ifstream rj(run_dir(out, key) / "run.json");
    const auto j = nlohmann::json::parse(rj);
    const std::string expect = fmt::format("{}", j["metrics"]["completeness_pct"].get<double>());
    EXPECT_THAT(line, HasSubstr("," + expect + ",")) << line;
    EXPECT_THAT(line, HasSubstr(",ok,"));
  }
  EXPECT_EQ(rows, 6);
}

// energy_vs_oracle: every run's energy over that of the oracle run with the same scene, robots
// and seed (fake energies: 10 m per robot plus the seed, half the robots' share for the oracle).
TEST_F(RunnerTest, EachRunsEnergyIsDividedByTheOraclesOfTheSameSceneRobotsAndSeed) {
  std::ofstream(dir_ / "methods" / "oracle.yaml")
      << "robots:\n  speed: 0.4\nassignment:\n  backend: greedy\nrouting:\n  backend: nearest\n";
  const fs::path out = dir_ / "out";
  SweepManifest m = prepare_sweep(
      load_sweep_text("name: t\nprofiles:\n  quick:\n    methods: [plain, oracle]\n    scenes: "
                      "[builtin:a]\n    robots: [2, 3]\n    seeds: [1, 2]\n    timeout_s: 3\n",
                      "t.yaml"),
      "quick", out, run_config_schema(), {dir_});
  ASSERT_EQ(m.runs.size(), 8u);
  ASSERT_EQ(run_local(m, out, options()).ok, 8);
  std::ifstream in(collect_results(out));
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> cols;
  for (std::stringstream h(header); std::getline(h, line, ',');) cols.push_back(line);
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
  };
  ASSERT_LT(col("energy_vs_oracle"), cols.size());
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    for (std::stringstream l(line); std::getline(l, header, ',');) f.push_back(header);
    const double robots = std::stod(f[col("robots")]), seed = std::stod(f[col("seed")]);
    const double expect =
        f[col("method")] == "oracle" ? 1.0 : (10 * robots + seed) / (5 * robots + seed);
    EXPECT_NEAR(std::stod(f[col("energy_vs_oracle")]), expect, 1e-9) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 8);
}

TEST_F(RunnerTest, KeepPathsFalseLeavesOnlyTheResultAndLogs) {
  for (const bool keep : {true, false}) {
    const fs::path out = dir_ / (keep ? "kept" : "dropped");
    SweepConfig sw = sweep("[1]");
    sw.keep_paths = keep;
    SweepManifest m = prepare_sweep(sw, "quick", out, run_config_schema(), {dir_});
    EXPECT_EQ(read_manifest(out).keep_paths, keep);  // Slurm array tasks read it from sweep.json
    ASSERT_EQ(run_local(m, out, options()).ok, 2);
    for (const RunRecord& r : m.runs) {
      const fs::path d = run_dir(out, r.key);
      EXPECT_TRUE(fs::is_regular_file(d / "run.json"));
      EXPECT_TRUE(fs::is_regular_file(d / "status.json"));
      for (const char* f : {"paths.csv", "paths.png", "map.bt", "reconstruction.ply"}) {
        EXPECT_EQ(fs::exists(d / f), keep) << f << " keep_paths=" << keep;
      }
    }
  }
}

TEST_F(RunnerTest, CrashAndTimeoutAreRecordedAndTheSweepGoesOn) {
  const fs::path out = dir_ / "out";
  SweepManifest m = prepare_sweep(sweep("[1, 7, 8]"), "quick", out, run_config_schema(), {dir_});
  const SweepSummary s = run_local(m, out, options());
  EXPECT_EQ(s.ok, 2);
  EXPECT_EQ(s.failed, 4);
  for (const auto& r : m.runs) {
    std::string reason;
    const RunState st = read_run_state(out, r.key, &reason);
    if (r.spec.seed == 1) {
      EXPECT_EQ(st, RunState::kOk);
    }
    if (r.spec.seed == 7) {
      EXPECT_EQ(st, RunState::kFailed);
      EXPECT_THAT(reason, HasSubstr("signal"));
      EXPECT_THAT(reason, HasSubstr("simulated crash"));
    }
    if (r.spec.seed == 8) {
      EXPECT_EQ(st, RunState::kFailed);
      EXPECT_THAT(reason, HasSubstr("timed out"));
    }
  }
}

TEST_F(RunnerTest, KeysDifferInOneValueAndDuplicatesRunOnce) {
  const ConfigSchema schema = run_config_schema();
  RunSpec a{"plain", "builtin:a", 2, 1, {}, {}};
  RunSpec b = a;
  b.overrides = {"loop.horizon_s=10"};
  RunSpec c = a;
  c.overrides = {"loop.horizon_s=15"};  // the default: same resolved config as a
  const std::string ka = run_key(resolve_run_config(a, schema, {dir_}), a.scene);
  EXPECT_NE(ka, run_key(resolve_run_config(b, schema, {dir_}), b.scene));
  EXPECT_EQ(ka, run_key(resolve_run_config(c, schema, {dir_}), c.scene));
  EXPECT_NE(ka, run_key(resolve_run_config(a, schema, {dir_}), "builtin:b"));
  const SweepConfig g = sweep("[1]", "    grid:\n      loop.horizon_s: [10, 15]\n");
  EXPECT_EQ(expand_sweep(g, "quick").size(), 4u);
  EXPECT_EQ(prepare_sweep(g, "quick", dir_ / "g", schema, {dir_}).runs.size(), 4u);
}

TEST_F(RunnerTest, KilledMidSweepResumesWithoutRedoingFinishedRuns) {
  const fs::path out = dir_ / "out";
  std::ofstream(dir_ / "sweep.yaml")
      << "name: k\nprofiles:\n  quick:\n    methods: [plain, fast]\n"
         "    scenes: [builtin:a]\n    robots: [1]\n    seeds: [1, 2, 3, 4, 5]\n"
         "    set:\n      loop.horizon_s: 14\n";
  ::setenv("OMTSCAN_CONFIG_DIR", dir_.c_str(), 1);
  auto start = [&](bool resume) {
    std::vector<std::string> argv{OMTSCAN_PROGRAM,
                                  "experiment",
                                  "run",
                                  (dir_ / "sweep.yaml").string(),
                                  "--out",
                                  out.string(),
                                  "--jobs",
                                  "1",
                                  "--scan-program",
                                  OMTSCAN_FAKE_SCAN_WRAPPER};
    if (resume) argv.push_back("--resume");
    return Subprocess::spawn(argv, dir_ / (resume ? "resume.out" : "first.out"),
                             dir_ / (resume ? "resume.err" : "first.err"));
  };
  {
    Subprocess first = start(false);
    // Wait until some but not all runs have finished, then kill the runner hard.
    int done = 0;
    for (int i = 0; i < 300 && done < 3; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      done = 0;
      if (fs::exists(out / "runs")) {
        for (const auto& e : fs::directory_iterator(out / "runs"))
          done += fs::exists(e.path() / "run.json");
      }
    }
    ASSERT_GE(done, 3);
    ::kill(first.pid(), SIGKILL);
    first.wait();
  }
  const SweepManifest m = read_manifest(out);
  ASSERT_EQ(m.runs.size(), 10u);
  std::map<std::string, fs::file_time_type> finished;
  for (const auto& r : m.runs) {
    if (fs::exists(run_dir(out, r.key) / "run.json"))
      finished[r.key] = fs::last_write_time(run_dir(out, r.key) / "run.json");
  }
  ASSERT_GE(finished.size(), 3u);
  ASSERT_LT(finished.size(), 10u);
  Subprocess second = start(true);
  const ExitStatus st = second.wait();
  EXPECT_TRUE(st.ok()) << st.describe();
  for (const auto& r : m.runs) EXPECT_EQ(read_run_state(out, r.key), RunState::kOk) << r.key;
  for (const auto& [key, t] : finished)
    EXPECT_EQ(fs::last_write_time(run_dir(out, key) / "run.json"), t) << key << " was redone";
  std::ifstream log(dir_ / "resume.out");
  std::stringstream text;
  text << log.rdbuf();
  EXPECT_THAT(text.str(), HasSubstr(fmt::format("({} skipped)", finished.size())));
  ::unsetenv("OMTSCAN_CONFIG_DIR");
}

// The ConfigError a sweep text raises: its line, key and a piece of its message.
void ExpectSweepError(const std::string& text, int line, const std::string& key,
                      const std::string& says) {
  try {
    load_sweep_text(text, "s.yaml");
    ADD_FAILURE() << "no ConfigError for:\n" << text;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.where().line, line);
    EXPECT_EQ(e.key(), key);
    EXPECT_THAT(e.what(), HasSubstr(says));
  }
}

TEST(SweepFile, ErrorsNameFileLineAndKey) {
  ExpectSweepError(
      "name: x\nprofiles:\n  quick:\n    methods: [full]\n    scenes: [a]\n    robots: [2]\n"
      "    seeds: [1]\n    kappa: 3\n",
      8, "quick.kappa", "valid: methods, scenes");
  EXPECT_THROW(load_sweep_text("name: x\nprofiles:\n  quick:\n    methods: [full]\n", "s.yaml"),
               ConfigError);
  ExpectSweepError(
      "name: x\nkeep_paths: sometimes\nprofiles:\n  q:\n    methods: [a]\n    scenes: [b]\n"
      "    robots: [1]\n    seeds: [0]\n",
      2, "keep_paths", "expected true or false");
  EXPECT_THROW(
      expand_sweep(
          load_sweep_text("profiles:\n  q:\n    methods: [a]\n    scenes: [b]\n    robots: [1]\n"
                          "    seeds: [0]\n",
                          "s.yaml"),
          "full"),
      UnknownNameError);
}

}  // namespace
}  // namespace omtscan
