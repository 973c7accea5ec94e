// Reusable checks and ground truth for routing tests: route/dispatch invariants written
// independently of the formulation's own check_route, brute-force optima for small instances,
// instance makers.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <vector>

#include "core/rng.hpp"
#include "formulations/grid/geodesic.hpp"
#include "formulations/routing/multi_routing_problem.hpp"
#include "formulations/routing/routing_problem.hpp"
#include "solvers/routing/dispatcher.hpp"
#include "solvers/routing/sequencer.hpp"

namespace omtscan::test {

inline double path_length(const DistanceMatrix& d, const std::vector<int>& order, bool closed) {
  double len = 0.0;
  for (std::size_t k = 1; k < order.size(); ++k) len += d(order[k - 1], order[k]);
  if (closed && order.size() > 1) len += d(order.back(), order.front());
  return len;
}

/// The result is usable and its order visits the start first, every task exactly once, nothing
/// else, the fixed end last; its length is the length of that order.
inline void ExpectValidRoute(const RoutingProblem& p, const RoutingResult& r) {
  ASSERT_TRUE(r.summary.usable()) << r.summary.brief();
  EXPECT_FALSE(r.summary.backend.empty());
  ASSERT_EQ(r.order.size(), p.tasks.size() + 1) << "every task once plus the start";
  EXPECT_EQ(r.order.front(), p.start) << "route must start at the robot";
  std::multiset<int> want(p.tasks.begin(), p.tasks.end());
  std::multiset<int> got(r.order.begin() + 1, r.order.end());
  EXPECT_EQ(got, want) << "tasks visited differ from the tasks given";
  if (p.end_rule == EndRule::kFixed) {
    EXPECT_EQ(r.order.back(), p.end) << "fixed end must come last";
  }
  const double len = path_length(p.distances, r.order, p.end_rule == EndRule::kClosed);
  EXPECT_NEAR(r.length, len, 1e-9 * std::max(1.0, len));
}

/// One route per robot starting at it; together the routes visit every task exactly once.
inline void ExpectValidDispatch(const MultiRoutingProblem& p, const DispatchResult& r) {
  ASSERT_TRUE(r.summary.usable()) << r.summary.brief();
  ASSERT_EQ(r.routes.size(), p.robot_starts.size());
  ASSERT_EQ(r.lengths.size(), p.robot_starts.size());
  std::multiset<int> visited;
  double total = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < r.routes.size(); ++i) {
    ASSERT_FALSE(r.routes[i].empty()) << "route " << i;
    EXPECT_EQ(r.routes[i].front(), p.robot_starts[i])
        << "route " << i << " must start at its robot";
    visited.insert(r.routes[i].begin() + 1, r.routes[i].end());
    const double len = path_length(p.distances, r.routes[i], false);
    EXPECT_NEAR(r.lengths[i], len, 1e-9 * std::max(1.0, len)) << "route " << i;
    total += len;
    worst = std::max(worst, len);
  }
  EXPECT_EQ(visited, std::multiset<int>(p.tasks.begin(), p.tasks.end()))
      << "tasks must be partitioned";
  EXPECT_NEAR(r.total_length, total, 1e-9 * std::max(1.0, total));
  EXPECT_NEAR(r.makespan, worst, 1e-9 * std::max(1.0, worst));
}

/// The optimal route length by enumeration (tasks <= 9 or so).
inline double brute_force_optimum(const RoutingProblem& p) {
  std::vector<int> free_tasks;
  for (int t : p.tasks) {
    if (!(p.end_rule == EndRule::kFixed && t == p.end)) free_tasks.push_back(t);
  }
  std::sort(free_tasks.begin(), free_tasks.end());
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> order;
  do {
    order.assign(1, p.start);
    order.insert(order.end(), free_tasks.begin(), free_tasks.end());
    if (p.end_rule == EndRule::kFixed) order.push_back(p.end);
    best = std::min(best, path_length(p.distances, order, p.end_rule == EndRule::kClosed));
  } while (std::next_permutation(free_tasks.begin(), free_tasks.end()));
  return best;
}

inline std::vector<Point2> random_points(Rng& rng, int n, double size = 10.0) {
  std::vector<Point2> pts;
  for (int i = 0; i < n; ++i) pts.push_back({rng.uniform(0.0, size), rng.uniform(0.0, size)});
  return pts;
}

/// Node 0 is the robot, nodes 1..n are the tasks.
inline RoutingProblem make_problem(const DistanceMatrix& d, EndRule rule, int end = -1) {
  RoutingProblem p;
  p.start = 0;
  for (int i = 1; i < static_cast<int>(d.size()); ++i) p.tasks.push_back(i);
  p.end_rule = rule;
  p.end = end;
  p.distances = d;
  return p;
}

/// A 6 x 4 m room (0.1 m cells) with two walls that force detours.
inline TraversableGrid walled_grid() {
  TraversableGrid g(GridGeometry{{0.0, 0.0}, 0.1, 60, 40}, 1);
  for (int y = 0; y < 30; ++y) g[Cell{20, y}] = 0;
  for (int y = 10; y < 40; ++y) g[Cell{40, y}] = 0;
  return g;
}

/// n random free cell centres of walled_grid().
inline std::vector<Point2> random_free_points(Rng& rng, const TraversableGrid& g, int n) {
  std::vector<Point2> pts;
  while (static_cast<int>(pts.size()) < n) {
    const Cell c{static_cast<int>(rng.integer(0, g.width() - 1)),
                 static_cast<int>(rng.integer(0, g.height() - 1))};
    if (g[c]) pts.push_back(g.geometry().cell_center(c));
  }
  return pts;
}

}  // namespace omtscan::test
