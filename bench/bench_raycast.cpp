// Depth-camera ray casting: rays per second on one core and milliseconds per 160x120 and 640x480
// frame, on the AWS small house world (about 135k triangles) and on a synthetic mesh of the same
// size. Goals: >= 10 million rays/s on one core; a 160x120 frame <= 2 ms.
//   bench_raycast [--benchmark_filter=...]   (OMTSCAN_SHARED_DATA overrides the data folder)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "robots/sim/depth_camera.hpp"
#include "robots/sim/ground_truth.hpp"
#include "robots/sim/ray_caster.hpp"
#include "robots/sim/scene_spec.hpp"

namespace {

using namespace omtscan;
using namespace omtscan::sim;

std::filesystem::path shared_data() {
  if (const char* env = std::getenv("OMTSCAN_SHARED_DATA"); env && *env) return env;
  return OMTSCAN_SHARED_DATA_DEFAULT;
}

void add_box(TriangleMesh& m, Vec3 lo, Vec3 hi, SurfaceLabel label) {
  const Vec3 c[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z},
                     {lo.x, hi.y, lo.z}, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z},
                     {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  const auto b = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), std::begin(c), std::end(c));
  const std::uint32_t f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                                  {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  for (const auto& t : f) {
    m.triangles.push_back({b + t[0], b + t[1], b + t[2]});
    m.labels.push_back(label);
  }
}

// A 19 x 11 m house: floor, ceiling, outer and inner walls, and ~11k small boxes (cluttered
// furniture) for about 135k triangles, like the small house.
Scene synthetic_house() {
  Scene s;
  s.name = "synthetic_house_135k";
  add_box(s.mesh, {0, 0, -0.05}, {19, 11, 0}, SurfaceLabel::kFloor);
  add_box(s.mesh, {0, 0, 2.6}, {19, 11, 2.65}, SurfaceLabel::kCeiling);
  add_box(s.mesh, {0, 0, 0}, {19, 0.1, 2.6}, SurfaceLabel::kWall);
  add_box(s.mesh, {0, 10.9, 0}, {19, 11, 2.6}, SurfaceLabel::kWall);
  add_box(s.mesh, {0, 0, 0}, {0.1, 11, 2.6}, SurfaceLabel::kWall);
  add_box(s.mesh, {18.9, 0, 0}, {19, 11, 2.6}, SurfaceLabel::kWall);
  for (double x : {5.0, 10.0, 14.0}) {
    add_box(s.mesh, {x, 0, 0}, {x + 0.1, 4.5, 2.6}, SurfaceLabel::kWall);
    add_box(s.mesh, {x, 5.4, 0}, {x + 0.1, 11, 2.6}, SurfaceLabel::kWall);
  }
  Rng rng(1);
  while (s.mesh.triangles.size() < 135000) {
    const double x = rng.uniform(0.2, 18.6), y = rng.uniform(0.2, 10.6), z = rng.uniform(0.0, 2.3);
    const double sx = rng.uniform(0.01, 0.08), sy = rng.uniform(0.01, 0.08),
                 sz = rng.uniform(0.01, 0.3);
    // Clutter along the walls (shelves, objects), leaving the room centres open.
    const bool near_wall =
        std::min({x, 19 - x, y, 11 - y, std::abs(x - 5), std::abs(x - 10), std::abs(x - 14)}) < 0.6;
    if (!near_wall) continue;
    add_box(s.mesh, {x, y, z}, {x + sx, y + sy, z + sz}, SurfaceLabel::kFurniture);
  }
  s.start_points = {{2.5, 5.5}};
  return s;
}

struct World {
  Scene scene;
  std::shared_ptr<const RayCaster> caster;
  std::vector<Pose2> poses;  // free camera poses, robot-reachable, random yaw
};

// Poses spread over the reachable floor with 0.3 m clearance.
std::vector<Pose2> free_poses(const Scene& s, const std::shared_ptr<const RayCaster>& caster) {
  const GroundTruthMap map = ground_truth_map(s);
  const Point2 start = s.start_points.empty() ? Point2{} : s.start_points.front();
  const ReachableArea reach = reachable_free_area(map, start, 0.18, 2.0);
  const MeshDiscCollider collider(caster, s.floor_z);
  std::vector<Point2> cells;
  for (std::size_t i = 0; i < reach.centres.size(); ++i) {
    if (reach.centres[i])
      cells.push_back(map.geometry().cell_center(map.geometry().cell_of_index(i)));
  }
  Rng rng(7);
  std::vector<Pose2> out;
  for (int tries = 0; tries < 100000 && out.size() < 64 && !cells.empty(); ++tries) {
    const Point2 p = cells[static_cast<std::size_t>(
        rng.integer(0, static_cast<std::int64_t>(cells.size()) - 1))];
    if (!collider.collides(p, 0.3)) out.push_back({p.x, p.y, rng.uniform(-kPi, kPi)});
  }
  return out;
}

World* world(const std::string& which) {
  static std::map<std::string, std::unique_ptr<World>> cache;
  auto it = cache.find(which);
  if (it != cache.end()) return it->second.get();
  auto w = std::make_unique<World>();
  if (which == "small_house") {
    const auto path = shared_data() / "worlds/aws_small_house/worlds/small_house.world";
    if (!std::filesystem::exists(path)) return cache.emplace(which, nullptr).first->second.get();
    w->scene = load_scene(path.string());
  } else {
    w->scene = synthetic_house();
  }
  w->caster = std::make_shared<const RayCaster>(w->scene.mesh);
  w->poses = free_poses(w->scene, w->caster);
  return cache.emplace(which, std::move(w)).first->second.get();
}

World* require(benchmark::State& state, const std::string& which) {
  World* w = world(which);
  if (!w) {
    state.SkipWithError("small_house.world not found (set OMTSCAN_SHARED_DATA)");
  } else if (w->poses.empty()) {
    state.SkipWithError("no free camera pose found in the scene");
    return nullptr;
  }
  return w;
}

// One full capture (rays, depth, range check, point cloud) on the calling thread, noise off.
void frame(benchmark::State& state, const std::string& which, int downsample, bool noise) {
  World* w = require(state, which);
  if (!w) return;
  DepthCameraOptions o;
  o.camera.downsample = downsample;
  o.noise.enabled = noise;
  const DepthCamera cam(w->caster, w->scene.floor_z, o);
  Rng rng(3);
  std::size_t i = 0, valid = 0;
  for (auto _ : state) {
    const DepthCapture c = cam.capture({w->poses[i++ % w->poses.size()], 0, 0.0, false, &rng});
    valid += c.points.size();
    benchmark::DoNotOptimize(c.points.data());
  }
  const double rays = static_cast<double>(o.camera.sim_width() * o.camera.sim_height());
  state.counters["rays_per_s"] =
      benchmark::Counter(rays * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["valid_frac"] = static_cast<double>(valid) / (rays * state.iterations());
  state.counters["triangles"] = static_cast<double>(w->caster->triangle_count());
}

// One 160x120 capture with `range(0)` teammates in the scene (robots.physical): their bodies,
// 0.5 m tall discs on a ring 1.5 m around the camera, are intersected after the mesh is cast.
// Against /0 this is the dynamic geometry's cost per frame.
void frame_with_teammates(benchmark::State& state, const std::string& which) {
  World* w = require(state, which);
  if (!w) return;
  DepthCameraOptions o;
  o.noise.enabled = false;
  const DepthCamera cam(w->caster, w->scene.floor_z, o);
  const int n = static_cast<int>(state.range(0));
  std::size_t i = 0;
  for (auto _ : state) {
    CaptureRequest req;
    req.pose = w->poses[i++ % w->poses.size()];
    req.robot = 0;
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * kPi * k / std::max(1, n);
      req.bodies.push_back({k + 1,
                            {req.pose.x + 1.5 * std::cos(a), req.pose.y + 1.5 * std::sin(a)},
                            0.18,
                            w->scene.floor_z,
                            w->scene.floor_z + 0.5});
    }
    const DepthCapture c = cam.capture(req);
    benchmark::DoNotOptimize(c.points.data());
  }
  state.counters["bodies"] = n;
}

// Ray casting alone for one 160x120 frame's rays (tile order), by query mode.
void rays_by_mode(benchmark::State& state, const std::string& which) {
  World* w = require(state, which);
  if (!w) return;
  const auto mode = static_cast<RayQueryMode>(state.range(0));
  std::vector<std::vector<Ray>> frames;
  const CameraModel cm;
  for (std::size_t p = 0; p < std::min<std::size_t>(16, w->poses.size()); ++p) {
    DepthFrame f;
    f.origin = {w->poses[p].x, w->poses[p].y, w->scene.floor_z + 1.1};
    f.yaw = w->poses[p].theta;
    f.camera = cm;
    std::vector<Ray> rays;
    for (int ty = 0; ty < cm.sim_height(); ty += 4)
      for (int tx = 0; tx < cm.sim_width(); tx += 4)
        for (int v = ty; v < ty + 4; ++v)
          for (int u = tx; u < tx + 4; ++u) rays.push_back({f.origin, f.ray(u, v), 3.2});
    frames.push_back(std::move(rays));
  }
  std::vector<RayHit> hits(frames.front().size());
  std::size_t i = 0;
  for (auto _ : state) {
    w->caster->cast(frames[i++ % frames.size()], hits, mode);
    benchmark::DoNotOptimize(hits.data());
  }
  state.counters["rays_per_s"] = benchmark::Counter(
      static_cast<double>(hits.size()) * state.iterations(), benchmark::Counter::kIsRate);
}

// Ten robots capturing in the same step: capture_all (TBB over images, all cores) against one
// after the other.
void capture_all(benchmark::State& state, const std::string& which) {
  World* w = require(state, which);
  if (!w) return;
  DepthCameraOptions o;
  o.noise.enabled = false;
  const DepthCamera cam(w->caster, w->scene.floor_z, o);
  std::vector<CaptureRequest> req;
  for (int r = 0; r < 10; ++r)
    req.push_back({w->poses[r % w->poses.size()], r, 0.0, false, nullptr});
  const bool parallel = state.range(0) != 0;
  for (auto _ : state) {
    if (parallel) {
      benchmark::DoNotOptimize(cam.capture_all(req).data());
    } else {
      for (const CaptureRequest& r : req) benchmark::DoNotOptimize(cam.capture(r).points.data());
    }
  }
  state.counters["rays_per_s"] =
      benchmark::Counter(10.0 * o.camera.sim_width() * o.camera.sim_height() * state.iterations(),
                         benchmark::Counter::kIsRate);
}

void bvh_build(benchmark::State& state, const std::string& which) {
  World* w = require(state, which);
  if (!w) return;
  for (auto _ : state) benchmark::DoNotOptimize(RayCaster(w->scene.mesh).triangle_count());
}

void nearest_point(benchmark::State& state, const std::string& which) {
  World* w = require(state, which);
  if (!w) return;
  Rng rng(5);
  std::vector<Vec3> pts;
  for (int k = 0; k < 4096; ++k) {
    const Pose2& p = w->poses[static_cast<std::size_t>(k) % w->poses.size()];
    pts.push_back({p.x + rng.uniform(-1, 1), p.y + rng.uniform(-1, 1), rng.uniform(0.1, 2.5)});
  }
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(w->caster->nearest(pts[i++ % pts.size()]));
  state.counters["queries_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void register_all() {
  for (const std::string which : {"small_house", "synthetic_135k"}) {
    benchmark::RegisterBenchmark(("frame_160x120/" + which).c_str(), frame, which, 4, false)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("frame_640x480/" + which).c_str(), frame, which, 1, false)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("frame_160x120_noisy/" + which).c_str(), frame, which, 4, true)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("frame_160x120_teammates/" + which).c_str(), frame_with_teammates,
                                 which)
        ->ArgName("bodies")
        ->Arg(0)
        ->Arg(9)
        ->Arg(49)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("rays_160x120/" + which).c_str(), rays_by_mode, which)
        ->ArgName("mode")  // 0 single, 1 packet4, 2 packet8, 3 packet16, 4 stream
        ->DenseRange(0, 4)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("capture_10_robots/" + which).c_str(), capture_all, which)
        ->ArgName("parallel")
        ->Arg(0)
        ->Arg(1)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("bvh_build/" + which).c_str(), bvh_build, which)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("nearest_point/" + which).c_str(), nearest_point, which)
        ->Unit(benchmark::kMicrosecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
