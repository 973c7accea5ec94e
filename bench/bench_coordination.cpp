// The coordination stage mid-scan: R = 10 and R = 50 robots at random places in a 16 x 16 m room
// with random boxes, each with a route of random task views (random_room_scene) timed at 0.3 m/s
// with its camera trajectory; one idle robot in five stands still. One coordinate() call per
// iteration over a 20 s horizon checked every 0.1 s (the planner's defaults).
// Goals (issue 18): priority_reservations <= 10 ms at R = 10 and <= 100 ms at R = 50.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "formulations/smoothing/smoothing_scenes.hpp"
#include "solvers/coordination/coordinator.hpp"
#include "solvers/registries.hpp"

namespace {

struct Instance {
  omtscan::SmoothingScene scene;
  omtscan::CoordinationProblem problem;
};

const Instance& instance(int robots) {
  static std::vector<std::unique_ptr<Instance>> cache(2);
  auto& slot = cache[robots == 10 ? 0 : 1];
  if (!slot) {
    slot = std::make_unique<Instance>();
    slot->scene = omtscan::random_room_scene(11, robots, robots == 10 ? 200 : 120);
    omtscan::CoordinationProblem& p = slot->problem;
    p.free = &slot->scene.oracle->grid();
    for (std::size_t r = 0; r < slot->scene.robots.size(); ++r) {
      const omtscan::Pose2 start = slot->scene.robots[r];
      omtscan::CoordinationRobot c{static_cast<int>(r), start.position(), 0.18, 0.3, {}};
      if (r % 5 != 4) {
        const omtscan::SmoothingProblem sp = slot->scene.problem(r);
        omtscan::CameraOptions cam;
        cam.speed = 0.3;
        c.trajectory = omtscan::plan_camera_trajectory(sp.polyline, sp.tasks, start.theta, cam);
        c.trajectory.points.front().x = c.position.x;
        c.trajectory.points.front().y = c.position.y;
      }
      p.robots.push_back(std::move(c));
    }
  }
  return *slot;
}

void coordinate(benchmark::State& state, const std::string& backend) {
  const Instance& in = instance(static_cast<int>(state.range(0)));
  const auto coordinator = omtscan::coordinator_registry().create(backend);
  omtscan::CoordinationResult r;
  for (auto _ : state) {
    r = coordinator->coordinate(in.problem);
    benchmark::DoNotOptimize(r.trajectories.data());
  }
  state.counters["robots"] = static_cast<double>(in.problem.robots.size());
  state.counters["conflicts_before"] = r.conflicts_before;
  state.counters["conflicts_left"] = r.conflicts;
  state.counters["waits"] = static_cast<double>(r.waits.size());
  state.counters["wait_s"] = r.wait_s;
  state.counters["detours"] = r.replans;
  state.counters["orders_tried"] = r.summary.iterations;
}

void BM_Coordinate_priority_reservations(benchmark::State& s) {
  coordinate(s, "priority_reservations");
}
void BM_Coordinate_none(benchmark::State& s) {
  coordinate(s, "none");
}

BENCHMARK(BM_Coordinate_priority_reservations)->Arg(10)->Arg(50)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Coordinate_none)->Arg(10)->Arg(50)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
