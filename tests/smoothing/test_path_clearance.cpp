// Grid traversal of segments and the clearance repair every smoother's output goes through.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/rng.hpp"
#include "formulations/smoothing/path_clearance.hpp"
#include "formulations/smoothing/smoothing_scenes.hpp"
#include "tests/smoothing/smoothing_checks.hpp"

namespace omtscan {
namespace {

TEST(SegmentCells, ContainsEveryCellADenseSamplingFinds) {
  Rng rng(4);
  const GridGeometry g{{-0.3, 0.2}, 0.1, 40, 40};
  for (int trial = 0; trial < 300; ++trial) {
    const Point2 a{rng.uniform(-0.2, 3.5), rng.uniform(0.3, 4.0)};
    const Point2 b = trial % 3 == 0 ? a + Point2{0.3, 0.3}
                                    : Point2{rng.uniform(-0.2, 3.5), rng.uniform(0.3, 4.0)};
    std::set<std::pair<int, int>> visited;
    for_each_cell_on_segment(g, a, b, [&](Cell c) {
      visited.insert({c.ix, c.iy});
      return true;
    });
    for (int k = 0; k <= 2000; ++k) {
      const Cell c = g.world_to_cell(a + (b - a) * (k / 2000.0));
      EXPECT_TRUE(visited.count({c.ix, c.iy}))
          << "trial " << trial << " misses (" << c.ix << ", " << c.iy << ")";
    }
    // And no far-away cell: each visited cell lies within one cell diagonal of the segment.
    for (const auto& [x, y] : visited) {
      const Point2 c = g.cell_center({x, y});
      const Point2 d = b - a;
      const double u =
          d.squared_norm() > 0 ? std::clamp((c - a).dot(d) / d.squared_norm(), 0.0, 1.0) : 0.0;
      EXPECT_LE(distance(c, a + d * u), 0.1 * 0.7072);
    }
  }
}

TEST(SegmentCells, StopsWhenTheVisitorSaysSo) {
  const GridGeometry g{{0, 0}, 0.1, 20, 20};
  int count = 0;
  EXPECT_FALSE(
      for_each_cell_on_segment(g, {0.05, 0.05}, {1.55, 0.05}, [&](Cell) { return ++count < 3; }));
  EXPECT_EQ(count, 3);
}

TEST(ClearanceChecker, RawRouteIsAlwaysAllowed) {
  const SmoothingScene scene = two_boxes_scene();
  SmoothingProblem p = scene.problem();
  p.clearance = 0.6;  // far more than the gap allows: only the route's own cells save it
  const ClearanceChecker checker(*p.eta, p.clearance, p.polyline);
  EXPECT_TRUE(checker.path_allowed(p.polyline));
  EXPECT_FALSE(test::StrictlyClear(p, p.polyline));
}

TEST(EnforceClearance, PullsAPathThroughAnObstacleBackToSafety) {
  const SmoothingScene scene = corridor_turn_scene();
  const SmoothingProblem p = scene.problem();
  const ClearanceChecker checker(*p.eta, p.clearance, p.polyline, p.traversable.get());
  // A straight line from start to goal (through the solid block inside the L), sampled like the
  // route.
  std::vector<Point2> path(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    path[i] = p.polyline.front() +
              (p.polyline.back() - p.polyline.front()) * (double(i) / (p.size() - 1));
  }
  ASSERT_FALSE(checker.path_allowed(path));
  const std::size_t moved = enforce_clearance(checker, p.polyline, path);
  EXPECT_GT(moved, 0u);
  EXPECT_TRUE(checker.path_allowed(path));
  EXPECT_TRUE(test::StrictlyClear(p, path));
  // Samples far from the box are left alone.
  EXPECT_EQ(path.front(), p.polyline.front());
}

TEST(EnforceClearance, LeavesASafePathUntouched) {
  const SmoothingProblem p = open_room_scene().problem();
  const ClearanceChecker checker(*p.eta, p.clearance, p.polyline);
  std::vector<Point2> path = p.polyline;
  for (std::size_t i = 1; i < path.size(); ++i) path[i] += Point2{0.01, -0.01};
  const std::vector<Point2> before = path;
  ASSERT_TRUE(checker.path_allowed(path));
  EXPECT_EQ(enforce_clearance(checker, p.polyline, path), 0u);
  EXPECT_EQ(path, before);
}

}  // namespace
}  // namespace omtscan
