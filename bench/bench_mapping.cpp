// Mapping stages on mp3d1_like mid-scan (160 x 120 frames, noise on): fusion (OctoMap + TSDF) per
// frame, incremental validness update per frame, full validness rebuild, 2D maps, and extracting
// 60 task views with importance. Goals (issue 5): fusion <= 5 ms, incremental validness <= 30 ms,
// 60 views <= 30 ms. The teammate filter per frame (physical teams) with 1, 9, 19 teammates.
//
// Times: wall ("Time") and the CPU time of all threads of the process ("CPU"); on a busy machine
// the CPU column is the better estimate of the cost on an idle one (the work is the same, the
// wall time includes waiting for a core).
//
// The mid-scan state comes from a small teleporting exploration: a 360-degree scan at the start,
// then repeatedly the most important task view of the `views` source, scanned at its yaw and
// +-60 degrees, until about 60 frames are fused. The frames of the next few views are kept aside
// as the "upcoming" frames that the per-frame benchmarks fuse.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "core/rng.hpp"
#include "robots/sim/depth_camera.hpp"
#include "robots/sim/scene_builtin.hpp"
#include "scanner/mapping/planning_maps.hpp"
#include "scanner/mapping/teammate_filter.hpp"
#include "scanner/tasks/importance.hpp"
#include "scanner/tasks/registries.hpp"
#include "scanner/tasks/task_sources.hpp"

namespace {

using namespace omtscan;

struct MidScan {
  std::vector<DepthFrame> history;  // fused to reach mid-scan
  std::vector<Point2> footprints;
  std::vector<DepthFrame> upcoming;  // the next frames of the exploration
  Pose2 robot{};
};

const MidScan& mid_scan() {
  static const MidScan m = [] {
    MidScan out;
    const Scene scene = builtin_scene("mp3d1_like");
    const sim::DepthCamera camera(scene);
    Rng rng(1);
    ScanMaps maps;
    auto capture = [&](Pose2 p, std::vector<DepthFrame>& into, bool fuse) {
      sim::CaptureRequest r;
      r.pose = p;
      r.rng = &rng;
      DepthFrame f = camera.capture(r).frame;
      if (fuse) {
        maps.mark_footprint(p.position(), 0.18);
        maps.integrate(f);
        out.footprints.push_back(p.position());
      }
      into.push_back(std::move(f));
    };
    const Point2 s = scene.start_points.front();
    for (int k = 0; k < 6; ++k) capture({s.x, s.y, k * kTwoPi / 6}, out.history, true);
    out.robot = {s.x, s.y, 0.0};
    auto source = task_source_registry().create("views");
    while (out.history.size() < 60) {
      const PlanningMaps pm = maps.planning_maps();
      TaskContext ctx;
      ctx.robots = {out.robot};
      const TaskSet tasks = source->extract(pm, ctx);
      if (tasks.tasks.empty()) break;
      const TaskView* best = &tasks.tasks.front();
      for (const TaskView& t : tasks.tasks)
        if (t.importance > best->importance) best = &t;
      out.robot = best->view;
      for (double dy : {0.0, -kPi / 3, kPi / 3})
        capture({best->view.x, best->view.y, best->view.theta + dy}, out.history, true);
    }
    const PlanningMaps pm = maps.planning_maps();
    TaskContext ctx;
    ctx.robots = {out.robot};
    for (const TaskView& t : source->extract(pm, ctx).tasks)
      for (double dy : {0.0, -kPi / 3, kPi / 3})
        capture({t.view.x, t.view.y, t.view.theta + dy}, out.upcoming, false);
    return out;
  }();
  return m;
}

ScanMaps rebuild_maps(const MidScan& m) {
  ScanMaps maps;
  for (const Point2& p : m.footprints) maps.mark_footprint(p, 0.18);
  for (const DepthFrame& f : m.history) maps.integrate(f);
  return maps;
}

void BM_FusionPerFrame(benchmark::State& st) {
  const MidScan& m = mid_scan();
  ScanState state;
  for (const DepthFrame& f : m.history) state.integrate(f);
  std::size_t k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(state.integrate(m.upcoming[k++ % m.upcoming.size()]));
  }
  st.counters["frames_in_state"] = static_cast<double>(m.history.size());
  st.counters["pixels"] = static_cast<double>(m.history.front().depth.size());
}
BENCHMARK(BM_FusionPerFrame)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// The teammate filter on one upcoming frame (physical teams, before fusion), with N teammates on
// a ring 1.5 m around the camera (as bench_raycast's frame_160x120_teammates): a pixel is dropped
// when its ray passes through a grown body. Compare with BM_FusionPerFrame.
void BM_TeammateFilterPerFrame(benchmark::State& st) {
  const MidScan& m = mid_scan();
  const int n = static_cast<int>(st.range(0));
  std::vector<TeammateBody> bodies;
  const DepthFrame& f0 = m.upcoming.front();
  for (int k = 0; k < n; ++k) {
    const double a = kTwoPi * k / std::max(1, n);
    bodies.push_back({k + 1,
                      {f0.origin.x + 1.5 * std::cos(a), f0.origin.y + 1.5 * std::sin(a)},
                      0.18,
                      0.0,
                      0.5});
  }
  std::size_t k = 0;
  int dropped = 0;
  for (auto _ : st) {
    st.PauseTiming();
    DepthFrame f = m.upcoming[k++ % m.upcoming.size()];
    f.robot = 0;
    st.ResumeTiming();
    dropped += drop_teammate_pixels(f, bodies, 0.1);
  }
  st.counters["dropped_per_frame"] = static_cast<double>(dropped) / static_cast<double>(k);
}
BENCHMARK(BM_TeammateFilterPerFrame)
    ->Arg(1)
    ->Arg(9)
    ->Arg(19)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// The two halves of fusion.
void BM_FusionOctomapPart(benchmark::State& st) {
  const MidScan& m = mid_scan();
  OccupancyMap occ;
  for (const DepthFrame& f : m.history) occ.insert(f);
  std::size_t k = 0;
  for (auto _ : st) benchmark::DoNotOptimize(occ.insert(m.upcoming[k++ % m.upcoming.size()]));
}
BENCHMARK(BM_FusionOctomapPart)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_FusionTsdfPart(benchmark::State& st) {
  const MidScan& m = mid_scan();
  TsdfVolume tsdf;
  for (const DepthFrame& f : m.history) tsdf.integrate(f);
  std::size_t k = 0;
  for (auto _ : st) benchmark::DoNotOptimize(tsdf.integrate(m.upcoming[k++ % m.upcoming.size()]));
}
BENCHMARK(BM_FusionTsdfPart)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_ValidnessIncrementalPerFrame(benchmark::State& st) {
  const MidScan& m = mid_scan();
  ScanMaps base = rebuild_maps(m);
  ScanState state;
  for (const Point2& p : m.footprints) state.mark_footprint(p, 0.18);
  for (const DepthFrame& f : m.history) state.integrate(f);
  ValidnessMap vm;
  vm.rebuild(state);
  std::size_t k = 0;
  double rays = 0, frames = 0;
  for (auto _ : st) {
    st.PauseTiming();
    const MapChange change = state.integrate(m.upcoming[k++ % m.upcoming.size()]);
    st.ResumeTiming();
    const ValidnessStats s = vm.update(state, change);
    rays += static_cast<double>(s.rays_traced);
    frames += 1;
  }
  st.counters["rays_per_update"] = rays / std::max(1.0, frames);
  st.counters["free_cells"] =
      static_cast<double>(std::count(vm.free_mask().begin(), vm.free_mask().end(), 1));
}
// Each upcoming frame is fused once: later passes over the same frames would change almost nothing.
BENCHMARK(BM_ValidnessIncrementalPerFrame)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(18);

void BM_ValidnessFullRebuild(benchmark::State& st) {
  const MidScan& m = mid_scan();
  const ScanMaps maps = rebuild_maps(m);
  ValidnessMap vm;
  for (auto _ : st) benchmark::DoNotOptimize(vm.rebuild(maps.state()));
  st.counters["rays"] = static_cast<double>(vm.values().size());
}
BENCHMARK(BM_ValidnessFullRebuild)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_PlanningMaps2D(benchmark::State& st) {
  const MidScan& m = mid_scan();
  ScanMaps maps = rebuild_maps(m);
  for (auto _ : st) benchmark::DoNotOptimize(maps.planning_maps());
}
BENCHMARK(BM_PlanningMaps2D)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_Extract60ViewsWithImportance(benchmark::State& st) {
  const MidScan& m = mid_scan();
  ScanMaps maps = rebuild_maps(m);
  const PlanningMaps pm = maps.planning_maps();
  ParamSet p;
  p.set("kappa", std::int64_t{60});
  auto source = task_source_registry().create("views", p);
  TaskContext ctx;
  ctx.robots = {m.robot};
  ctx.threshold = 0.0;  // keep every view found: measure the extraction of 60
  TaskSet last;
  for (auto _ : st) {
    last = source->extract(pm, ctx);
    benchmark::DoNotOptimize(last);
  }
  st.counters["views"] = static_cast<double>(last.tasks.size());
  st.counters["heads"] = last.heads_examined;
}
BENCHMARK(BM_Extract60ViewsWithImportance)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_ImportanceOneView(benchmark::State& st) {
  const MidScan& m = mid_scan();
  const ScanMaps maps = rebuild_maps(m);
  for (auto _ : st)
    benchmark::DoNotOptimize(view_importance(maps.state(), maps.options(), m.robot));
}
BENCHMARK(BM_ImportanceOneView)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
