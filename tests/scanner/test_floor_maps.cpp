// 2D projection, traversability, geodesics and eta on hand-made scenes with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "formulations/grid/geodesic.hpp"
#include "scanner/mapping/traversability.hpp"
#include "tests/scanner/synthetic_scene.hpp"

namespace omtscan {
namespace {

using test::BoxWorld;

// A 6 x 6 m room and a box obstacle 1.6 m high; every face sits mid-voxel (walls at -0.05 and
// 6.05, obstacle at 2.45 and 3.55), so the occupied voxels are known exactly.
class RoomWithObstacle : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    test::BoxWorld world;
    world.add_room(-0.05, -0.05, 6.05, 6.05);
    world.boxes.push_back({{2.45, 2.45, 0.0}, {3.55, 3.55, 1.6}});
    ScanState state;
    for (double x : {0.8, 3.0, 5.2})
      for (double y : {0.8, 3.0, 5.2}) {
        if (x == 3.0 && y == 3.0) continue;
        for (const Pose2& p : test::turn_in_place({x, y}, 8)) state.integrate(world.render(p));
      }
    trav_ = new Traversability2D(Traversability2D::build(state, MapOptions{}));
  }
  static void TearDownTestSuite() { delete trav_; }
  Cell cell(Point2 p) const { return trav.geometry().world_to_cell(p); }
  static Traversability2D* trav_;
  const Traversability2D& trav = *trav_;
};
Traversability2D* RoomWithObstacle::trav_ = nullptr;

TEST_F(RoomWithObstacle, FloorStatesFromTheHeightBand) {
  using F = FloorState;
  auto at = [&](Point2 p) { return static_cast<F>(trav.floor[cell(p)]); };
  EXPECT_EQ(at({2.45, 3.0}), F::kOccupied);  // obstacle face
  EXPECT_EQ(at({3.55, 2.6}), F::kOccupied);
  EXPECT_EQ(at({3.0, 3.0}), F::kUnknown);  // inside the box: never seen
  EXPECT_EQ(at({1.55, 3.05}), F::kFree);
  EXPECT_EQ(at({-0.05, 3.0}), F::kOccupied);  // wall
  EXPECT_EQ(at({-1.0, 3.0}), F::kUnknown);    // outside the room
}

TEST_F(RoomWithObstacle, InflationByTheRobotRadiusFromEveryPointOfAnOccupiedCell) {
  // Occupied cells at 24..35. A robot of radius 0.18 must clear every point of them, i.e. keep
  // 0.18 + 0.0707 from their centres: the first two rings (0.1, 0.2 m; 0.224 m at a knight's
  // move) are blocked, the diagonal at (2, 2) cells (0.283 m) and the third ring are traversable.
  EXPECT_FALSE(trav.traversable[cell({2.35, 3.05})]);
  EXPECT_FALSE(trav.traversable[cell({2.25, 3.05})]);  // 0.2 m: its disc would reach 2.43
  EXPECT_TRUE(trav.traversable[cell({2.15, 3.05})]);
  EXPECT_FALSE(trav.traversable[cell({2.25, 2.35})]);  // (2, 1) cells off the corner
  EXPECT_FALSE(trav.traversable[cell({2.35, 2.35})]);
  EXPECT_TRUE(trav.traversable[cell({2.25, 2.25})]);
  EXPECT_NEAR(trav.clearance[cell({2.25, 3.05})], 0.2, 1e-9);
  EXPECT_NEAR(nav_clearance(0.18, 0.1), 0.18 + 0.05 * std::sqrt(2.0), 1e-12);
  EXPECT_FALSE(trav.traversable[cell({0.15, 3.05})]);  // wall cell centred at -0.05: 0.2 m
  EXPECT_TRUE(trav.traversable[cell({0.25, 3.05})]);   // 0.3 m
}

TEST_F(RoomWithObstacle, GeodesicAroundTheObstacleMatchesHandComputation) {
  // World cells (15, 29) -> (44, 29) around the blocked square 22..37 (both axes, its corner
  // cells free) on the 8-connected grid without corner cutting. Below is shorter (row 29 is
  // nearer row 21 than 38): 7 diagonals to (22, 22), one step down to row 21, 15 straight along
  // it to (37, 21), one up, 7 diagonals up: 17 + 14 sqrt 2.
  const GeodesicOracle oracle(trav.traversable);
  const Point2 a{1.55, 2.95}, b{4.45, 2.95};
  const double expected = (17.0 + 14.0 * std::sqrt(2.0)) * 0.1;
  EXPECT_NEAR(oracle.distance(a, b), expected, 0.1);
  const std::vector<Point2> path = oracle.path(a, b);
  ASSERT_GE(path.size(), 2u);
  double len = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) len += distance(path[i - 1], path[i]);
  EXPECT_NEAR(len, oracle.distance(a, b), 1e-9);
  for (const Point2& p : path) {
    EXPECT_TRUE(trav.traversable.value_at(p, 0)) << p.x << " " << p.y;
    if (p.x > 2.3 && p.x < 3.7) {
      EXPECT_LT(p.y, 2.3) << "goes around below: " << p.x << " " << p.y;
    }
  }
  // Multi-source: the nearer of two sources wins.
  const std::vector<Cell> sources{cell(a), cell({4.45, 2.05})};
  const GeodesicField f = geodesic_field(trav.traversable, sources);
  EXPECT_EQ(f.source[cell({1.65, 2.95})], 0);
  EXPECT_EQ(f.source[cell({4.45, 2.25})], 1);
}

TEST(Eta, MatchesTheAnalyticDistanceToAWall) {
  BoxWorld world;
  world.boxes.push_back({{3.05, -3.0, 0.0}, {3.25, 3.0, 2.6}});  // surface at a cell centre
  ScanState state;
  for (double x : {0.0, 1.0, 2.0}) state.integrate(world.render({x, 0.0, 0.0}));
  const Traversability2D t = Traversability2D::build(state, {});
  for (double x : {1.0, 1.55, 2.2, 2.61, 2.95}) {
    for (double y : {-0.4, 0.0, 0.33}) {
      const FieldSample s = t.eta.sample({x, y});
      EXPECT_NEAR(s.value, 3.05 - x, 1e-6) << x << " " << y;
      EXPECT_NEAR(s.gradient.x, -1.0, 1e-6);
      EXPECT_NEAR(s.gradient.y, 0.0, 1e-6);
    }
  }
  EXPECT_NEAR(t.eta.value({3.05, 0.0}), 0.0, 1e-12);
}

TEST(Floor, FootprintsAreFreeAndLetTheRobotLeave) {
  BoxWorld world;
  world.add_room(0.0, 0.0, 4.0, 4.0);
  ScanState state;
  state.integrate(world.render({1.0, 2.0, 0.0}));  // looks along +x only
  state.mark_footprint({1.0, 2.0}, 0.18);
  const Traversability2D t = Traversability2D::build(state, {});
  const Cell start = t.geometry().world_to_cell({1.0, 2.0});
  EXPECT_EQ(t.floor[start], static_cast<std::uint8_t>(FloorState::kFree));
  EXPECT_EQ(t.floor[t.geometry().world_to_cell({0.95, 2.15})],
            static_cast<std::uint8_t>(FloorState::kFree));
  EXPECT_TRUE(t.traversable[start]);
  const GeodesicOracle oracle(t.traversable);
  EXPECT_LT(oracle.distance({1.0, 2.0}, {2.5, 2.0}), 1.6);
}

// A 4 x 4 m room seen by one frame of a robot standing at (1, 2), its footprint marked.
ScanState room_seen_by_a_robot_at_1_2() {
  BoxWorld world;
  world.add_room(0.0, 0.0, 4.0, 4.0);
  ScanState state;
  state.integrate(world.render({1.0, 2.0, 0.0}));
  state.mark_footprint({1.0, 2.0}, 0.18);
  return state;
}

TEST(Floor, BumperContactsAreOccupiedEvenUnderAFootprint) {
  ScanState state = room_seen_by_a_robot_at_1_2();
  const Traversability2D before = Traversability2D::build(state, {});
  const Cell hit = before.geometry().world_to_cell({1.05, 2.05});
  ASSERT_EQ(before.floor[hit], static_cast<std::uint8_t>(FloorState::kFree));
  state.mark_contact({1.05, 2.05});
  const Traversability2D after = Traversability2D::build(state, {});
  EXPECT_EQ(after.floor[after.geometry().world_to_cell({1.05, 2.05})],
            static_cast<std::uint8_t>(FloorState::kOccupied));
  EXPECT_NEAR(after.eta.value({1.05, 2.05}), 0.0, 1e-9);
  EXPECT_THROW(state.mark_contact({std::nan(""), 0.0}), InvalidArgument);
}

TEST(Floor, RangeHitsAreOccupiedButNotUnderAFootprint) {
  ScanState state = room_seen_by_a_robot_at_1_2();
  const Traversability2D before = Traversability2D::build(state, {});
  const Point2 low_box{2.55, 2.05}, under_robot{1.05, 2.05};
  ASSERT_EQ(before.floor[before.geometry().world_to_cell(low_box)],
            static_cast<std::uint8_t>(FloorState::kFree));
  bool fresh = false;
  state.mark_obstacle(low_box, &fresh);
  EXPECT_TRUE(fresh);
  state.mark_obstacle(low_box + Point2{0.02, 0.02}, &fresh);  // same cell
  EXPECT_FALSE(fresh);
  state.mark_obstacle(under_robot);
  EXPECT_EQ(state.obstacle_cells().size(), 2u);
  const Traversability2D after = Traversability2D::build(state, {});
  EXPECT_EQ(after.floor[after.geometry().world_to_cell(low_box)],
            static_cast<std::uint8_t>(FloorState::kOccupied));
  EXPECT_FALSE(after.traversable[after.geometry().world_to_cell(low_box + Point2{0.1, 0.0})]);
  // A robot stood there: its footprint wins over a hit (the beam grazed something at its edge).
  EXPECT_EQ(after.floor[after.geometry().world_to_cell(under_robot)],
            static_cast<std::uint8_t>(FloorState::kFree));
  EXPECT_THROW(state.mark_obstacle({0.0, std::nan("")}), InvalidArgument);
}

TEST(Floor, OutsideTheScanRegionIsAVirtualWall) {
  BoxWorld world;
  world.add_room(0.0, 0.0, 4.0, 4.0);
  ScanState state;
  for (const Pose2& p : test::turn_in_place({2.0, 2.0}, 8)) state.integrate(world.render(p));
  MapOptions all;
  MapOptions half;
  half.region = std::array<double, 4>{0.0, 0.0, 2.5, 4.0};
  const Traversability2D a = Traversability2D::build(state, all),
                         h = Traversability2D::build(state, half);
  const Cell east = a.geometry().world_to_cell({3.25, 2.05});
  EXPECT_EQ(a.floor[east], static_cast<std::uint8_t>(FloorState::kFree));
  EXPECT_EQ(h.floor[east], static_cast<std::uint8_t>(FloorState::kOccupied));
  EXPECT_TRUE(h.traversable[h.geometry().world_to_cell({1.55, 2.05})]);
  EXPECT_FALSE(h.traversable[h.geometry().world_to_cell({2.45, 2.05})]);  // next to the fence
  half.region = std::array<double, 4>{1.0, 0.0, 0.5, 4.0};
  EXPECT_THROW(half.validate(), InvalidArgument);
}

// A region mask (maps.scene_region = floor): floor on its zeros, or off its grid, is a virtual
// wall too; the rest stays as scanned.
TEST(Traversability, FloorOffTheRegionMaskIsAVirtualWall) {
  test::BoxWorld world;
  world.add_room(0.0, 0.0, 4.0, 4.0);
  ScanState state;
  for (const Pose2& p : test::turn_in_place({2.0, 2.0}, 8)) state.integrate(world.render(p));
  MapOptions masked;
  // 0.5 m cells over x in [0, 3], y in [0, 4]: the west half 1, the cells from x = 1.5 on 0.
  auto mask = std::make_shared<Grid2D<std::uint8_t>>(GridGeometry{{0.0, 0.0}, 0.5, 6, 8}, 0);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 3; ++x) (*mask)[Cell{x, y}] = 1;
  masked.region_cells = mask;
  const Traversability2D a = Traversability2D::build(state, MapOptions{}),
                         m = Traversability2D::build(state, masked);
  for (const Point2 p : {Point2{1.25, 2.05}, Point2{2.25, 2.05}, Point2{3.45, 2.05}})
    EXPECT_EQ(a.floor[a.geometry().world_to_cell(p)], static_cast<std::uint8_t>(FloorState::kFree));
  EXPECT_EQ(m.floor[m.geometry().world_to_cell({1.25, 2.05})],
            static_cast<std::uint8_t>(FloorState::kFree));
  EXPECT_EQ(m.floor[m.geometry().world_to_cell({2.25, 2.05})],  // a 0 of the mask
            static_cast<std::uint8_t>(FloorState::kOccupied));
  EXPECT_EQ(m.floor[m.geometry().world_to_cell({3.45, 2.05})],  // off the mask's grid
            static_cast<std::uint8_t>(FloorState::kOccupied));
  EXPECT_TRUE(m.traversable[m.geometry().world_to_cell({0.95, 2.05})]);
  EXPECT_FALSE(m.traversable[m.geometry().world_to_cell({1.45, 2.05})]);  // next to the wall
}

}  // namespace
}  // namespace omtscan
