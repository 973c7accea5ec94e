// Whole scans through the loop: every method preset on the two small hand-made scenes.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.hpp"
#include "run/episode.hpp"
#include "run/run_spec.hpp"
#include "scanner/loop/run_config.hpp"

namespace omtscan {
namespace {

struct ScanCase {
  std::string method;
  std::string scene;
  int robots;
};

// Readable parameters in test output and ctest names.
void PrintTo(const ScanCase& c, std::ostream* os) {
  *os << c.method << " on " << c.scene << ", " << c.robots << " robots";
}

std::string case_name(const ::testing::TestParamInfo<ScanCase>& info) {
  std::string s = info.param.method + "_" +
                  info.param.scene.substr(info.param.scene.find(':') + 1) + "_" +
                  std::to_string(info.param.robots);
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

std::vector<std::filesystem::path> presets() {
  return {std::filesystem::path(OMTSCAN_CONFIG_DIR)};
}

EpisodeReport run(const ScanCase& c, std::uint64_t seed,
                  std::vector<std::string> overrides = {"loop.max_intervals=60"}) {
  RunSpec spec{c.method, c.scene, c.robots, seed, std::move(overrides), {}};
  const ResolvedConfig cfg = resolve_run_config(spec, run_config_schema(), presets());
  EpisodeOptions opt;
  opt.scene = c.scene;
  opt.method = c.method;
  opt.progress = false;
  return run_episode(cfg, opt);
}

class ScanMethods : public ::testing::TestWithParam<ScanCase> {};

// Completeness floors measured over every preset (seed 1): empty_square 68-91 %, narrow_cross
// 52-78 %. The corridors are 1.5 m wide with 2.6 m walls and the camera sits at 1.1 m with a 45 deg
// vertical field of view, so the upper wall is out of sight from inside a corridor: lower floor.
TEST_P(ScanMethods, TerminatesOnItsOwnWithoutCollisions) {
  const ScanCase& c = GetParam();
  const EpisodeReport r = run(c, 1);
  EXPECT_EQ(r.metrics.termination_reason, "no task above threshold") << r.result.termination_detail;
  EXPECT_EQ(r.metrics.collisions, 0);
  const double floor = c.scene == "builtin:narrow_cross" ? 45.0 : 60.0;
  EXPECT_GT(r.metrics.completeness_pct, floor);
  EXPECT_LT(r.metrics.accuracy_m, 0.05);
  EXPECT_GT(r.metrics.energy_m, 1.0);
  EXPECT_EQ(r.path_lengths.size(), static_cast<std::size_t>(c.robots));
  EXPECT_GT(r.metrics.intervals, 1);
  // The OMT objective is recorded for two-stage dispatch only (mtsp, amtsp dispatch jointly).
  const bool joint = c.method == "mtsp" || c.method == "amtsp";
  if (joint) {
    EXPECT_EQ(r.metrics.omt_objective_intervals, 0);
    EXPECT_TRUE(std::isnan(r.metrics.omt_objective_mean));
  } else {
    EXPECT_GT(r.metrics.omt_objective_intervals, 0);
    EXPECT_GT(r.metrics.omt_objective_mean, 0.0);  // compactness > 0 once a robot has tasks
  }
}

// Every preset on a scene, each with its own robot count (2-4, spread over the presets).
std::vector<ScanCase> every_preset(const std::string& scene, const std::vector<int>& robots) {
  static const std::vector<std::string> kPresets = {"full",      "no_tv", "no_tsp", "no_lloyd",
                                                    "no_refine", "no_po", "grd",    "seg",
                                                    "mtsp",      "amtsp", "ub"};
  std::vector<ScanCase> out;
  for (std::size_t k = 0; k < kPresets.size(); ++k)
    out.push_back({kPresets[k], scene, robots.at(k)});
  return out;
}

INSTANTIATE_TEST_SUITE_P(EmptySquare, ScanMethods,
                         ::testing::ValuesIn(every_preset("builtin:empty_square",
                                                          {2, 2, 3, 2, 3, 2, 4, 2, 3, 2, 2})),
                         case_name);

INSTANTIATE_TEST_SUITE_P(NarrowCross, ScanMethods,
                         ::testing::ValuesIn(every_preset("builtin:narrow_cross",
                                                          {3, 2, 2, 4, 2, 3, 2, 4, 2, 3, 2})),
                         case_name);

TEST(ScanReproducibility, SameSeedSameMetrics) {
  const ScanCase c{"full", "builtin:narrow_cross", 2};
  const EpisodeReport a = run(c, 5);
  const EpisodeReport b = run(c, 5);
  EXPECT_EQ(a.metrics.completeness_pct, b.metrics.completeness_pct);
  EXPECT_EQ(a.metrics.accuracy_m, b.metrics.accuracy_m);
  EXPECT_EQ(a.metrics.energy_m, b.metrics.energy_m);
  EXPECT_EQ(a.metrics.frames, b.metrics.frames);
  EXPECT_EQ(a.metrics.intervals, b.metrics.intervals);
  EXPECT_EQ(a.path_lengths, b.path_lengths);
  EXPECT_EQ(a.config_hash, b.config_hash);
  const EpisodeReport c2 = run(c, 6);
  EXPECT_NE(a.path_lengths, c2.path_lengths);
}

// Fusion, the validness update, the view search, smoothing preparation and the metrics run on
// every core TBB offers; none of their results may depend on how many that is.
TEST(ScanReproducibility, TheSameWhateverTheThreadCount) {
  const ScanCase c{"full", "builtin:narrow_cross", 3};
  auto with_threads = [&](int n) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                    static_cast<std::size_t>(n));
    return run(c, 2);
  };
  const EpisodeReport one = with_threads(1), four = with_threads(4);
  EXPECT_EQ(one.metrics.completeness_pct, four.metrics.completeness_pct);
  EXPECT_EQ(one.metrics.accuracy_m, four.metrics.accuracy_m);
  EXPECT_EQ(one.metrics.energy_m, four.metrics.energy_m);
  EXPECT_EQ(one.metrics.frames, four.metrics.frames);
  EXPECT_EQ(one.path_lengths, four.path_lengths);
  ASSERT_EQ(one.timeline.size(), four.timeline.size());
  for (std::size_t k = 0; k < one.timeline.size(); ++k) {
    EXPECT_EQ(one.timeline[k].completeness_pct, four.timeline[k].completeness_pct) << k;
    EXPECT_EQ(one.timeline[k].accuracy_m, four.timeline[k].accuracy_m) << k;
  }
  ASSERT_EQ(one.result.driven.size(), four.result.driven.size());
  for (std::size_t k = 0; k < one.result.driven.size(); ++k) {
    ASSERT_EQ(one.result.driven[k].x, four.result.driven[k].x) << k;
    ASSERT_EQ(one.result.driven[k].y, four.result.driven[k].y) << k;
  }
}

// --dump-intervals: per interval the floor, the 2D uncertainty map, validness slices, tasks,
// routes and the robots, readable by the figure scripts.
TEST(IntervalDumps, EveryIntervalHoldsItsMapsTasksAndRobots) {
  namespace fs = std::filesystem;
  RunSpec spec{"full", "builtin:empty_square", 2, 1, {"loop.max_intervals=3"}, {}};
  const ResolvedConfig cfg = resolve_run_config(spec, run_config_schema(), presets());
  EpisodeOptions opt;
  opt.scene = spec.scene;
  opt.method = spec.method;
  opt.progress = false;
  opt.dump_intervals = true;
  opt.out_dir = fs::temp_directory_path() / ("omtscan_dump_test_" + std::to_string(::getpid()));
  fs::remove_all(opt.out_dir);
  const EpisodeReport r = run_episode(cfg, opt);
  ASSERT_GE(r.metrics.intervals, 2);
  {
    // run.json: each interval's OMT objective and their mean among the metrics.
    std::ifstream in(opt.out_dir / "run.json");
    const nlohmann::json run = nlohmann::json::parse(in);
    double sum = 0.0;
    int n = 0;
    for (const auto& rec : run["intervals"]) {
      if (rec["objective"].is_null()) continue;
      const auto& o = rec["objective"];
      EXPECT_NEAR(
          o["total"].get<double>(),
          o["compactness"].get<double>() + o["approach"].get<double>() + o["balance"].get<double>(),
          1e-9);
      sum += o["total"].get<double>();
      ++n;
    }
    ASSERT_GT(n, 0);
    EXPECT_EQ(run["metrics"]["omt_objective_intervals"].get<int>(), n);
    EXPECT_NEAR(run["metrics"]["omt_objective_mean"].get<double>(), sum / n, 1e-9);
  }
  for (int i = 0; i < r.metrics.intervals; ++i) {
    const fs::path d = opt.out_dir / "intervals" / fmt::format("{:03d}", i);
    SCOPED_TRACE(d.string());
    for (const char* f : {"meta.json", "floor.csv", "uncertainty.csv", "validness_000.csv",
                          "tasks.csv", "routes.csv"}) {
      EXPECT_TRUE(fs::is_regular_file(d / f)) << f;
    }
    std::ifstream meta_in(d / "meta.json");
    const nlohmann::json meta = nlohmann::json::parse(meta_in);
    EXPECT_EQ(meta["robots"].size(), 2u);
    EXPECT_GT(meta["frames"].get<int>(), 0);
    // Uncertainty: one row per grid row, values in [0, 1], some cells known (not all 1).
    std::ifstream u(d / "uncertainty.csv");
    std::string line;
    int rows = 0;
    double lowest = 1.0;
    while (std::getline(u, line)) {
      ++rows;
      std::stringstream ss(line);
      std::string v;
      int cols = 0;
      while (std::getline(ss, v, ',')) {
        const double x = std::stod(v);
        EXPECT_GE(x, 0.0);
        EXPECT_LE(x, 1.0);
        lowest = std::min(lowest, x);
        ++cols;
      }
      EXPECT_EQ(cols, meta["uncertainty"]["geometry"]["width"].get<int>());
    }
    EXPECT_EQ(rows, meta["uncertainty"]["geometry"]["height"].get<int>());
    EXPECT_LT(lowest, 0.5);
  }
  fs::remove_all(opt.out_dir);
}

// Ten robots start in a cluster on mp3d1_like; with routes that keep off teammates' discs the
// inner ones reach nothing. Before a robot walled in for 5 intervals in a row was planned through
// its teammates, NoPO (seed 2) lost those robots' tasks every interval and stopped at the
// 200-interval cap with 26 % (the paper profile's sweep); now it ends on its own.
TEST(ScanWalledIn, ARobotWalledInByTeammatesIsPlannedThroughThemAndTheScanEnds) {
  const EpisodeReport r = run({"no_po", "builtin:mp3d1_like", 10}, 2, {"loop.max_intervals=120"});
  EXPECT_EQ(r.result.termination, Termination::kNoTaskAboveThreshold);
  EXPECT_EQ(r.metrics.collisions, 0);
  EXPECT_EQ(r.metrics.robot_contacts, 0);
  EXPECT_GT(r.metrics.completeness_pct, 70.0);
  int through = 0;
  for (const IntervalRecord& rec : r.result.intervals)
    for (const std::string& n : rec.notes)
      if (n.find("planned through them") != std::string::npos) ++through;
  EXPECT_GE(through, 1);
}

TEST(ScanFaults, StaleRobotIsDroppedAndTheOthersFinish) {
  RunSpec spec{"full",
               "builtin:empty_square",
               3,
               2,
               {"loop.max_intervals=60", "faults.stale_robot=1", "faults.stale_after_s=20"},
               {}};
  const ResolvedConfig cfg = resolve_run_config(spec, run_config_schema(), presets());
  EpisodeOptions opt;
  opt.scene = spec.scene;
  opt.progress = false;
  const EpisodeReport r = run_episode(cfg, opt);
  EXPECT_EQ(r.metrics.stale_events, 1);
  EXPECT_EQ(r.metrics.termination_reason, "no task above threshold");
  EXPECT_GT(r.metrics.completeness_pct, 60.0);
  // The stale robot stopped early; the others kept driving.
  EXPECT_LT(r.path_lengths[1], r.path_lengths[0]);
  EXPECT_LT(r.path_lengths[1], r.path_lengths[2]);
}

// dispatch.objective reaches the joint dispatcher's problem: min_sum leaves robots idle when the
// others are closer (measured, empty_square, 4 robots, seed 1, first 3 intervals: task counts
// [0 16 4 4] [8 16 0 0] [1 23 0 0]), min_max spreads the work ([5 7 6 6] [5 8 8 3] [6 6 5 7]).
TEST(ScanConfig, DispatchObjectiveReachesTheJointDispatcher) {
  auto spread = [](const std::string& objective) {
    const EpisodeReport rep = run({"mtsp", "builtin:empty_square", 4}, 1,
                                  {"loop.max_intervals=3", "dispatch.objective=" + objective});
    int total = 0;
    for (const IntervalRecord& iv : rep.result.intervals) {
      if (iv.tasks_per_robot.empty()) continue;
      const auto [lo, hi] =
          std::minmax_element(iv.tasks_per_robot.begin(), iv.tasks_per_robot.end());
      total += *hi - *lo;
    }
    return total;
  };
  const int min_sum = spread("min_sum"), min_max = spread("min_max");
  EXPECT_LT(min_max, min_sum) << "summed max - min tasks per robot over the intervals";
  RunSpec bad{"mtsp", "builtin:empty_square", 4, 1, {"dispatch.objective=fastest"}, {}};
  EXPECT_THROW(resolve_run_config(bad, run_config_schema(), presets()), ConfigError);
}

// Refused when the config loads (issue 20: the schema's rule), at the --set that caused it.
TEST(ScanConfig, JointDispatcherPlusAssignerIsRejected) {
  RunSpec spec{"full", "builtin:empty_square", 2, 1, {"dispatch.backend=genetic_mtsp"}, {}};
  try {
    resolve_run_config(spec, run_config_schema(), presets());
    FAIL() << "a dispatcher with an assigner loaded";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "dispatch.backend");
    EXPECT_NE(std::string(e.what()).find("<command line: dispatch.backend=genetic_mtsp>"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace omtscan
