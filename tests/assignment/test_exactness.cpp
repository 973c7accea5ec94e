// Brute force over all assignments of small instances (<= 8 tasks, <= 3 robots):
//  - the OMT optimum, over partitions (every task to a robot) and over assignments that may leave
//    tasks out; how often and how far the heuristics miss it is printed (asserting only sanity);
//  - the linear transportation problem of min_cost_flow, whose optimum must match exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "solvers/assignment/min_cost_flow.hpp"
#include "solvers/assignment/transport.hpp"
#include "solvers/registries.hpp"
#include "tests/assignment/scenes.hpp"

namespace omtscan {
namespace {

using test::Scene;

// A 4 x 3 m room with a pillar; robots and tasks random.
Scene small_instance(std::uint64_t seed, int robots, int tasks, bool mixed_speeds) {
  TraversableGrid g = test::open_room(4.0, 3.0);
  test::block(g, 1.8, 1.0, 2.2, 2.0);
  Scene s(std::move(g));
  Rng rng(seed);
  for (int r = 0; r < robots; ++r) {
    const Point2 p = test::random_free_point(s.grid(), rng);
    s.robot(p.x, p.y, mixed_speeds ? (r == 0 ? 0.6 : 0.3) : 0.3);
  }
  // Tasks uniformly at random on free cells.
  for (int t = 0; t < tasks; ++t) {
    const Point2 p = test::random_free_point(s.grid(), rng);
    s.task(p.x, p.y);
  }
  return s;
}

struct Optimum {
  double value = kUnreachable;
  std::vector<int> labels;
};

// Enumerates every labelling (robot per task, or -1 if allowed). The objective is a sum of
// per-robot terms, so each robot's cost of every subset is computed once.
Optimum brute_force(const AssignmentGeodesics& geo, bool allow_unassigned) {
  const int R = static_cast<int>(geo.robots()), K = static_cast<int>(geo.tasks());
  const std::size_t subsets = std::size_t{1} << K;
  std::vector<double> cost(static_cast<std::size_t>(R) * subsets);
  for (int r = 0; r < R; ++r) {
    for (std::size_t m = 0; m < subsets; ++m) {
      std::vector<int> labels(static_cast<std::size_t>(K), -1);
      for (int t = 0; t < K; ++t)
        if (m >> t & 1) labels[static_cast<std::size_t>(t)] = r;
      cost[static_cast<std::size_t>(r) * subsets + m] =
          evaluate_objective(geo, Assignment::from_labels(labels, geo.robots()))
              .per_robot[static_cast<std::size_t>(r)];
    }
  }
  const int base = allow_unassigned ? R + 1 : R;
  std::vector<int> digit(static_cast<std::size_t>(K), 0);
  Optimum best;
  while (true) {
    std::vector<std::size_t> mask(static_cast<std::size_t>(R), 0);
    for (int t = 0; t < K; ++t) {
      const int d = digit[static_cast<std::size_t>(t)];
      if (d < R) mask[static_cast<std::size_t>(d)] |= std::size_t{1} << t;
    }
    double v = 0.0;
    for (int r = 0; r < R; ++r)
      v += cost[static_cast<std::size_t>(r) * subsets + mask[static_cast<std::size_t>(r)]];
    if (v < best.value) {
      best.value = v;
      best.labels.assign(digit.begin(), digit.end());
      for (int& l : best.labels)
        if (l == R) l = -1;
    }
    int t = 0;
    while (t < K && ++digit[static_cast<std::size_t>(t)] == base)
      digit[static_cast<std::size_t>(t++)] = 0;
    if (t == K) break;
  }
  return best;
}

struct Miss {
  int instances = 0, optimal = 0, partial = 0;
  double sum_gap = 0.0, max_gap = 0.0;
};

TEST(Exactness, HeuristicsAgainstBruteForceOptimum) {
  struct Variant {
    std::string label, backend;
    ParamSet params;
  };
  const std::vector<Variant> variants{
      {"lloyd_capacity", "lloyd_capacity", {}},
      {"lloyd_capacity norefine", "lloyd_capacity", {{"refine", false}}},
      {"lloyd_capacity time", "lloyd_capacity", {{"strategy", std::string("time")}}},
      {"power_diagram", "power_diagram", {}},
      {"min_cost_flow", "min_cost_flow", {}},
  };
  std::map<std::string, Miss> miss;
  int instances = 0;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    const int robots = 1 + static_cast<int>(seed % 3);
    const int tasks = 3 + static_cast<int>(seed % 6);  // 3..8
    Scene s = small_instance(seed, robots, tasks, seed % 4 == 0);
    const AssignmentGeodesics geo(s.problem);
    const Optimum partition = brute_force(geo, false);
    const Optimum any = brute_force(geo, true);
    ASSERT_TRUE(std::isfinite(partition.value));
    ASSERT_LE(any.value, partition.value + 1e-12);
    // The separable sum the brute force uses is the evaluator's total.
    ASSERT_NEAR(
        evaluate_objective(geo, Assignment::from_labels(partition.labels, geo.robots())).total(),
        partition.value, 1e-9);
    ++instances;
    for (const Variant& v : variants) {
      const AssignmentResult r = assigner_registry().create(v.backend, v.params)->assign(s.problem);
      ASSERT_TRUE(r.summary.usable()) << r.summary.brief();
      // Compare in the space the result lies in.
      const bool partial = !r.assignment.unassigned.empty();
      const double opt = partial ? any.value : partition.value;
      const double got = r.objective.total();
      ASSERT_GE(got, opt - 1e-9) << v.label << " beat the brute-force optimum, seed " << seed;
      const double gap = (got - opt) / std::max(opt, 1e-9);
      Miss& m = miss[v.label];
      ++m.instances;
      m.partial += partial ? 1 : 0;
      if (gap <= 1e-9) ++m.optimal;
      m.sum_gap += gap;
      m.max_gap = std::max(m.max_gap, gap);
    }
  }
  std::printf(
      "\n  OMT objective vs brute force over %d instances (<= 8 tasks, <= 3 robots; 1 in 4 with\n"
      "  speeds 0.6/0.3). A result that assigns every task is compared with the best partition;\n"
      "  one that leaves tasks out with the best assignment that may leave any task out.\n",
      instances);
  std::printf("  %-26s %8s %10s %10s %14s\n", "back-end", "optimal", "mean gap", "max gap",
              "left tasks out");
  for (const auto& [label, m] : miss) {
    std::printf("  %-26s %3d/%-4d %9.1f%% %9.1f%% %8d/%d\n", label.c_str(), m.optimal, m.instances,
                100.0 * m.sum_gap / m.instances, 100.0 * m.max_gap, m.partial, m.instances);
  }
  // Loose sanity only: the heuristics are near the optimum on average.
  for (const auto& [label, m] : miss) {
    EXPECT_LT(m.sum_gap / m.instances, 1.0) << label;
    EXPECT_GT(m.optimal, 0) << label << " never optimal";
  }
}

// min_cost_flow solves its linear problem exactly: equal to brute force, always.
double brute_force_transport(const TransportProblem& p) {
  std::vector<int> digit(static_cast<std::size_t>(p.tasks), -1);
  double best = kUnreachable;
  while (true) {
    best = std::min(best, transport_cost(p, digit));
    int t = 0;
    while (t < p.tasks && ++digit[static_cast<std::size_t>(t)] == p.robots)
      digit[static_cast<std::size_t>(t++)] = -1;
    if (t == p.tasks) break;
  }
  return best;
}

TEST(Exactness, MinCostFlowEqualsBruteForceOnItsLinearProblem) {
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    const int robots = 1 + static_cast<int>(seed % 3);
    const int tasks = 3 + static_cast<int>(seed % 6);
    Scene s = small_instance(100 + seed, robots, tasks, seed % 3 == 0);
    const AssignmentGeodesics geo(s.problem);
    const TransportProblem tp = assignment_transport_problem(geo);
    const double want = brute_force_transport(tp);
    const TransportSolution sol = solve_transport(tp);
    ASSERT_TRUE(sol.optimal);
    EXPECT_NEAR(sol.cost, want, 1e-5 * tasks) << "seed " << seed;
    const AssignmentResult r = assigner_registry()
                                   .create("min_cost_flow", {{"cost", std::string("robot")}})
                                   ->assign(s.problem);
    ASSERT_TRUE(r.linear_optimum.has_value());
    EXPECT_NEAR(*r.linear_optimum, want, 1e-5 * tasks) << "seed " << seed;
    EXPECT_EQ(r.assignment.labels(geo.tasks()), sol.robot_of_task);
  }
}

TEST(Exactness, TransportEqualsBruteForceOnRandomMatrices) {
  // Forbidden pairs, zero capacities, and cheap unassigned costs (so leaving tasks out can pay).
  Rng rng(11);
  for (int k = 0; k < 60; ++k) {
    TransportProblem p;
    p.robots = static_cast<int>(rng.integer(1, 3));
    p.tasks = static_cast<int>(rng.integer(0, 7));
    for (int i = 0; i < p.robots * p.tasks; ++i)
      p.cost.push_back(rng.bernoulli(0.2) ? kUnreachable : rng.uniform(0.0, 10.0));
    for (int r = 0; r < p.robots; ++r) p.capacity.push_back(static_cast<int>(rng.integer(0, 4)));
    p.unassigned_cost = rng.bernoulli(0.5) ? -1.0 : rng.uniform(0.0, 8.0);
    const double want = brute_force_transport(p);
    const TransportSolution sol = solve_transport(p);
    ASSERT_TRUE(sol.optimal);
    EXPECT_NEAR(sol.cost, want, 1e-5 * (p.tasks + 1)) << "case " << k;
    EXPECT_NEAR(transport_cost(p, sol.robot_of_task), sol.cost, 1e-12);
  }
}

}  // namespace
}  // namespace omtscan
