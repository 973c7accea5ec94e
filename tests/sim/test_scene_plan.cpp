#include <gtest/gtest.h>

#include "robots/sim/mesh_builder.hpp"
#include "robots/sim/scene_builtin.hpp"
#include "robots/sim/scene_plan.hpp"

namespace omtscan {
namespace {

// A 4 x 3 m room (walls 0.1 m thick around [0, 4] x [0, 3]) with a 1 x 1 m block in a corner.
Scene small_room(bool with_floor = true) {
  Scene s;
  s.name = "room";
  TriangleMesh& m = s.mesh;
  append_box(m, {-0.1, -0.1, 0}, {4.1, 0, 2.5}, SurfaceLabel::kWall);
  append_box(m, {-0.1, 3, 0}, {4.1, 3.1, 2.5}, SurfaceLabel::kWall);
  append_box(m, {-0.1, 0, 0}, {0, 3, 2.5}, SurfaceLabel::kWall);
  append_box(m, {4, 0, 0}, {4.1, 3, 2.5}, SurfaceLabel::kWall);
  if (with_floor) append_horizontal_rect(m, 0, 0, 4, 3, 0.0, true, SurfaceLabel::kFloor);
  append_box(m, {3, 2, 0}, {4, 3, 0.8}, SurfaceLabel::kFurniture);
  s.start_points = {{1, 1}};
  return s;
}

TEST(ScenePlan, OccupiesTheBandAndFindsFloor) {
  const Scene s = small_room();
  const ScenePlan plan = rasterize_plan(s);
  EXPECT_FALSE(plan.floor_inferred);
  const GridGeometry& g = plan.occupied.geometry();
  EXPECT_NEAR(g.resolution, 0.1, 1e-12);
  auto at = [&](double x, double y) { return g.world_to_cell({x, y}); };
  EXPECT_EQ(plan.occupied[at(-0.05, 1.5)], 1 + static_cast<int>(SurfaceLabel::kWall));
  EXPECT_EQ(plan.occupied[at(3.5, 2.5)], 1 + static_cast<int>(SurfaceLabel::kFurniture));
  EXPECT_EQ(plan.occupied[at(2.0, 1.5)], 0);
  EXPECT_TRUE(plan.is_free_floor(at(2.0, 1.5)));
  EXPECT_FALSE(plan.floor[at(-0.5, -0.5)]);

  const FloorArea a = measure_floor_area(s, plan);
  EXPECT_NEAR(a.floor_m2, 12.0, 0.8);           // cell-centre sampling of the floor rectangle
  EXPECT_NEAR(a.free_m2, 11.0, 0.9);            // minus the block
  EXPECT_GT(a.reachable_m2, 0.85 * a.free_m2);  // the disc reaches almost all of it
  EXPECT_LE(a.reachable_m2, a.free_m2 + 1e-9);
  EXPECT_LT(a.center_m2, a.reachable_m2);
  EXPECT_EQ(a.components, 1);
}

TEST(ScenePlan, GeometryOutsideTheBandIsIgnored) {
  Scene s = small_room();
  // A shelf board above the band and a rug below it leave the floor free.
  append_box(s.mesh, {1, 1, 1.8}, {2, 2, 1.9}, SurfaceLabel::kFurniture);
  append_box(s.mesh, {1, 1, 0.0}, {2, 2, 0.02}, SurfaceLabel::kFurniture);
  const ScenePlan plan = rasterize_plan(s);
  EXPECT_EQ(plan.occupied[plan.occupied.geometry().world_to_cell({1.5, 1.5})], 0);
  // Raising the floor puts the shelf into the band.
  s.floor_z = 1.0;
  const ScenePlan raised = rasterize_plan(s);
  EXPECT_NE(raised.occupied[raised.occupied.geometry().world_to_cell({1.5, 1.5})], 0);
}

TEST(ScenePlan, ADividingWallSplitsFreeSpaceUntilItHasADoor) {
  Scene s = small_room();
  append_box(s.mesh, {2, 0, 0}, {2.1, 3, 2.5}, SurfaceLabel::kWall);
  EXPECT_EQ(measure_floor_area(s, rasterize_plan(s)).components, 2);

  Scene d = small_room();
  append_box(d.mesh, {2, 0, 0}, {2.1, 1.0, 2.5}, SurfaceLabel::kWall);
  append_box(d.mesh, {2, 1.9, 0}, {2.1, 3, 2.5}, SurfaceLabel::kWall);  // 0.9 m door
  const ScenePlan plan = rasterize_plan(d);
  EXPECT_EQ(measure_floor_area(d, plan).components, 1);
  const TraversableGrid free = robot_free_space(plan, 0.18);
  const Point2 start[] = {{1, 1}};
  const auto reach = reachable_cells(free, start);
  EXPECT_TRUE(reach[plan.occupied.geometry().world_to_cell({3.0, 0.5})]);
  // A robot too wide for the door stays on its side.
  const TraversableGrid wide = robot_free_space(plan, 0.5);
  EXPECT_FALSE(reachable_cells(wide, start)[plan.occupied.geometry().world_to_cell({3.0, 0.5})]);
}

TEST(ScenePlan, InfersFloorInsideWallsWithoutFloorGeometry) {
  const Scene s = small_room(false);
  const ScenePlan plan = rasterize_plan(s);
  EXPECT_TRUE(plan.floor_inferred);
  EXPECT_TRUE(plan.floor[plan.occupied.geometry().world_to_cell({2.0, 1.5})]);
  EXPECT_FALSE(plan.floor[plan.occupied.geometry().world_to_cell({-0.6, 1.5})]);
  EXPECT_NEAR(measure_floor_area(s, plan).free_m2, 11.0, 1.2);
}

TEST(ScenePlan, StartPointHasTheMostClearanceInTheLargestPiece) {
  const Scene s = builtin_scene("empty_square");
  const auto starts = choose_start_points(rasterize_plan(s));
  ASSERT_EQ(starts.size(), 1u);
  EXPECT_LT(distance(starts[0], {0, 0}), 0.15);
  Scene empty;
  append_box(empty.mesh, {0, 0, 0}, {2, 2, 1}, SurfaceLabel::kFurniture);  // its top is in the band
  EXPECT_TRUE(choose_start_points(rasterize_plan(empty)).empty());
}

}  // namespace
}  // namespace omtscan
