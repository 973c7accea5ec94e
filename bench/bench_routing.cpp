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
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/rng.hpp"
#include "experiments/tsplib.hpp"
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
