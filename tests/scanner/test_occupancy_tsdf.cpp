// Occupancy (OctoMap) and TSDF fusion on hand-made scenes with known answers.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "scanner/mapping/scan_state.hpp"
#include "scanner/mapping/uncertainty_map.hpp"
#include "scanner/mapping/voxel_raycast.hpp"
#include "tests/scanner/synthetic_scene.hpp"

namespace omtscan {
namespace {

using test::BoxWorld;

TEST(VoxelGrid, GrowingKeepsValuesAndOutsideReadsDefault) {
  DenseVoxels<int> g(-1);
  g.ensure({{0, 0, 0}, {2, 2, 2}});
  g.set({1, 1, 1}, 7);
  g.set({0, 1, 0}, 3);
  g.ensure({{-3, 0, -1}, {1, 5, 4}});
  EXPECT_EQ(g.get({1, 1, 1}), 7);
  EXPECT_EQ(g.get({0, 1, 0}), 3);
  EXPECT_EQ(g.get({-3, 4, 3}), -1);
  EXPECT_EQ(g.get({100, 0, 0}), -1);
  EXPECT_EQ(g.box(), (VoxelBox{{-3, 0, -1}, {2, 5, 4}}));
  for (std::size_t i = 0; i < g.box().size(); ++i) EXPECT_EQ(g.index(g.voxel_of_index(i)), i);
}

TEST(VoxelRaycast, VisitsExactlyThePiercedVoxelsInOrder) {
  const Vec3 o{0.03, 0.07, 0.05}, d = Vec3{0.8, 0.5, -0.33}.normalized();
  std::vector<VoxelIndex> seen;
  std::vector<double> ts;
  walk_voxels(o, d, 1.0, 0.1, [&](const VoxelIndex& v, double t) {
    seen.push_back(v);
    ts.push_back(t);
    return true;
  });
  ASSERT_GE(seen.size(), 10u);
  for (std::size_t k = 1; k < seen.size(); ++k) {
    // 6-connected steps, increasing entry distance, and the entry point lies on the voxel.
    const VoxelIndex a = seen[k - 1], b = seen[k];
    EXPECT_EQ(std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z), 1);
    EXPECT_GE(ts[k], ts[k - 1]);
    const Vec3 mid = o + d * (ts[k] + 1e-9);
    EXPECT_EQ(voxel_of(mid, 10.0), b);
  }
  // Every sample along the segment falls in a visited voxel.
  for (double t = 0.0; t <= 1.0; t += 0.001) {
    const VoxelIndex v = voxel_of(o + d * t, 10.0);
    EXPECT_NE(std::find(seen.begin(), seen.end(), v), seen.end()) << t;
  }
}

// A wall facing the camera at x = 2.05 (mid-voxel), scanned once from the origin.
class WallScannedOnce : public ::testing::Test {
 protected:
  void SetUp() override {
    world.boxes.push_back({{2.05, -1.0, 0.5}, {2.25, 1.0, 1.7}});
    frame = world.render({0.0, 0.0, 0.0});
    change = state.integrate(frame);
  }
  BoxWorld world;
  DepthFrame frame;
  ScanState state;
  MapChange change;
};

TEST_F(WallScannedOnce, WallOccupiedFrontFreeBehindUnknown) {
  const OccupancyMap& m = state.occupancy();
  for (double y = -0.35; y <= 0.35; y += 0.1) {
    for (double z = 0.95; z <= 1.35; z += 0.1) {
      const int iy = voxel_coord(y, 10.0), iz = voxel_coord(z, 10.0);
      EXPECT_EQ(m.state({20, iy, iz}), VoxelState::kOccupied) << y << " " << z;
      // In front, inside the field of view (1 m on), everything the rays crossed is free.
      for (int x = 10; x <= 18; ++x)
        EXPECT_EQ(m.state({x, iy, iz}), VoxelState::kFree) << x << " " << y << " " << z;
      for (int x = 21; x <= 40; ++x) EXPECT_EQ(m.state({x, iy, iz}), VoxelState::kUnknown) << x;
    }
  }
  // Behind the camera nothing was seen.
  EXPECT_EQ(m.state_at({-1.0, 0.0, 1.1}), VoxelState::kUnknown);
  // Above the wall (no return) space is cleared up to 3 m depth along each ray, not beyond.
  EXPECT_EQ(m.state_at({2.5, 0.0, 2.0}), VoxelState::kFree);
  EXPECT_EQ(m.state_at({3.3, 0.0, 2.35}), VoxelState::kUnknown);
  // Every state change is reported, once.
  std::size_t known = m.count(VoxelState::kFree) + m.count(VoxelState::kOccupied);
  EXPECT_EQ(change.occupancy.size(), known);
  EXPECT_GT(state.surface_weight({20, 0, 11}), 0.0f);
}

TEST_F(WallScannedOnce, SecondIdenticalFrameChangesNoState) {
  const MapChange again = state.integrate(frame);
  EXPECT_TRUE(again.occupancy.empty());
  EXPECT_FALSE(again.tsdf_blocks.empty());
  EXPECT_FLOAT_EQ(state.surface_weight({20, 0, 11}), 2.0f);  // two observations, weight 1 each
}

TEST_F(WallScannedOnce, UncertaintyUnknownOneFreeZeroSurfaceByWeight) {
  const UncertaintyMap u(state);
  EXPECT_DOUBLE_EQ(u.at({20, 0, 11}), 0.5);  // W = 1
  EXPECT_DOUBLE_EQ(u.at({10, 0, 11}), 0.0);
  EXPECT_DOUBLE_EQ(u.at({30, 0, 11}), 1.0);
  state.integrate(frame);
  EXPECT_DOUBLE_EQ(u.at({20, 0, 11}), 1.0 / 3.0);
  // Column in front of the wall, z from 1.05 to 1.15: both layers free -> max 0.
  const Grid2D<float> mx = u.max_projection(1.05, 1.15);
  const Cell c = mx.geometry().world_to_cell({1.55, 0.05});
  EXPECT_FLOAT_EQ(mx[c], 0.0f);
  const Grid2D<float> wall = u.mean_projection(1.05, 1.15);
  EXPECT_FLOAT_EQ(wall[wall.geometry().world_to_cell({2.05, 0.05})], static_cast<float>(1.0 / 3.0));
  EXPECT_GT(u.total(0.0, 2.6), 0.0);
}

TEST_F(WallScannedOnce, BinaryOctomapRoundTrips) {
  const std::string bt = state.occupancy().to_bt();
  ASSERT_EQ(bt.rfind("# Octomap OcTree binary file", 0), 0u);
  octomap::OcTree tree(0.1);
  std::istringstream in(bt);
  ASSERT_TRUE(tree.readBinary(in));
  EXPECT_DOUBLE_EQ(tree.getResolution(), 0.1);
  const octomap::OcTreeNode* wall = tree.search(2.05, 0.05, 1.15);
  ASSERT_NE(wall, nullptr);
  EXPECT_TRUE(tree.isNodeOccupied(wall));
  const octomap::OcTreeNode* air = tree.search(1.0, 0.05, 1.15);
  ASSERT_NE(air, nullptr);
  EXPECT_FALSE(tree.isNodeOccupied(air));
  EXPECT_EQ(tree.search(3.0, 0.05, 1.15), nullptr);
}

TEST(Occupancy, DiscretizedInsertionMatchesPerPixelRays) {
  BoxWorld world;
  world.add_room(-0.05, -0.05, 4.05, 3.05);
  world.boxes.push_back({{1.5, 1.2, 0.0}, {2.1, 1.9, 0.8}});
  OccupancyOptions exact_options;
  exact_options.discretize = false;
  OccupancyMap fast, exact(exact_options);
  std::size_t traced = 0, pixels = 0;
  for (const Pose2& p : test::turn_in_place({0.7, 1.5}, 6)) {
    const DepthFrame f = world.render(p);
    const OccupancyUpdate u = fast.insert(f);
    exact.insert(f);
    traced += u.rays_traced;
    pixels += u.rays;
  }
  EXPECT_LT(traced * 3, pixels);  // at least 3x fewer traversals
  EXPECT_EQ(fast.count(VoxelState::kOccupied), exact.count(VoxelState::kOccupied));
  std::size_t differ = 0, known = 0;
  const VoxelBox box = exact.states().box();
  for (int z = box.lo.z; z < box.hi.z; ++z)
    for (int y = box.lo.y; y < box.hi.y; ++y)
      for (int x = box.lo.x; x < box.hi.x; ++x) {
        const VoxelState a = fast.state({x, y, z}), b = exact.state({x, y, z});
        known += b != VoxelState::kUnknown;
        differ += a != b;
        // Only free space at the edges of what rays cross may differ, never a surface.
        EXPECT_EQ(a == VoxelState::kOccupied, b == VoxelState::kOccupied);
      }
  EXPECT_LT(static_cast<double>(differ), 0.05 * known) << differ << " of " << known;
}

TEST(Occupancy, ParallelInsertionIsDeterministic) {
  BoxWorld world;
  world.add_room(-0.05, -0.05, 5.05, 4.05);
  world.boxes.push_back({{2.0, 1.0, 0.0}, {2.7, 1.6, 1.2}});
  for (bool discretize : {true, false}) {
    OccupancyOptions o;
    o.discretize = discretize;
    OccupancyMap a(o), b(o);
    for (const Pose2& p : test::turn_in_place({1.0, 2.0}, 6)) {
      const DepthFrame f = world.render(p);
      const OccupancyUpdate ua = a.insert(f), ub = b.insert(f);
      ASSERT_EQ(ua.changed, ub.changed);  // same voxels in the same order
      EXPECT_EQ(ua.voxels_updated, ub.voxels_updated);
    }
    EXPECT_EQ(a.to_bt(), b.to_bt());
  }
}

TEST(Occupancy, RejectsImageOfTheWrongSize) {
  ScanState state;
  DepthFrame f;
  f.depth.assign(10, 1.0f);
  EXPECT_THROW(state.integrate(f), InvalidArgument);
  OccupancyOptions bad;
  bad.resolution = 0.0;
  EXPECT_THROW(OccupancyMap{bad}, InvalidArgument);
}

TEST(Occupancy, ReturnsCloserThanMinRangeAreIgnored) {
  BoxWorld world;
  world.boxes.push_back({{0.1, -1.0, 0.0}, {0.3, 1.0, 2.0}});  // 0.1 m in front of the camera
  ScanState state;
  state.integrate(world.render({0.0, 0.0, 0.0}, 1.1, {}, 0.0, 3.0));  // render keeps them
  EXPECT_EQ(state.occupancy().count(VoxelState::kOccupied), 0u);
  EXPECT_EQ(state.occupancy().state_at({0.15, 0.0, 1.1}), VoxelState::kUnknown);
}

// The TSDF zero crossings of a plane lie on it within 1 cm (noise off), from several poses, for
// a wall facing the camera and for one turned by 30 degrees.
void expect_plane_surface(double yaw) {
  BoxWorld world;
  const double x_wall = 2.03;
  world.boxes.push_back({{x_wall, -3.0, 0.0}, {x_wall + 0.2, 3.0, 2.6}, yaw, {x_wall, 0.0}});
  ScanState state;
  for (const Pose2& p : {Pose2{0.0, 0.0, 0.0}, Pose2{0.3, -0.5, 0.2}, Pose2{-0.2, 0.6, -0.25},
                         Pose2{0.8, 0.1, 0.05}}) {
    state.integrate(world.render(p));
  }
  const Vec3 n{-std::cos(yaw), -std::sin(yaw), 0.0};  // plane normal towards the cameras
  auto plane_distance = [&](const Vec3& p) { return (p - Vec3{x_wall, 0.0, 0.0}).dot(n); };
  const std::vector<SurfacePoint> pts = state.tsdf().surface_points(1.0f);
  ASSERT_GT(pts.size(), 2000u);
  double worst = 0.0;
  for (const SurfacePoint& sp : pts) {
    worst = std::max(worst, std::fabs(plane_distance(sp.position)));
    EXPECT_GT(sp.normal.dot(n), 0.95);
  }
  EXPECT_LT(worst, 0.01) << "yaw " << yaw;
  // The positions-only variant gives the same points in the same order.
  const std::vector<Vec3> positions = state.tsdf().surface_positions(1.0f);
  ASSERT_EQ(positions.size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    ASSERT_EQ(positions[i].x, pts[i].position.x) << i;
    ASSERT_EQ(positions[i].y, pts[i].position.y) << i;
    ASSERT_EQ(positions[i].z, pts[i].position.z) << i;
  }
  const SurfaceMesh mesh = state.tsdf().mesh(1.0f);
  ASSERT_GT(mesh.triangles.size(), 1000u);
  for (const Vec3& v : mesh.vertices) EXPECT_LT(std::fabs(plane_distance(v)), 0.01);
  for (const auto& t : mesh.triangles) {  // triangles face the cameras
    const Vec3 tn = (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                        .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    EXPECT_GT(tn.dot(n), 0.0);
  }
}

TEST(Tsdf, HeadOnPlaneWithinOneCentimetre) {
  expect_plane_surface(0.0);
}
TEST(Tsdf, TurnedPlaneWithinOneCentimetre) {
  expect_plane_surface(kPi / 6);
}

TEST(Tsdf, DistanceAndGradientOfAPlane) {
  BoxWorld world;
  world.boxes.push_back({{2.0, -3.0, 0.0}, {2.2, 3.0, 2.6}});
  ScanState state;
  state.integrate(world.render({0.0, 0.0, 0.0}));
  const TsdfVolume& t = state.tsdf();
  const auto d = t.distance({1.93, 0.02, 1.12});
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(*d, 0.07, 0.005);  // along the ray, nearly head-on
  const auto g = t.gradient({1.97, 0.02, 1.12});
  ASSERT_TRUE(g.has_value());
  EXPECT_GT(-g->x, 0.95);
  EXPECT_LT(std::hypot(g->y, g->z), 0.05);
  EXPECT_FALSE(t.distance({1.0, 0.0, 1.1}).has_value());  // far in front: never updated
  TsdfOptions bad;
  bad.truncation = 0.01;
  EXPECT_THROW(TsdfVolume{bad}, InvalidArgument);
}

// The batched cell weights equal max_weight_in cell by cell, at the occupancy resolution and at
// cells that are not voxel-sized, over a box that straddles observed and unobserved blocks.
TEST(Tsdf, CellWeightsInABoxEqualTheOneByOneQuery) {
  BoxWorld world;
  world.boxes.push_back({{1.5, -2.0, 0.0}, {1.7, 2.0, 2.0}});
  world.boxes.push_back({{0.9, 0.3, 0.0}, {1.1, 0.6, 0.6}});
  ScanState state;
  state.integrate(world.render({0.0, 0.0, 0.0}));
  state.integrate(world.render({0.2, -0.4, 0.3}));
  const TsdfVolume& t = state.tsdf();
  for (const double cell : {state.resolution(), 0.07, 0.12}) {
    const VoxelIndex a{static_cast<int>(0.6 / cell), static_cast<int>(-0.8 / cell), 0};
    const VoxelIndex c{static_cast<int>(1.9 / cell), static_cast<int>(0.9 / cell),
                       static_cast<int>(1.2 / cell)};
    const std::vector<float> got = t.max_weights_of_cells(a, c, cell);
    std::size_t i = 0, positive = 0;
    for (int z = a.z; z <= c.z; ++z)
      for (int y = a.y; y <= c.y; ++y)
        for (int x = a.x; x <= c.x; ++x, ++i) {
          const Vec3 lo{x * cell, y * cell, z * cell};
          const float want = t.max_weight_in(lo, lo + Vec3{cell, cell, cell});
          ASSERT_EQ(got.at(i), want) << "cell " << cell << " at " << x << " " << y << " " << z;
          positive += want > 0.0f;
        }
    EXPECT_EQ(i, got.size());
    EXPECT_GT(positive, 100u);  // the box holds scanned surface, not only empty space
  }
}

TEST(ScanState, FootprintsMarkCellsAndGrowTheGrid) {
  ScanState state;
  state.mark_footprint({10.0, -4.0}, 0.18);
  const GridGeometry g = state.floor_geometry();
  EXPECT_GT(g.width, 0);
  EXPECT_TRUE(state.footprint(100, -40));
  EXPECT_TRUE(state.footprint(101, -40));   // centre 10.15 within 0.18
  EXPECT_FALSE(state.footprint(102, -40));  // centre 10.25 is not
  const std::vector<Point2> path{{10.0, -4.0}, {11.0, -4.0}};
  state.mark_path(path, 0.18);
  for (int x = 100; x <= 110; ++x) EXPECT_TRUE(state.footprint(x, -40)) << x;
  EXPECT_THROW(state.mark_footprint({0.0, 0.0}, -1.0), InvalidArgument);
}

// Merged changes are deduplicated without losing any (ScanMaps compacts its pending changes
// before they grow without bound).
TEST(MapChange, CompactKeepsEachChangeOnce) {
  MapChange a, b;
  a.occupancy = {{1, 2, 3}, {0, 0, 0}, {-4, 5, 6}};
  a.tsdf_blocks = {{1, 1, 1}};
  b.occupancy = {{0, 0, 0}, {1, 2, 3}, {7, 7, 7}};
  b.tsdf_blocks = {{1, 1, 1}, {-1, 0, 2}};
  a.merge(b);
  a.compact();
  auto has = [](const std::vector<VoxelIndex>& v, VoxelIndex x) {
    return std::count(v.begin(), v.end(), x);
  };
  EXPECT_EQ(a.occupancy.size(), 4u);
  for (VoxelIndex x : {VoxelIndex{1, 2, 3}, {0, 0, 0}, {-4, 5, 6}, {7, 7, 7}})
    EXPECT_EQ(has(a.occupancy, x), 1);
  EXPECT_EQ(a.tsdf_blocks.size(), 2u);
  EXPECT_EQ(has(a.tsdf_blocks, VoxelIndex{-1, 0, 2}), 1);
}

// Footprints and contacts cover their column over the mirror's own z range: widening the floor
// must not add the grow margin above and below every time (the mirror of a 1000 m^2 floor was
// once about 70 m tall, and every per-voxel array with it).
TEST(ScanState, FootprintsThatWidenTheFloorDoNotGrowTheMirrorInZ) {
  BoxWorld world;
  world.boxes.push_back({{2.05, -1.0, 0.5}, {2.25, 1.0, 1.7}});
  ScanState state;
  state.integrate(world.render({0.0, 0.0, 0.0}));
  const VoxelBox before = state.occupancy().states().box();
  for (int k = 1; k <= 12; ++k) {
    state.mark_footprint({-3.0 * k, 0.5 * k}, 0.18);
    state.mark_contact({4.0 * k, -0.5 * k});
  }
  const VoxelBox after = state.occupancy().states().box();
  EXPECT_LT(after.lo.x, before.lo.x - 300);  // the floor did widen
  EXPECT_GT(after.hi.x, before.hi.x + 400);
  EXPECT_EQ(after.lo.z, before.lo.z);
  EXPECT_EQ(after.hi.z, before.hi.z);
  EXPECT_TRUE(state.footprint(voxel_coord(-36.0, 10.0), voxel_coord(6.0, 10.0)));
}

}  // namespace
}  // namespace omtscan
