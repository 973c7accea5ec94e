// The scan loop as a whole (issue 8): one planning interval with every stage (2D maps, task views,
// OMT assignment, Christofides paths, Ipopt smoothing) mid-scan, and a whole episode.
//
// - BM_PlanningInterval/10: R = 10, kappa = 6 on mp3d1_like at interval 4. Goal: <= 100 ms.
// - BM_PlanningInterval/50: R = 50, kappa = 6 (up to 300 tasks) on a 300 m^2 apartment at
//   interval 2, importance threshold 0.1 m^2 so that the views source finds many.
// - BM_PlanningInterval50Robots300Tasks: R = 50 with K = 300 task views on the same flat
//   (interval 0).
// - BM_PlanningIntervalsMean/10, /50: the mean plan over intervals 1-8 (1-4 at R = 50) of three
//   seeds' scans: the planning time a change of results can be timed by.
// - BM_Episode: 3 robots, `full`, suncg1_like, seed 1, whole scan. Goal: <= 30 s wall.
// - BM_EpisodeWithoutLooks: the same with loop.unseen_look_m = 0, loop.voxel_cell_reach = false
//   and smoothing.polish = always (the episode of cb2aa5a).
//
// The mid-scan maps come from the real loop: a scan runs up to the interval and the observer plans
// that interval again and again on the same maps (the loop itself plans it once more afterwards).
// Counters: the stage split of the timed plans (ms, mean per plan), tasks and robots.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "run/episode.hpp"
#include "run/run_spec.hpp"
#include "scanner/loop/run_config.hpp"

namespace {

using namespace omtscan;

ResolvedConfig config(const std::string& method, const std::string& scene, int robots,
                      int max_intervals, std::vector<std::string> extra = {},
                      std::uint64_t seed = 1) {
  extra.push_back("loop.max_intervals=" + std::to_string(max_intervals));
  // Fifty robots do not fit within the default 1 m of the start point.
  extra.push_back(robots > 10 ? "robots.start_spread=4" : "robots.start_spread=1");
  RunSpec spec{method, scene, robots, seed, extra, {}};
  return resolve_run_config(spec, run_config_schema(), {std::filesystem::path(OMTSCAN_CONFIG_DIR)});
}

// A planner of its own for the run of `cfg` (its config and seed, as run/episode.cpp makes it),
// planning on maps built afresh from a mid-scan state, as the loop does each interval.
class Replanner {
 public:
  explicit Replanner(const ResolvedConfig& cfg)
      : planner_(PlannerOptions::from_config(cfg),
                 planner_backends_from_config(
                     cfg, static_cast<std::uint64_t>(cfg.params("run").get_int("seed")))) {}
  IntervalPlan plan(const IntervalRecord& rec, const PlanningMaps& maps) {
    const PlanningMaps fresh = PlanningMaps::build(*maps.state, *maps.validness, maps.options);
    IntervalPlan p = planner_.plan(fresh, rec.robots, rec.index);
    benchmark::DoNotOptimize(p.plans.data());
    return p;
  }
  // Untimed plans, long enough for the previous interval's metrics (measured in the background,
  // run/episode.cpp) to finish: the timed plans then have both cores to themselves.
  void warm_up(const IntervalRecord& rec, const PlanningMaps& maps) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
    while (std::chrono::steady_clock::now() < until) plan(rec, maps);
  }

 private:
  Planner planner_;
};

// Plans interval `at` inside the benchmark loop, with a planner of its own (same config and seed).
class ReplanObserver : public LoopObserver {
 public:
  ReplanObserver(benchmark::State& state, const ResolvedConfig& cfg, int at)
      : state_(state), cfg_(cfg), at_(at) {}
  void on_plan(const IntervalRecord& rec, const IntervalPlan& plan,
               const PlanningMaps& maps) override {
    if (rec.index != at_) return;
    (void)plan;
    Replanner planner(cfg_);
    StageTimes sum;
    int tasks = 0;
    planner.warm_up(rec, maps);
    for (auto _ : state_) {
      const IntervalPlan p = planner.plan(rec, maps);
      sum.tasks_ms += p.times.tasks_ms;
      sum.assign_ms += p.times.assign_ms;
      sum.route_ms += p.times.route_ms;
      sum.smooth_ms += p.times.smooth_ms;
      sum.maps_ms += p.times.maps_ms;
      sum.coordinate_ms += p.times.coordinate_ms;
      tasks = static_cast<int>(p.tasks.tasks.size());
    }
    using C = benchmark::Counter;
    state_.counters["tasks_ms"] = C(sum.tasks_ms, C::kAvgIterations);
    state_.counters["assign_ms"] = C(sum.assign_ms, C::kAvgIterations);
    state_.counters["route_ms"] = C(sum.route_ms, C::kAvgIterations);
    state_.counters["smooth_ms"] = C(sum.smooth_ms, C::kAvgIterations);
    state_.counters["maps_ms"] = C(sum.maps_ms, C::kAvgIterations);
    state_.counters["coordinate_ms"] = C(sum.coordinate_ms, C::kAvgIterations);
    state_.counters["tasks"] = tasks;
    state_.counters["robots"] = static_cast<double>(rec.robots.size());
    ran_ = true;
  }
  bool ran() const { return ran_; }

 private:
  benchmark::State& state_;
  const ResolvedConfig& cfg_;
  int at_;
  bool ran_ = false;
};

// The setting before session 18's change of results (Ipopt on every path): the scan up to the
// timed interval runs with it, so that the interval is the same state as before (a change of
// results anywhere moves the scan to another state, and one state can cost twice another;
// BM_PlanningIntervalsMean averages over many).
const std::vector<std::string> kStateSettings{"smoothing.polish=always"};

// Runs `method` on `scene` up to interval `at` (with kStateSettings) and times the planning of
// that interval with the defaults.
void time_interval(benchmark::State& state, const std::string& method, const std::string& scene,
                   int robots, int at, std::vector<std::string> extra) {
  const ResolvedConfig cfg = config(method, scene, robots, at + 1, extra);
  std::vector<std::string> pinned = extra;
  pinned.insert(pinned.end(), kStateSettings.begin(), kStateSettings.end());
  const ResolvedConfig scan_cfg = config(method, scene, robots, at + 1, pinned);
  EpisodeOptions opt;
  opt.scene = scene;
  opt.method = method;
  opt.progress = false;
  ReplanObserver obs(state, cfg, at);
  opt.observer = &obs;
  run_episode(scan_cfg, opt);
  if (!obs.ran()) state.SkipWithError("the scan ended before the interval to time");
}

void BM_PlanningInterval(benchmark::State& state) {
  const int robots = static_cast<int>(state.range(0));
  if (robots <= 10) {
    time_interval(state, "full", "builtin:mp3d1_like", robots, 4, {});
  } else {
    time_interval(state, "full", "apartment:7:300", robots, 2, {"loop.termination_threshold=0.1"});
  }
}
BENCHMARK(BM_PlanningInterval)->Arg(10)->Arg(50)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Mid-scan, the task views of a 300 m^2 flat run out near 170-250 (each view covers much): this
// plans the first interval after the 50 initial scans with every seen surface voxel a seed (poor
// below 1000 frames, up to 2.4 m, no head cap) and a 0.01 m^2 threshold, so that K = 6 * 50 = 300
// views are found and every stage gets 300 tasks.
void BM_PlanningInterval50Robots300Tasks(benchmark::State& state) {
  time_interval(state, "full", "apartment:7:300", 50, 0,
                {"loop.termination_threshold=0.01", "tasks.poor_weight=1000", "tasks.max_heads=0",
                 "tasks.z_max=2.4"});
}
BENCHMARK(BM_PlanningInterval50Robots300Tasks)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void run_whole_episode(benchmark::State& state, std::vector<std::string> extra) {
  const ResolvedConfig cfg = config("full", "builtin:suncg1_like", 3, 200, std::move(extra));
  EpisodeOptions opt;
  opt.scene = "builtin:suncg1_like";
  opt.method = "full";
  opt.progress = false;
  for (auto _ : state) {
    const EpisodeReport r = run_episode(cfg, opt);
    state.counters["completeness_pct"] = r.metrics.completeness_pct;
    state.counters["intervals"] = r.metrics.intervals;
    state.counters["sim_time_s"] = r.metrics.sim_time_s;
    state.counters["planning_ms_mean"] = r.metrics.planning_ms_mean;
    state.counters["collisions"] = r.metrics.collisions;
  }
}
// Every interval from `first` to `last` of a scan, each planned `reps` times on its own maps after
// an untimed warm-up: the mean time of a plan over these states. One interval's maps depend on
// the whole scan before it, so a change of results moves BM_PlanningInterval to another state;
// a mean over several intervals and seeds is what a change of results can be timed by.
class ReplanEveryObserver : public LoopObserver {
 public:
  ReplanEveryObserver(const ResolvedConfig& cfg, int first, int last, int reps)
      : cfg_(cfg), first_(first), last_(last), reps_(reps) {}
  void on_plan(const IntervalRecord& rec, const IntervalPlan& plan,
               const PlanningMaps& maps) override {
    if (rec.index < first_ || rec.index > last_) return;
    (void)plan;
    Replanner planner(cfg_);
    planner.warm_up(rec, maps);
    for (int k = 0; k < reps_; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      tasks_ += static_cast<double>(planner.plan(rec, maps).tasks.tasks.size());
      seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ++plans_;
    }
    ++intervals_;
  }
  // Totals over the timed plans.
  double seconds() const { return seconds_; }
  double tasks() const { return tasks_; }
  int plans() const { return plans_; }
  int intervals() const { return intervals_; }

 private:
  const ResolvedConfig& cfg_;
  int first_, last_, reps_;
  double seconds_ = 0.0, tasks_ = 0.0;
  int plans_ = 0, intervals_ = 0;
};

// Settings the timed plans of BM_PlanningIntervalsMean use on top of the scan's (`--plan-set
// key=value`, repeatable): a planner change timed on the very states of the scans without it.
std::vector<std::string>& plan_sets() {
  static std::vector<std::string> sets;
  return sets;
}

// Intervals 1-8 of `full` with R robots, seeds 1-3 (R = 10: mp3d1_like; R = 50: the 300 m^2
// flat of BM_PlanningInterval/50, intervals 1-4).
void BM_PlanningIntervalsMean(benchmark::State& state) {
  const int robots = static_cast<int>(state.range(0));
  const bool big = robots > 10;
  const std::string scene = big ? "apartment:7:300" : "builtin:mp3d1_like";
  const int last = big ? 4 : 8;
  for (auto _ : state) {
    double seconds = 0.0, tasks = 0.0;
    int plans = 0, intervals = 0;
    for (const std::uint64_t seed : {1, 2, 3}) {
      std::vector<std::string> extra;
      if (big) extra.push_back("loop.termination_threshold=0.1");
      const ResolvedConfig cfg = config("full", scene, robots, last + 1, extra, seed);
      extra.insert(extra.end(), plan_sets().begin(), plan_sets().end());
      const ResolvedConfig plan_cfg = config("full", scene, robots, last + 1, extra, seed);
      EpisodeOptions opt;
      opt.scene = scene;
      opt.method = "full";
      opt.progress = false;
      ReplanEveryObserver obs(plan_cfg, 1, last, 5);
      opt.observer = &obs;
      run_episode(cfg, opt);
      seconds += obs.seconds();
      tasks += obs.tasks();
      plans += obs.plans();
      intervals += obs.intervals();
    }
    if (plans == 0) {
      state.SkipWithError("no scan reached an interval to time");
      break;
    }
    state.SetIterationTime(seconds / plans);
    state.counters["intervals"] = intervals;
    state.counters["tasks_mean"] = tasks / plans;
  }
}
BENCHMARK(BM_PlanningIntervalsMean)
    ->Arg(10)
    ->Arg(50)
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

void BM_Episode(benchmark::State& state) {
  run_whole_episode(state, {});
}
BENCHMARK(BM_Episode)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

// The same scan without the look before unseen floor (issue 19, which made it 37 s longer), with
// the camera voxel test of the radius only (the rule before session 16) and with Ipopt polishing
// every path (the default before session 18): the very episode the code before ran (145.8 s
// simulated, 78.9 %), so that wall times before and after compare the same work.
void BM_EpisodeWithoutLooks(benchmark::State& state) {
  run_whole_episode(
      state, {"loop.unseen_look_m=0", "loop.voxel_cell_reach=false", "smoothing.polish=always"});
}
BENCHMARK(BM_EpisodeWithoutLooks)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--plan-set" && i + 1 < argc) {
      plan_sets().push_back(argv[++i]);
    } else if (a.starts_with("--plan-set=")) {
      plan_sets().push_back(a.substr(std::string("--plan-set=").size()));
    } else {
      rest.push_back(argv[i]);
    }
  }
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  if (benchmark::ReportUnrecognizedArguments(n, rest.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
