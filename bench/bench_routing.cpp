// Routing benchmarks. First a table over every TSPLIB instance in ../shared/data/tsplib: gap to the
// proven optimum and solve time for christofides, christofides + 2-opt + Or-opt, nearest and
// nearest + polish, with the goals checked; then Google Benchmark timings of pr1002 end to end
// (read + matrix + solve), a 60-task open path and genetic_mtsp / amtsp with 60 tasks and 10
// robots.
//
// Goals: mean gap christofides <= 12%, with polish <= 5%; pr1002 end to end <= 1 s; 60-task open
// path <= 2 ms; genetic_mtsp 60 tasks / 10 robots <= 200 ms at its defaults.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/rng.hpp"
#include "io/tsplib.hpp"
#include "solvers/registries.hpp"
#include "solvers/routing/dispatcher.hpp"
#include "solvers/routing/sequencer.hpp"

namespace {

namespace fs = std::filesystem;
using namespace omtscan;
using Clock = std::chrono::steady_clock;

fs::path tsplib_dir() {
  if (const char* env = std::getenv("OMTSCAN_SHARED_DATA"); env && *env)
    return fs::path(env) / "tsplib";
  return fs::path(OMTSCAN_SHARED_DATA_DEFAULT) / "tsplib";
}

struct Config {
  std::string label;
  std::string backend;
  std::vector<std::string> polish;
};

const std::vector<Config>& table_configs() {
  static const std::vector<Config> c = {{"christofides", "christofides", {}},
                                        {"chr+2opt+oropt", "christofides", {"two_opt", "or_opt"}},
                                        {"nearest", "nearest", {}},
                                        {"nearest+polish", "nearest", {"two_opt", "or_opt"}}};
  return c;
}

std::unique_ptr<Sequencer> make(const Config& c) {
  ParamSet p;
  if (!c.polish.empty()) p.set("polish", c.polish);
  return sequencer_registry().create(c.backend, p);
}

RoutingProblem closed_problem(const TsplibInstance& inst) {
  RoutingProblem p;
  p.end_rule = EndRule::kClosed;
  p.distances = inst.distance_matrix();
  for (int i = 1; i < inst.dimension; ++i) p.tasks.push_back(i);
  return p;
}

// Best of several runs (at least 3, more for fast ones), in milliseconds.
double time_ms(const Sequencer& s, const RoutingProblem& p, RoutingResult& out) {
  double best = 1e300, spent = 0.0;
  for (int run = 0; run < 3 || (spent < 200.0 && run < 50); ++run) {
    const auto t0 = Clock::now();
    out = s.sequence(p);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    best = std::min(best, ms);
    spent += ms;
  }
  return best;
}

void print_tsplib_table() {
  const fs::path dir = tsplib_dir();
  if (!fs::exists(dir / "optima.txt")) {
    fmt::print("TSPLIB data not found at {} (set OMTSCAN_SHARED_DATA); table skipped\n",
               dir.string());
    return;
  }
  const auto optima = read_optima(dir / "optima.txt");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".tsp") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  fmt::print("TSPLIB closed tours: gap to the proven optimum and solve time (best of >= 3 runs)\n");
  fmt::print("{:<10} {:>5}", "instance", "n");
  for (const auto& c : table_configs()) fmt::print(" | {:>15}", c.label);
  fmt::print("\n{:<10} {:>5}", "", "");
  for (std::size_t k = 0; k < table_configs().size(); ++k)
    fmt::print(" | {:>6} {:>8}", "gap%", "ms");
  fmt::print("\n");
  std::vector<double> gap_sum(table_configs().size(), 0.0), ms_sum(table_configs().size(), 0.0);
  int count = 0;
  for (const fs::path& f : files) {
    const TsplibInstance inst = read_tsplib(f);
    if (!optima.count(inst.name)) continue;
    const double opt = optima.at(inst.name);
    const RoutingProblem p = closed_problem(inst);
    fmt::print("{:<10} {:>5}", inst.name, inst.dimension);
    for (std::size_t k = 0; k < table_configs().size(); ++k) {
      const auto s = make(table_configs()[k]);
      RoutingResult r;
      const double ms = time_ms(*s, p, r);
      const double gap = 100.0 * (r.length - opt) / opt;
      gap_sum[k] += gap;
      ms_sum[k] += ms;
      fmt::print(" | {:>6.2f} {:>8.2f}", gap, ms);
    }
    fmt::print("\n");
    ++count;
  }
  if (count == 0) return;
  fmt::print("{:<10} {:>5}", "mean", count);
  for (std::size_t k = 0; k < table_configs().size(); ++k)
    fmt::print(" | {:>6.2f} {:>8.2f}", gap_sum[k] / count, ms_sum[k] / count);
  fmt::print("\n");
  const double chr = gap_sum[0] / count, pol = gap_sum[1] / count;
  fmt::print("goal: mean gap christofides <= 12%: {:.2f}% {}\n", chr,
             chr <= 12.0 ? "MET" : "MISSED");
  fmt::print("goal: mean gap christofides + polish <= 5%: {:.2f}% {}\n\n", pol,
             pol <= 5.0 ? "MET" : "MISSED");
}

// The exact open path from node 0 through all others with a free end (Held-Karp), for the small
// instances the planner hands each robot.
double held_karp_open(const DistanceMatrix& d) {
  const int n = static_cast<int>(d.size()) - 1;  // tasks 1..n
  const std::size_t full = (std::size_t{1} << n) - 1;
  std::vector<double> dp((full + 1) * static_cast<std::size_t>(n), 1e300);
  auto at = [&](std::size_t mask, int j) -> double& { return dp[mask * n + j]; };
  for (int j = 0; j < n; ++j) at(std::size_t{1} << j, j) = d(0, j + 1);
  for (std::size_t mask = 1; mask <= full; ++mask) {
    for (int j = 0; j < n; ++j) {
      if (!(mask >> j & 1) || at(mask, j) >= 1e299) continue;
      for (int k = 0; k < n; ++k) {
        if (mask >> k & 1) continue;
        double& next = at(mask | std::size_t{1} << k, k);
        next = std::min(next, at(mask, j) + d(j + 1, k + 1));
      }
    }
  }
  double best = 1e300;
  for (int j = 0; j < n; ++j) best = std::min(best, at(full, j));
  return best;
}

// Open paths of the sizes one robot gets per interval (kappa = 6: about 6 tasks), with a free end,
// against the exact optimum: whether the TSP order (the full method) beats nearest-first (NoTSP) at
// these sizes. Two layouts: tasks over the whole 20 x 20 m floor with the robot anywhere, and one
// compact 6 x 6 m cluster with the robot 3-8 m outside it (what the OMT assignment hands out).
void print_open_path_table() {
  struct Case {
    std::string label, backend, variant;
    std::vector<std::string> polish;
  };
  const std::vector<Case> cases = {
      {"chr paper", "christofides", "paper", {}},
      {"chr hoogeveen", "christofides", "hoogeveen", {}},
      {"chr paper+pol", "christofides", "paper", {"two_opt", "or_opt"}},
      {"nearest", "nearest", "", {}},
      {"nearest+pol", "nearest", "", {"two_opt", "or_opt"}}};
  std::vector<std::unique_ptr<Sequencer>> seqs;
  for (const auto& c : cases) {
    ParamSet p;
    if (!c.variant.empty()) p.set("variant", c.variant);
    if (!c.polish.empty()) p.set("polish", c.polish);
    seqs.push_back(sequencer_registry().create(c.backend, p));
  }
  constexpr int kInstances = 300;
  fmt::print(
      "\nOpen paths from the robot, free end: mean gap to the exact optimum (Held-Karp), %, "
      "{} instances per row (seed 11)\n{:<8} {:>5}",
      kInstances, "layout", "tasks");
  for (const auto& c : cases) fmt::print(" | {:>13}", c.label);
  fmt::print("\n");
  Rng rng(11);
  for (const std::string layout : {"floor", "cluster"}) {
    for (int m : {4, 6, 8, 10, 12}) {
      std::vector<double> gap(cases.size(), 0.0);
      for (int inst = 0; inst < kInstances; ++inst) {
        std::vector<Point2> pts;
        if (layout == "floor") {
          for (int i = 0; i <= m; ++i)
            pts.push_back({rng.uniform(0.0, 20.0), rng.uniform(0.0, 20.0)});
        } else {
          const double a = rng.uniform(0.0, 6.283185307179586), r = rng.uniform(6.0, 11.0);
          pts.push_back({3.0 + r * std::cos(a), 3.0 + r * std::sin(a)});
          for (int i = 0; i < m; ++i) pts.push_back({rng.uniform(0.0, 6.0), rng.uniform(0.0, 6.0)});
        }
        RoutingProblem p;
        p.distances = DistanceMatrix::euclidean(pts);
        for (int i = 1; i <= m; ++i) p.tasks.push_back(i);
        const double opt = held_karp_open(p.distances);
        for (std::size_t k = 0; k < cases.size(); ++k)
          gap[k] += 100.0 * (seqs[k]->sequence(p).length - opt) / opt;
      }
      fmt::print("{:<8} {:>5}", layout, m);
      for (double g : gap) fmt::print(" | {:>13.2f}", g / kInstances);
      fmt::print("\n");
    }
  }
}

// A robot and `tasks` task views scattered over a 20 x 20 m floor (the planner's scale).
RoutingProblem open_path_problem(int tasks, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Point2> pts;
  for (int i = 0; i <= tasks; ++i) pts.push_back({rng.uniform(0.0, 20.0), rng.uniform(0.0, 20.0)});
  RoutingProblem p;
  p.distances = DistanceMatrix::euclidean(pts);
  for (int i = 1; i <= tasks; ++i) p.tasks.push_back(i);
  return p;
}

MultiRoutingProblem multi_problem(int robots, int tasks, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Point2> pts;
  MultiRoutingProblem p;
  for (int r = 0; r < robots; ++r) {  // robots start close together, as in the paper
    pts.push_back({10.0 + rng.uniform(-1.0, 1.0), 10.0 + rng.uniform(-1.0, 1.0)});
    p.robot_starts.push_back(r);
  }
  for (int t = 0; t < tasks; ++t) {
    pts.push_back({rng.uniform(0.0, 20.0), rng.uniform(0.0, 20.0)});
    p.tasks.push_back(robots + t);
    p.task_positions.push_back(pts.back());
  }
  p.distances = DistanceMatrix::euclidean(pts);
  return p;
}

void BM_Pr1002EndToEnd(benchmark::State& state, std::vector<std::string> polish) {
  const fs::path file = tsplib_dir() / "pr1002.tsp";
  if (!fs::exists(file)) {
    state.SkipWithError("pr1002.tsp not found (set OMTSCAN_SHARED_DATA)");
    return;
  }
  ParamSet params;
  if (!polish.empty()) params.set("polish", polish);
  const auto seq = sequencer_registry().create("christofides", params);
  double length = 0.0;
  for (auto _ : state) {
    const TsplibInstance inst = read_tsplib(file);
    const RoutingResult r = seq->sequence(closed_problem(inst));
    length = r.length;
    benchmark::DoNotOptimize(std::as_const(length));
  }
  state.counters["gap_pct"] = 100.0 * (length - 259045.0) / 259045.0;
}
BENCHMARK_CAPTURE(BM_Pr1002EndToEnd, christofides, std::vector<std::string>{})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Pr1002EndToEnd, christofides_2opt_oropt,
                  std::vector<std::string>{"two_opt", "or_opt"})
    ->Unit(benchmark::kMillisecond);

void BM_OpenPath60(benchmark::State& state, std::string variant, std::vector<std::string> polish) {
  ParamSet params{{"variant", variant}};
  if (!polish.empty()) params.set("polish", polish);
  const auto seq = sequencer_registry().create("christofides", params);
  const RoutingProblem p = open_path_problem(60, 7);
  double length = 0.0;
  for (auto _ : state) {
    length = seq->sequence(p).length;
    benchmark::DoNotOptimize(std::as_const(length));
  }
  state.counters["length_m"] = length;
}
BENCHMARK_CAPTURE(BM_OpenPath60, paper, std::string("paper"), std::vector<std::string>{})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OpenPath60, hoogeveen, std::string("hoogeveen"), std::vector<std::string>{})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OpenPath60, paper_2opt_oropt, std::string("paper"),
                  std::vector<std::string>{"two_opt", "or_opt"})
    ->Unit(benchmark::kMicrosecond);

void BM_OpenPath60Nearest(benchmark::State& state) {
  const auto seq = sequencer_registry().create("nearest");
  const RoutingProblem p = open_path_problem(60, 7);
  double length = 0.0;
  for (auto _ : state) {
    length = seq->sequence(p).length;
    benchmark::DoNotOptimize(std::as_const(length));
  }
  state.counters["length_m"] = length;
}
BENCHMARK(BM_OpenPath60Nearest)->Unit(benchmark::kMicrosecond);

void BM_Dispatch60x10(benchmark::State& state, std::string backend) {
  const auto disp = dispatcher_registry().create(backend);
  const MultiRoutingProblem p = multi_problem(10, 60, 3);
  DispatchResult r;
  for (auto _ : state) {
    r = disp->dispatch(p);
    benchmark::DoNotOptimize(std::as_const(r));
  }
  state.counters["total_m"] = r.total_length;
  state.counters["makespan_m"] = r.makespan;
  state.counters["iterations"] = r.summary.iterations;
}
BENCHMARK_CAPTURE(BM_Dispatch60x10, genetic_mtsp, std::string("genetic_mtsp"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Dispatch60x10, amtsp, std::string("amtsp"))->Unit(benchmark::kMillisecond);

}  // namespace

// Note: DoNotOptimize is always given a const reference: with the non-const overload of Debian 12's
// Google Benchmark 1.7.1 ("+m,r" asm constraint) GCC 12 handed back corrupted doubles here.
int main(int argc, char** argv) {
  print_tsplib_table();
  print_open_path_table();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  fmt::print(
      "\ngoals: pr1002 end to end <= 1 s; 60-task open path <= 2 ms; genetic_mtsp 60 tasks / 10 "
      "robots "
      "<= 200 ms (compare the rows above)\n");
  return 0;
}
