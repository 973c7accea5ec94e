// Path smoothing of a 10-robot plan: 10 routes of about 200 samples each in a 16 x 16 m room with
// random boxes, all smoothed per iteration (total ms per back-end, the registered smoothers with
// their safety pass and camera trajectory). Goals: ipopt <= 50 ms, cholmod <= 10 ms.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "formulations/smoothing/smoothing_scenes.hpp"
#include "solvers/registries.hpp"
#include "solvers/smoothing/smoother.hpp"

namespace {

const std::vector<omtscan::SmoothingProblem>& problems() {
  static const std::vector<omtscan::SmoothingProblem> p = [] {
    const omtscan::SmoothingScene scene = omtscan::random_room_scene(7, 10, 200);
    std::vector<omtscan::SmoothingProblem> v;
    for (std::size_t r = 0; r < scene.robots.size(); ++r) v.push_back(scene.problem(r));
    return v;
  }();
  return p;
}

void smooth_all(benchmark::State& state, const std::string& name, const omtscan::ParamSet& params) {
  const auto smoother = omtscan::smoother_registry().create(name, params);
  std::size_t samples = 0;
  for (const auto& p : problems()) samples += p.size();
  double before = 0, after = 0;
  int fallbacks = 0, iterations = 0;
  for (auto _ : state) {
    before = after = 0;
    fallbacks = iterations = 0;
    for (const auto& p : problems()) {
      const omtscan::SmoothingResult r = smoother->smooth(p);
      before += r.energy_before;
      after += r.energy_after;
      fallbacks += r.summary.fallback_from.empty() ? 0 : 1;
      iterations += r.summary.iterations;
      benchmark::DoNotOptimize(r.path.data());
    }
  }
  state.counters["robots"] = static_cast<double>(problems().size());
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["energy_ratio"] = after / before;
  state.counters["fallbacks"] = fallbacks;
  state.counters["iterations_per_robot"] =
      static_cast<double>(iterations) / static_cast<double>(problems().size());
}

void BM_Smooth10Robots_ipopt(benchmark::State& s) {
  smooth_all(s, "ipopt", {});
}
void BM_Smooth10Robots_ipopt_from_route(benchmark::State& s) {
  smooth_all(s, "ipopt", {{"warm_start", std::string("route")}});
}
void BM_Smooth10Robots_ipopt_monotone(benchmark::State& s) {
  smooth_all(s, "ipopt", {{"mu_strategy", std::string("monotone")}, {"mu_init", 1e-4}});
}
void BM_Smooth10Robots_ipopt_one_iteration(benchmark::State& s) {
  smooth_all(s, "ipopt", {{"max_iterations", std::int64_t{1}}});
}
void BM_Smooth10Robots_nlopt(benchmark::State& s) {
  smooth_all(s, "nlopt", {});
}
void BM_Smooth10Robots_cholmod(benchmark::State& s) {
  smooth_all(s, "cholmod", {});
}
void BM_Smooth10Robots_none(benchmark::State& s) {
  smooth_all(s, "none", {});
}

BENCHMARK(BM_Smooth10Robots_ipopt)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Smooth10Robots_ipopt_from_route)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_Smooth10Robots_ipopt_monotone)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Smooth10Robots_ipopt_one_iteration)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Smooth10Robots_nlopt)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Smooth10Robots_cholmod)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Smooth10Robots_none)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
