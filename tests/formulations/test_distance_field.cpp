#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.hpp"
#include "formulations/grid/distance_field.hpp"

namespace omtscan {
namespace {

TEST(DistanceTransform, MatchesAnalyticDistanceToAWall) {
  Grid2D<std::uint8_t> occ(GridGeometry{{0, 0}, 0.1, 40, 20}, 0);
  for (int y = 0; y < 20; ++y) occ[Cell{0, y}] = 1;  // wall along x = 0.05
  const Grid2D<double> d = euclidean_distance_transform(occ);
  for (int x = 0; x < 40; ++x) EXPECT_NEAR((d[Cell{x, 7}]), 0.1 * x, 1e-9);
}

TEST(DistanceTransform, MatchesBruteForceOnRandomObstacles) {
  Rng rng(3);
  Grid2D<std::uint8_t> occ(GridGeometry{{0, 0}, 0.05, 23, 17}, 0);
  for (std::size_t i = 0; i < occ.size(); ++i) occ[i] = rng.bernoulli(0.05);
  occ[std::size_t{0}] = 1;
  const Grid2D<double> d = euclidean_distance_transform(occ);
  const GridGeometry& g = occ.geometry();
  for (std::size_t i = 0; i < occ.size(); ++i) {
    double best = 1e9;
    for (std::size_t j = 0; j < occ.size(); ++j) {
      if (occ[j])
        best = std::min(
            best, distance(g.cell_center(g.cell_of_index(i)), g.cell_center(g.cell_of_index(j))));
    }
    EXPECT_NEAR(d[i], best, 1e-9);
  }
}

TEST(DistanceField, BilinearValueAndGradientMatchFiniteDifferences) {
  Rng rng(5);
  Grid2D<double> v(GridGeometry{{-1, -1}, 0.1, 12, 9}, 0.0);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = rng.uniform(0.0, 2.0);
  const DistanceField f(v);
  const double h = 1e-6;
  for (int k = 0; k < 50; ++k) {
    const Point2 p{rng.uniform(-0.9, -0.1 + 1.0), rng.uniform(-0.9, -0.3 + 0.5)};
    const FieldSample s = f.sample(p);
    const double gx = (f.value(p + Point2{h, 0}) - f.value(p - Point2{h, 0})) / (2 * h);
    const double gy = (f.value(p + Point2{0, h}) - f.value(p - Point2{0, h})) / (2 * h);
    EXPECT_NEAR(s.gradient.x, gx, 1e-5);
    EXPECT_NEAR(s.gradient.y, gy, 1e-5);
    const double hxy =
        (f.sample(p + Point2{0, h}).gradient.x - f.sample(p - Point2{0, h}).gradient.x) / (2 * h);
    EXPECT_NEAR(s.d2_dxdy, hxy, 1e-3);
  }
  // At a cell centre the value is the cell's.
  EXPECT_NEAR(f.value(v.geometry().cell_center(Cell{3, 4})), (v[Cell{3, 4}]), 1e-12);
}

TEST(DistanceTransform, NoObstacleGivesEmptyValue) {
  Grid2D<std::uint8_t> occ(GridGeometry{{0, 0}, 0.1, 5, 5}, 0);
  EXPECT_DOUBLE_EQ((euclidean_distance_transform(occ, 7.0)[Cell{2, 2}]), 7.0);
}

}  // namespace
}  // namespace omtscan
