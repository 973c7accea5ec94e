// Assignment back-ends on a 125 m^2 flat (12.5 x 10 m, 0.1 m cells, four rooms): 60 tasks / 10
// robots and 120 / 20. Robots start within 1 m of one point (DESIGN.md section 8). Timed calls
// run with the geodesic fields already in the oracle's cache (the pipeline computes them once per
// interval and shares them with routing); BM_GeodesicFields times that shared cost on its own,
// BM_ColdLloyd the two together. Counters: objective, ratio to min_cost_flow's objective,
// unassigned tasks, iterations.
// Goals: lloyd_capacity <= 20 ms, power_diagram <= 50 ms.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "formulations/assignment/assignment_geodesics.hpp"
#include "solvers/assignment/assigner.hpp"
#include "solvers/registries.hpp"

namespace {

using namespace omtscan;

TraversableGrid flat() {
  TraversableGrid g(GridGeometry{{0, 0}, 0.1, 125, 100}, 1);
  auto block = [&](int x0, int y0, int x1, int y1) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) g[Cell{x, y}] = 0;
  };
  block(0, 0, 124, 1);
  block(0, 98, 124, 99);
  block(0, 0, 1, 99);
  block(123, 0, 124, 99);
  block(60, 0, 61, 39);  // vertical wall, doors at y 40..49 and 80..89
  block(60, 50, 61, 79);
  block(2, 55, 24, 56);  // horizontal walls, doors at x 25..34 and 85..94
  block(35, 55, 84, 56);
  block(95, 55, 122, 56);
  block(20, 20, 35, 30);  // furniture
  block(90, 70, 100, 85);
  return g;
}

struct Instance {
  std::unique_ptr<GeodesicOracle> oracle;
  AssignmentProblem problem;
};

Instance make_instance(int tasks, int robots, std::uint64_t seed) {
  Instance in{std::make_unique<GeodesicOracle>(flat()), {}};
  in.problem.geodesic = in.oracle.get();
  Rng rng(seed);
  const TraversableGrid& g = in.oracle->grid();
  auto free_at = [&](Point2 p) { return g.value_at(p, 0) != 0; };
  while (static_cast<int>(in.problem.robots.size()) < robots) {
    const Point2 p{2.0 + rng.uniform(-1.0, 1.0), 2.5 + rng.uniform(-1.0, 1.0)};
    if (free_at(p)) in.problem.robots.push_back({{p.x, p.y, rng.uniform(-kPi, kPi)}, 0.3});
  }
  while (static_cast<int>(in.problem.tasks.size()) < tasks) {
    const Point2 p{rng.uniform(0.0, 12.5), rng.uniform(0.0, 10.0)};
    if (free_at(p))
      in.problem.tasks.push_back({{p.x, p.y, rng.uniform(-kPi, kPi)}, rng.uniform(1.5, 10.0)});
  }
  return in;
}

struct Variant {
  std::string label, backend;
  ParamSet params;
};

const std::vector<Variant>& variants() {
  static const std::vector<Variant> v{
      {"lloyd_capacity", "lloyd_capacity", {}},
      {"lloyd_capacity_norefine", "lloyd_capacity", {{"refine", false}}},
      {"lloyd_capacity_time", "lloyd_capacity", {{"strategy", std::string("time")}}},
      {"power_diagram", "power_diagram", {}},
      {"greedy", "greedy", {}},
      {"voronoi_segments", "voronoi_segments", {}},
      {"min_cost_flow", "min_cost_flow", {}},
      {"min_cost_flow_robot", "min_cost_flow", {{"cost", std::string("robot")}}},
  };
  return v;
}

void run_backend(benchmark::State& state, const Variant& v, int tasks, int robots) {
  const Instance in = make_instance(tasks, robots, 42);
  AssignmentGeodesics(in.problem).prefetch_task_fields();  // warm the oracle
  const double reference =
      assigner_registry().create("min_cost_flow")->assign(in.problem).objective.total();
  const auto assigner = assigner_registry().create(v.backend, v.params);
  AssignmentResult r;
  for (auto _ : state) {
    r = assigner->assign(in.problem);
    benchmark::DoNotOptimize(r);
  }
  state.counters["objective"] = r.objective.total();
  state.counters["vs_mcf"] = r.objective.total() / reference;
  state.counters["unassigned"] = static_cast<double>(r.assignment.unassigned.size());
  state.counters["iters"] = r.summary.iterations;
  if (!r.summary.usable()) state.SkipWithError(r.summary.brief().c_str());
}

void BM_GeodesicFields(benchmark::State& state) {
  const int tasks = static_cast<int>(state.range(0)), robots = static_cast<int>(state.range(1));
  for (auto _ : state) {
    const Instance in = make_instance(tasks, robots, 42);
    AssignmentGeodesics(in.problem).prefetch_task_fields();
  }
}
BENCHMARK(BM_GeodesicFields)->Args({60, 10})->Args({120, 20})->Unit(benchmark::kMillisecond);

void BM_ColdLloyd(benchmark::State& state) {
  const int tasks = static_cast<int>(state.range(0)), robots = static_cast<int>(state.range(1));
  const auto assigner = assigner_registry().create("lloyd_capacity");
  for (auto _ : state) {
    const Instance in = make_instance(tasks, robots, 42);
    benchmark::DoNotOptimize(assigner->assign(in.problem));
  }
}
BENCHMARK(BM_ColdLloyd)->Args({60, 10})->Args({120, 20})->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  for (const auto& [tasks, robots] : std::vector<std::pair<int, int>>{{60, 10}, {120, 20}}) {
    for (const Variant& v : variants()) {
      benchmark::RegisterBenchmark(
          ("BM_Assign/" + v.label + "/" + std::to_string(tasks) + "/" + std::to_string(robots))
              .c_str(),
          [&v, tasks = tasks, robots = robots](benchmark::State& s) {
            run_backend(s, v, tasks, robots);
          })
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
