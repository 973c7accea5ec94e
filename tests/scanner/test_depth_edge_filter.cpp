// The mixed-pixel filter: which pixels it drops on made images, and the outcome it exists for —
// a doorway seen obliquely through noisy depth stays open on the floor map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "robots/sim/depth_noise.hpp"
#include "scanner/mapping/depth_edge_filter.hpp"
#include "scanner/mapping/traversability.hpp"
#include "tests/scanner/synthetic_scene.hpp"

namespace omtscan {
namespace {

constexpr int kW = 8, kH = 3;

std::vector<float> image(const std::vector<float>& row) {
  std::vector<float> d;
  for (int v = 0; v < kH; ++v) d.insert(d.end(), row.begin(), row.end());
  return d;
}

TEST(DepthEdgeFilter, DropsTheMixedPixelAndKeepsBothSidesOfTheJump) {
  // Near surface at 2 m, far at 4 m, one mixed pixel at 2.4 m between them.
  std::vector<float> d = image({2.0f, 2.0f, 2.0f, 2.4f, 4.0f, 4.0f, 4.0f, 4.0f});
  EXPECT_EQ(drop_edge_pixels(d, kW, kH, 0.1), kH);
  for (int v = 0; v < kH; ++v) {
    const float* r = &d[static_cast<std::size_t>(v) * kW];
    EXPECT_FLOAT_EQ(r[2], 2.0f);           // true edge pixel: a jump on one side only
    EXPECT_FLOAT_EQ(r[3], kDroppedDepth);  // the mixed pixel: nearer and farther neighbours
    EXPECT_FLOAT_EQ(r[4], 4.0f);           // far side of the jump
  }
  // The far side beyond the range (no return) counts as farther.
  std::vector<float> open = image({2.0f, 2.0f, 2.0f, 2.4f, 0.0f, 0.0f, 0.0f, 0.0f});
  EXPECT_EQ(drop_edge_pixels(open, kW, kH, 0.1), kH);
  EXPECT_FLOAT_EQ(open[2], 2.0f);
  EXPECT_FLOAT_EQ(open[3], kDroppedDepth);
}

TEST(DepthEdgeFilter, KeepsSlopesBelowTheThreshold) {
  // A surface seen obliquely: 5 % more depth per pixel; a no-return pixel (beyond the range) last.
  std::vector<float> row;
  for (int u = 0; u < kW - 1; ++u) row.push_back(static_cast<float>(2.0 * std::pow(1.05, u)));
  row.push_back(0.0f);
  std::vector<float> d = image(row);
  const std::vector<float> before = d;
  EXPECT_EQ(drop_edge_pixels(d, kW, kH, 0.1), 0);
  EXPECT_EQ(d, before);
  // 5 % > 4 %: every pixel with a valid neighbour on both sides (the last one: no return beyond).
  EXPECT_EQ(drop_edge_pixels(d, kW, kH, 0.04), (kW - 2) * kH);
}

TEST(DepthEdgeFilter, ZeroKeepsEverythingAndABadSizeThrows) {
  std::vector<float> d = image({1.0f, 5.0f, 1.0f, 5.0f, 1.0f, 5.0f, 1.0f, 5.0f});
  EXPECT_EQ(drop_edge_pixels(d, kW, kH, 0.0), 0);
  EXPECT_FLOAT_EQ(d[1], 5.0f);
  EXPECT_THROW(drop_edge_pixels(d, kW + 1, kH, 0.1), InvalidArgument);
  ScanStateOptions o;
  o.edge_max_jump = -0.1;
  EXPECT_THROW(o.validate(), InvalidArgument);
}

TEST(DepthEdgeFilter, ADroppedPixelNeitherHitsNorClears) {
  // A "no return" pixel clears its ray up to the range; a dropped one must leave the map alone,
  // or a mixed pixel at a jamb would erase the surface behind it.
  test::BoxWorld world;
  world.add_room(0.0, 0.0, 4.0, 4.0);
  DepthFrame f = world.render({1.0, 2.0, 0.0});
  ScanStateOptions o;
  o.edge_max_jump = 0.0;
  std::fill(f.depth.begin(), f.depth.end(), kDroppedDepth);
  ScanState dropped(o);
  EXPECT_TRUE(dropped.integrate(f).occupancy.empty());
  std::fill(f.depth.begin(), f.depth.end(), 0.0f);
  ScanState none(o);
  EXPECT_FALSE(none.integrate(f).occupancy.empty());
}

// Two 3 x 6 m rooms joined by a 0.9 m doorway (y 2.55..3.45) in a wall at x 2.95..3.05, seen by a
// robot in the left room with the simulator's depth noise; views from beside the wall look
// along it, so a pixel past a jamb whose depth is mixed with the far room's lands in the opening.
// Returns the occupied floor cells inside the doorway, one cell clear of each jamb.
int occupied_cells_in_the_doorway(double edge_max_jump) {
  test::BoxWorld world;
  world.add_room(0.0, 0.0, 6.0, 6.0);
  world.boxes.push_back({{2.95, 0.0, 0.0}, {3.05, 2.55, 2.6}});
  world.boxes.push_back({{2.95, 3.45, 0.0}, {3.05, 6.0, 2.6}});
  ScanStateOptions so;
  so.edge_max_jump = edge_max_jump;
  ScanState state(so);
  CameraModel camera;
  sim::DepthNoiseOptions noise;
  Rng rng(7);
  for (const Point2 p :
       {Point2{1.2, 1.0}, Point2{1.2, 5.0}, Point2{2.0, 1.4}, Point2{2.0, 4.6}, Point2{2.6, 1.0},
        Point2{2.75, 1.6}, Point2{2.6, 5.0}, Point2{2.75, 4.4}, Point2{1.6, 3.0}}) {
    const double to_door = std::atan2(3.0 - p.y, 3.0 - p.x);
    for (double off : {-0.35, 0.0, 0.35}) {
      DepthFrame f = world.render({p.x, p.y, to_door + off}, 1.1, camera, 0.0, 100.0);
      f.depth = sim::add_depth_noise(f.depth, camera, noise, rng);
      for (float& z : f.depth) {
        if (z < 0.2f || z > 3.0f) z = 0.0f;  // the fused range, as the camera applies it
      }
      state.integrate(f);
    }
  }
  const Traversability2D trav = Traversability2D::build(state, MapOptions{});
  int occupied = 0;
  for (double x = 2.85; x < 3.2; x += 0.1) {
    for (double y = 2.75; y < 3.3; y += 0.1) {
      const Cell c = trav.geometry().world_to_cell({x, y});
      occupied += trav.floor[c] == static_cast<std::uint8_t>(FloorState::kOccupied);
    }
  }
  return occupied;
}

TEST(DepthEdgeFilter, KeepsADoorwaySeenThroughNoisyDepthOpen) {
  const int unfiltered = occupied_cells_in_the_doorway(0.0);
  const int filtered = occupied_cells_in_the_doorway(ScanStateOptions{}.edge_max_jump);
  RecordProperty("occupied_unfiltered", unfiltered);
  EXPECT_GT(unfiltered, 0) << "the noise no longer mixes edge pixels: the scene tests nothing";
  EXPECT_EQ(filtered, 0);
}

}  // namespace
}  // namespace omtscan
