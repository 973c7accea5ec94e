#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "core/error.hpp"
#include "formulations/grid/geodesic.hpp"

namespace omtscan {
namespace {

Cell C(int x, int y) {
  return {x, y};
}
Point2 P(double x, double y) {
  return {x, y};
}

// 20 x 20 cells of 0.1 m with a wall at ix = 10 from iy = 0 to 14 (a gap above).
TraversableGrid wall_grid() {
  TraversableGrid g(GridGeometry{{0, 0}, 0.1, 20, 20}, 1);
  for (int y = 0; y < 15; ++y) g[Cell{10, y}] = 0;
  return g;
}

TEST(Geodesic, OpenGridDistanceIsOctile) {
  TraversableGrid g(GridGeometry{{0, 0}, 0.1, 30, 30}, 1);
  const Cell src[] = {{0, 0}};
  const GeodesicField f = geodesic_field(g, src);
  EXPECT_NEAR(f.distance[C(10, 0)], 1.0, 1e-9);
  EXPECT_NEAR(f.distance[C(10, 10)], 10 * 0.1 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(f.distance[C(10, 4)], 0.1 * (6 + 4 * std::sqrt(2.0)), 1e-9);
}

// The one-source distances (bucket queue) equal the heap Dijkstra's bit for bit: on random grids
// with walls, blocked cells and cell costs from 1 to 255, at several resolutions, from every kind
// of source (blocked sources give an all-unreachable field).
TEST(Geodesic, OneSourceDistanceEqualsTheFieldBitForBit) {
  std::mt19937 rng(20261223);
  for (int trial = 0; trial < 60; ++trial) {
    const double res = std::array{0.05, 0.1, 0.137, 0.25}[trial % 4];
    const int w = 5 + static_cast<int>(rng() % 60), h = 5 + static_cast<int>(rng() % 60);
    TraversableGrid g(GridGeometry{{-1.3, 2.1}, res, w, h}, 1);
    const int max_cost = std::array{1, 3, 40, 255}[(trial / 4) % 4];
    for (auto& c : g.data()) {
      const unsigned r = rng() % 100;
      c = r < 20 ? 0 : static_cast<std::uint8_t>(1 + rng() % static_cast<unsigned>(max_cost));
    }
    for (int k = 0; k < 3; ++k) {
      const Cell src{static_cast<int>(rng() % static_cast<unsigned>(w)),
                     static_cast<int>(rng() % static_cast<unsigned>(h))};
      const Cell sources[1] = {src};
      const Grid2D<double> expected = geodesic_field(g, sources).distance;
      const Grid2D<double> got = geodesic_distance(g, src);
      ASSERT_EQ(got.size(), expected.size());
      for (std::size_t i = 0; i < got.size(); ++i)
        ASSERT_EQ(got[i], expected[i]) << "trial " << trial << " source " << k << " cell " << i;
    }
  }
}

TEST(Geodesic, GoesAroundAWall) {
  const TraversableGrid g = wall_grid();
  const Cell src[] = {{5, 0}};
  const GeodesicField f = geodesic_field(g, src);
  // The path must pass the gap above the wall; Euclidean via the wall end bounds it below.
  const double d = f.distance[Cell{15, 0}];
  const double straight = 1.0;                    // through the wall
  const double lower = 2 * std::hypot(0.5, 1.5);  // Euclidean via the wall's end point
  EXPECT_GT(d, straight);
  EXPECT_GE(d, lower - 1e-9);
  EXPECT_LE(d, lower * 1.12);  // octile, no corner cutting: within ~12% of Euclidean
  EXPECT_TRUE(std::isinf(f.distance[C(10, 5)]));  // wall cells are unreachable
}

TEST(Geodesic, HandComputedAroundAnObstacle) {
  // 5 x 3 open grid (1 m cells) with the middle of the centre column blocked.
  TraversableGrid g(GridGeometry{{0, 0}, 1.0, 5, 3}, 1);
  g[Cell{2, 1}] = 0;
  const Cell src[] = {{0, 1}};
  const GeodesicField f = geodesic_field(g, src);
  // (0,1) -> (1,0) diagonal, -> (2,0) straight, -> (3,0) straight? (3,1) is reached by a diagonal
  // from (2,0): corner (3,0)/(2,1): (2,1) is blocked, so no; (2,0)->(3,0)->(4,1) diagonal needs
  // (4,0) and (3,1) open: yes. Total to (4,1) = sqrt2 + 1 + 1 + sqrt2.
  EXPECT_NEAR(f.distance[C(4, 1)], 2 + 2 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(f.distance[C(3, 1)], 3 + std::sqrt(2.0), 1e-9);
}

TEST(Geodesic, MultiSourceLabelsNearest) {
  TraversableGrid g(GridGeometry{{0, 0}, 0.1, 21, 5}, 1);
  const Cell src[] = {{0, 2}, {20, 2}};
  const GeodesicField f = geodesic_field(g, src);
  EXPECT_EQ(f.source[C(3, 2)], 0);
  EXPECT_EQ(f.source[C(17, 2)], 1);
  EXPECT_NEAR(f.distance[C(10, 2)], 1.0, 1e-9);
}

TEST(Geodesic, PathDescendsToSourceAndMatchesLength) {
  const TraversableGrid g = wall_grid();
  GeodesicOracle oracle(g);
  const Point2 a{0.55, 0.05}, b{1.55, 0.05};
  const std::vector<Point2> path = oracle.path(a, b);
  ASSERT_GE(path.size(), 2u);
  EXPECT_NEAR(distance(path.front(), a), 0.0, 1e-9);
  EXPECT_NEAR(distance(path.back(), b), 0.0, 1e-9);
  double len = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    len += distance(path[i - 1], path[i]);
    EXPECT_NE(g.value_at(path[i], 0), 0) << "path enters a wall";
  }
  EXPECT_NEAR(len, oracle.distance(a, b), 1e-9);
  EXPECT_NEAR(oracle.distance(a, b), oracle.distance(b, a), 1e-9);
}

TEST(Geodesic, UnreachableAndSnapping) {
  TraversableGrid g(GridGeometry{{0, 0}, 0.1, 20, 10}, 1);
  for (int y = 0; y < 10; ++y) g[Cell{10, y}] = 0;  // full wall: two components
  GeodesicOracle oracle(g, 0.25);
  EXPECT_TRUE(std::isinf(oracle.distance(P(0.5, 0.5), P(1.5, 0.5))));
  EXPECT_TRUE(oracle.path(P(0.5, 0.5), P(1.5, 0.5)).empty());
  // A point on the wall snaps to a free neighbour; one far outside does not snap.
  EXPECT_TRUE(oracle.snap(P(1.05, 0.5)).has_value());
  EXPECT_FALSE(oracle.snap(P(5.0, 5.0)).has_value());
  const std::vector<Point2> pts{{0.5, 0.5}, {0.2, 0.2}, {1.5, 0.5}};
  const std::vector<double> m = oracle.matrix(pts);
  EXPECT_EQ(m[0], 0.0);
  EXPECT_NEAR(m[1], m[3], 1e-12);
  EXPECT_TRUE(std::isinf(m[2]));
}

// Far, huge or NaN inputs are answered (off the grid: nothing), never by an overflowing cast or a
// search over 10^12 cells; the oracle rejects a snap radius it could not use.
TEST(Geodesic, SnappingSurvivesExtremeInputs) {
  TraversableGrid g(GridGeometry{{0, 0}, 0.1, 20, 10}, 1);
  g[Cell{0, 0}] = 0;
  EXPECT_FALSE(nearest_free_cell(g, P(1e300, -1e300), 0.5).has_value());
  EXPECT_FALSE(nearest_free_cell(g, P(std::nan(""), 0.5), 0.5).has_value());
  EXPECT_FALSE(nearest_free_cell(g, P(0.05, 0.05), -1.0).has_value());
  // A radius of 10^6 m scans only the grid and still finds the nearest free cell.
  EXPECT_EQ(nearest_free_cell(g, P(0.05, 0.05), 1e6), (Cell{1, 0}));
  EXPECT_EQ(nearest_free_cell(g, P(-3.0, 0.55), 1e300), (Cell{0, 5}));
  EXPECT_FALSE(nearest_free_cell(g, P(-3.0, 0.55), 2.9).has_value());
  EXPECT_THROW(GeodesicOracle(g, -0.1), InvalidArgument);
  EXPECT_THROW(GeodesicOracle(g, std::numeric_limits<double>::infinity()), InvalidArgument);
}

}  // namespace
}  // namespace omtscan
