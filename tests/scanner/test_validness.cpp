// The validness map: values against DESIGN's formula on a scanned wall, and the incremental
// update against full rebuilds on frame sequences.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.hpp"
#include "robots/sim/depth_camera.hpp"
#include "robots/sim/scene_builtin.hpp"
#include "scanner/mapping/planning_maps.hpp"
#include "scanner/mapping/validness_map.hpp"
#include "tests/scanner/synthetic_scene.hpp"

namespace omtscan {
namespace {

using test::BoxWorld;

TEST(ValidnessFormula, PsiAndPhi) {
  const MapOptions o;
  EXPECT_DOUBLE_EQ(validness_psi(0.25, o), 0.5);
  EXPECT_DOUBLE_EQ(validness_psi(0.5, o), 1.0);
  EXPECT_DOUBLE_EQ(validness_psi(3.0, o), 1.0);
  EXPECT_DOUBLE_EQ(validness_psi(4.5, o), 0.5);
  EXPECT_DOUBLE_EQ(validness_psi(6.0, o), 0.0);
  EXPECT_DOUBLE_EQ(validness_phi(0.0, 0.6), 1.0);
  EXPECT_DOUBLE_EQ(validness_phi(0.6, 0.6), std::exp(-1.0));
}

// A wall whose face at x = 3.05 fills the voxel column x in [3.0, 3.1): a ray along +x from a
// cell centre at x enters it at distance 3.0 - x.
class ScannedWall : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    BoxWorld world;
    world.boxes.push_back({{3.05, -8.0, 0.0}, {3.25, 8.0, 2.6}});
    ScanState state;
    for (double x : {-3.0, -1.5, 0.0, 1.5})
      for (double yaw : {-0.5, 0.0, 0.5}) state.integrate(world.render({x, 0.0, yaw}));
    map_ = new ValidnessMap(MapOptions{});
    map_->rebuild(state);
  }
  static void TearDownTestSuite() { delete map_; }
  Cell cell(Point2 p) const { return map.geometry().world_to_cell(p); }
  static ValidnessMap* map_;
  const ValidnessMap& map = *map_;
  MapOptions options;
};
ValidnessMap* ScannedWall::map_ = nullptr;

TEST_F(ScannedWall, OneHeadOnAtOnePointFiveMetres) {
  const Cell c = cell({1.55, 0.05});
  ASSERT_TRUE(map.free(c));
  EXPECT_NEAR(map.hit_distance(c, 0), 1.45, 1e-6);
  EXPECT_NEAR(map.value(c, 0), 1.0, 2e-3);
}

TEST_F(ScannedWall, FallsWithTheAngleAsSpecified) {
  const Cell c = cell({1.55, 0.05});
  double previous = 1.0;
  for (int bin : {2, 4, 6, 9}) {  // 10, 20, 30, 45 degrees
    const double theta = bin * kTwoPi / 72;
    const double d = 1.45 / std::cos(theta);
    EXPECT_NEAR(map.hit_distance(c, bin), d, 1e-5) << bin;
    const double expected = validness_phi(theta, 0.6) * validness_psi(d, options);
    EXPECT_NEAR(map.value(c, bin), expected, 0.02) << bin;
    EXPECT_LT(map.value(c, bin), previous);
    previous = map.value(c, bin);
    // Symmetric on the other side.
    EXPECT_NEAR(map.value(c, 72 - bin), map.value(c, bin), 0.02);
  }
}

TEST_F(ScannedWall, FallsWithTheDistanceAsSpecified) {
  for (double x : {2.75, 2.55, 1.05, -0.45, -1.45, -2.45}) {
    const Cell c = cell({x, 0.05});
    ASSERT_TRUE(map.free(c)) << x;
    const double d = 3.0 - x;
    EXPECT_NEAR(map.hit_distance(c, 0), d, 1e-6);
    EXPECT_NEAR(map.value(c, 0), validness_psi(d, options), 3e-3) << x;
  }
}

TEST_F(ScannedWall, UnknownOrEmptyDirectionsAreOne) {
  const Cell c = cell({1.55, 0.05});
  EXPECT_FLOAT_EQ(map.value(c, 36), 1.0f);  // back towards x = -3: unknown beyond the scans
  EXPECT_FLOAT_EQ(map.value(c, 18), 1.0f);  // along the wall: unknown at the frustum edge
  EXPECT_FALSE(map.free(cell({3.05, 0.05})));
  EXPECT_EQ(map.value(cell({3.05, 0.05}), 0), 0.0f);
  EXPECT_EQ(map.bin_of(kTwoPi - 0.01), 0);
  EXPECT_EQ(map.bin_of(-kPi / 2), 54);
}

void expect_same(const ValidnessMap& a, const ValidnessMap& b, int step) {
  ASSERT_TRUE(a.geometry() == b.geometry()) << step;
  ASSERT_EQ(a.free_mask(), b.free_mask()) << step;
  std::size_t diff = 0;
  for (std::size_t i = 0; i < a.values().size(); ++i) {
    diff += a.values()[i] != b.values()[i] || a.hits()[i] != b.hits()[i];
  }
  EXPECT_EQ(diff, 0u) << "step " << step << ": " << diff << " slots differ";
}

TEST(ValidnessIncremental, AgreesExactlyWithFullRebuildsOnABoxWorld) {
  BoxWorld world;
  world.add_room(-0.05, -0.05, 8.05, 5.05);
  world.boxes.push_back({{2.0, 1.0, 0.0}, {2.6, 1.8, 1.7}});
  world.boxes.push_back({{5.0, 2.5, 0.0}, {5.8, 2.9, 1.3}, 0.4, {5.4, 2.7}});  // turned
  world.boxes.push_back({{3.5, 3.8, 0.0}, {3.7, 5.0, 2.6}});                   // half wall
  ScanMaps maps;
  std::vector<Point2> path;
  std::size_t partial_frames = 0;
  for (int k = 0; k < 14; ++k) {
    const Pose2 p{0.8 + 0.45 * k, 0.6 + 0.25 * std::sin(0.7 * k), 0.9 * k};
    path.push_back(p.position());
    maps.mark_path(path, 0.18);
    maps.integrate(world.render(p));
    if (k % 3 == 1) continue;  // some updates merge two frames' changes
    maps.sync();
    ValidnessMap full(maps.options());
    full.rebuild(maps.state());
    expect_same(maps.validness(), full, k);
    if (k > 0 && maps.last_validness_stats().rays_traced < full.values().size() / 2)
      ++partial_frames;
  }
  EXPECT_GE(partial_frames, 4u);  // the update really is incremental
}

TEST(ValidnessIncremental, ManyFramesMergedIntoOneUpdateAgreeWithARebuild) {
  BoxWorld world;
  world.add_room(-0.05, -0.05, 6.05, 4.05);
  world.boxes.push_back({{2.0, 1.0, 0.0}, {2.6, 1.8, 1.7}});
  ScanMaps maps;
  maps.integrate(world.render({1.0, 1.0, 0.0}));
  maps.sync();
  const std::vector<float> first = maps.validness().values();
  for (int k = 1; k < 9; ++k) maps.integrate(world.render({1.0 + 0.4 * k, 1.5, 0.7 * k}));
  EXPECT_EQ(maps.validness().values(), first);  // nothing applied before sync()
  maps.sync();
  ValidnessMap full(maps.options());
  full.rebuild(maps.state());
  expect_same(maps.validness(), full, 9);
  EXPECT_LT(maps.last_validness_stats().rays_traced, full.values().size());
}

TEST(ValidnessIncremental, AgreesExactlyWithFullRebuildsOnSuncg1LikeWithNoise) {
  const Scene scene = builtin_scene("suncg1_like");
  const sim::DepthCamera camera(scene);
  Rng rng(7);
  ScanMaps maps;
  ASSERT_FALSE(scene.start_points.empty());
  const Point2 s = scene.start_points.front();
  for (int k = 0; k < 8; ++k) {
    sim::CaptureRequest req;
    req.pose = {s.x + 0.1 * k, s.y + 0.05 * k, 0.8 * k};
    req.rng = &rng;
    maps.mark_footprint(req.pose.position(), 0.18);
    maps.integrate(camera.capture(req).frame);
    maps.sync();
    ValidnessMap full(maps.options());
    full.rebuild(maps.state());
    expect_same(maps.validness(), full, k);
  }
}

TEST(ValidnessIncremental, FootprintsOnlyAddCells) {
  BoxWorld world;
  world.add_room(-0.05, -0.05, 4.05, 4.05);
  ScanMaps maps;
  maps.integrate(world.render({2.0, 2.0, 0.0}));
  maps.sync();
  const std::size_t before = static_cast<std::size_t>(
      std::count(maps.validness().free_mask().begin(), maps.validness().free_mask().end(), 1));
  maps.mark_footprint({1.0, 1.0}, 0.18);
  maps.sync();
  ValidnessMap full(maps.options());
  full.rebuild(maps.state());
  expect_same(maps.validness(), full, 0);
  const std::size_t after = static_cast<std::size_t>(
      std::count(maps.validness().free_mask().begin(), maps.validness().free_mask().end(), 1));
  EXPECT_GT(after, before);
}

}  // namespace
}  // namespace omtscan
