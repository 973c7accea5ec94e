#include <gtest/gtest.h>

#include <cmath>

#include "core/grid2d.hpp"

namespace omtscan {
namespace {

TEST(GridGeometry, WorldCellRoundTrip) {
  const GridGeometry g{{-2.0, 1.0}, 0.1, 40, 30};
  EXPECT_EQ(g.world_to_cell({-2.0, 1.0}), (Cell{0, 0}));
  EXPECT_EQ(g.world_to_cell({-1.95, 1.05}), (Cell{0, 0}));
  EXPECT_EQ(g.world_to_cell({-1.0, 2.0}), (Cell{10, 10}));
  EXPECT_EQ(g.world_to_cell({-2.01, 1.0}), (Cell{-1, 0}));
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const Cell c{x, y};
      EXPECT_EQ(g.world_to_cell(g.cell_center(c)), c);
      EXPECT_EQ(g.cell_of_index(g.index(c)), c);
    }
  }
  const Point2 center = g.cell_center({3, 4});
  EXPECT_NEAR(center.x, -2.0 + 0.35, 1e-12);
  EXPECT_NEAR(center.y, 1.0 + 0.45, 1e-12);
}

TEST(GridGeometry, FarAndNanPointsSaturateOutOfBounds) {
  const GridGeometry g{{0, 0}, 0.05, 10, 10};
  EXPECT_EQ(g.world_to_cell({1e300, -1e300}), (Cell{1 << 30, -(1 << 30)}));
  EXPECT_EQ(g.world_to_cell({std::nan(""), 0.07}), (Cell{-(1 << 30), 1}));
  EXPECT_FALSE(g.checked_cell({1e12, 0.0}).has_value());
  EXPECT_EQ(g.world_to_cell({-0.01, 0.0}), (Cell{-1, 0}));  // still floor, not truncation
}

TEST(GridGeometry, BoundsChecks) {
  const GridGeometry g{{0, 0}, 0.5, 4, 3};
  EXPECT_TRUE(g.in_bounds({0, 0}));
  EXPECT_TRUE(g.in_bounds({3, 2}));
  EXPECT_FALSE(g.in_bounds({4, 0}));
  EXPECT_FALSE(g.in_bounds({0, 3}));
  EXPECT_FALSE(g.in_bounds({-1, 0}));
  EXPECT_FALSE(g.checked_cell({2.0, 0.1}).has_value());
  EXPECT_TRUE(g.checked_cell({1.99, 1.49}).has_value());
}

TEST(Grid2D, CheckedAccessThrowsOutside) {
  Grid2D<int> grid(GridGeometry{{0, 0}, 1.0, 3, 2}, 7);
  EXPECT_EQ(grid.size(), 6u);
  EXPECT_EQ(grid.at(Cell{2, 1}), 7);
  grid.at(Cell{1, 1}) = 3;
  EXPECT_EQ((grid[Cell{1, 1}]), 3);
  EXPECT_EQ(grid.value_at(Point2{1.5, 1.5}, -1), 3);
  EXPECT_EQ(grid.value_at(Point2{5.0, 0.5}, -1), -1);
  EXPECT_THROW(grid.at(Cell{3, 0}), InvalidArgument);
  EXPECT_THROW(grid.at(Cell{0, -1}), InvalidArgument);
}

TEST(Grid2D, RejectsBadGeometry) {
  EXPECT_THROW((Grid2D<int>(GridGeometry{{0, 0}, 0.0, 3, 2})), InvalidArgument);
  EXPECT_THROW((Grid2D<int>(GridGeometry{{0, 0}, 0.1, -1, 2})), InvalidArgument);
}

}  // namespace
}  // namespace omtscan
