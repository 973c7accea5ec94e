// The routing the method presets resolve to, on instances of the size one robot gets per planning
// interval (3-8 task views in a compact cluster, the robot a few metres outside it), against the
// exact optimum. The full method's TSP order must beat nearest-first (NoTSP) there: the paper's
// Christofides rule alone does not (about 3-7 % above the optimum at 4-6 tasks against
// nearest-first's 1-3 %, bench_routing), which is why `full` polishes its paths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/rng.hpp"
#include "run/run_spec.hpp"
#include "scanner/loop/run_config.hpp"
#include "solvers/registries.hpp"
#include "tests/support/routing_checks.hpp"

namespace omtscan {
namespace {

ResolvedConfig preset(const std::string& method) {
  const RunSpec spec{method, "builtin:empty_square", 3, 1, {}, {}};
  return resolve_run_config(spec, run_config_schema(), {std::filesystem::path(OMTSCAN_CONFIG_DIR)});
}

std::unique_ptr<Sequencer> routing_of(const ResolvedConfig& cfg) {
  const ResolvedSection& s = cfg.section("routing");
  return sequencer_registry().create(s.backend, s.params);
}

// A robot 6-11 m from the centre of a 6 x 6 m cluster of `tasks` views.
RoutingProblem cluster_problem(Rng& rng, int tasks) {
  std::vector<Point2> pts;
  const double a = rng.uniform(0.0, 2.0 * kPi), r = rng.uniform(6.0, 11.0);
  pts.push_back({3.0 + r * std::cos(a), 3.0 + r * std::sin(a)});
  for (int i = 0; i < tasks; ++i) pts.push_back({rng.uniform(0.0, 6.0), rng.uniform(0.0, 6.0)});
  return test::make_problem(DistanceMatrix::euclidean(pts), EndRule::kFree);
}

struct Gaps {
  double mean_pct = 0.0, worst_pct = 0.0, mean_length = 0.0;
};

Gaps gaps_over_clusters(const Sequencer& seq, std::uint64_t seed) {
  Rng rng(seed);
  Gaps g;
  constexpr int kPerSize = 40;
  int n = 0;
  for (int tasks = 3; tasks <= 8; ++tasks) {
    for (int i = 0; i < kPerSize; ++i, ++n) {
      const RoutingProblem p = cluster_problem(rng, tasks);
      const RoutingResult r = seq.sequence(p);
      test::ExpectValidRoute(p, r);
      const double opt = test::brute_force_optimum(p);
      const double gap = 100.0 * (r.length - opt) / opt;
      g.mean_pct += gap;
      g.worst_pct = std::max(g.worst_pct, gap);
      g.mean_length += r.length;
    }
  }
  g.mean_pct /= n;
  g.mean_length /= n;
  return g;
}

TEST(PresetRouting, FullOrdersThePlannersSmallRoutesNearlyOptimally) {
  const auto full = routing_of(preset("full"));
  const auto nearest = routing_of(preset("no_tsp"));
  const Gaps f = gaps_over_clusters(*full, 5), n = gaps_over_clusters(*nearest, 5);
  RecordProperty("full_mean_gap_pct", std::to_string(f.mean_pct));
  RecordProperty("no_tsp_mean_gap_pct", std::to_string(n.mean_pct));
  EXPECT_LT(f.mean_pct, 0.5) << "full's routing is not near the optimum on 3-8 tasks";
  EXPECT_LT(f.worst_pct, 10.0);
  EXPECT_LT(f.mean_length, n.mean_length) << "the TSP order must beat nearest-first (NoTSP)";
  EXPECT_GT(n.mean_pct, f.mean_pct + 0.5) << "NoTSP stays an ablation: nearest-first, unpolished";
}

TEST(PresetRouting, TheAblationsKeepTheirOwnRouting) {
  const ResolvedConfig full = preset("full"), no_tsp = preset("no_tsp");
  EXPECT_EQ(full.section("routing").backend, "christofides");
  EXPECT_EQ(full.params("routing").get_string("variant"), "paper");
  EXPECT_EQ(full.params("routing").get_list("polish"),
            (std::vector<std::string>{"two_opt", "or_opt"}));
  EXPECT_EQ(no_tsp.section("routing").backend, "nearest");
  EXPECT_TRUE(no_tsp.params("routing").get_list("polish").empty());
  for (const std::string m : {"no_tv", "no_lloyd", "no_refine", "no_po", "ub"}) {
    EXPECT_EQ(preset(m).section("routing"), full.section("routing")) << m;
  }
}

}  // namespace
}  // namespace omtscan
