#include <gtest/gtest.h>

#include "core/error.hpp"
#include "robots/sim/mesh_builder.hpp"
#include "robots/sim/scene_builtin.hpp"
#include "robots/sim/scene_plan.hpp"
#include "scene_test_support.hpp"

namespace omtscan {
namespace {

using test::extent_x;
using test::extent_y;
using test::extent_z;

FloorArea area_of(const Scene& s) {
  return measure_floor_area(s, rasterize_plan(s));
}

TEST(BuiltinScenes, EmptySquareIsOneTwelveMetreRoom) {
  const Scene s = builtin_scene("empty_square");
  EXPECT_EQ(s.name, "builtin:empty_square");
  const Bounds3 b = mesh_bounds(s.mesh);
  EXPECT_NEAR(extent_x(b), 12.2, 1e-9);  // 12 m inside, 0.1 m walls
  EXPECT_NEAR(extent_y(b), 12.2, 1e-9);
  EXPECT_NEAR(extent_z(b), 2.6, 1e-9);
  EXPECT_NEAR(area_by_label(s.mesh)[static_cast<int>(SurfaceLabel::kFloor)], 144.0, 1e-9);
  EXPECT_NEAR(area_by_label(s.mesh)[static_cast<int>(SurfaceLabel::kFurniture)], 0.0, 1e-12);
  const FloorArea a = area_of(s);
  EXPECT_EQ(a.components, 1);
  EXPECT_GT(a.reachable_m2, 0.95 * 144.0);
  ASSERT_EQ(s.start_points.size(), 1u);
}

TEST(BuiltinScenes, NarrowCrossHasFourCorridors) {
  const Scene s = builtin_scene("narrow_cross");
  const Bounds3 b = mesh_bounds(s.mesh);
  EXPECT_NEAR(extent_x(b), 13.5 + 0.2, 1e-9);  // 2 x 6 m arms + 1.5 m centre + walls
  EXPECT_NEAR(extent_y(b), 13.5 + 0.2, 1e-9);
  EXPECT_NEAR(area_by_label(s.mesh)[static_cast<int>(SurfaceLabel::kFloor)],
              1.5 * 1.5 + 4 * 1.5 * 6.0, 1e-9);
  const ScenePlan plan = rasterize_plan(s);
  const TraversableGrid free = robot_free_space(plan, 0.18);
  const auto reach = reachable_cells(free, s.start_points);
  const GridGeometry& g = plan.occupied.geometry();
  // The end of every arm is reachable; the corners between arms are not floor.
  for (const Point2 end : {Point2{6.4, 0}, Point2{-6.4, 0}, Point2{0, 6.4}, Point2{0, -6.4}})
    EXPECT_TRUE(reach[g.world_to_cell(end)]) << end.x << "," << end.y;
  EXPECT_FALSE(plan.floor[g.world_to_cell({3, 3})]);
  EXPECT_EQ(area_of(s).components, 1);
}

TEST(BuiltinScenes, StandInsHaveTheirSizesAndClutter) {
  const Scene suncg = builtin_scene("suncg1_like");
  const Scene mp3d = builtin_scene("mp3d1_like");
  const double f1 = area_by_label(suncg.mesh)[static_cast<int>(SurfaceLabel::kFloor)];
  const double f2 = area_by_label(mp3d.mesh)[static_cast<int>(SurfaceLabel::kFloor)];
  EXPECT_NEAR(f1, 110.0, 11.0);
  EXPECT_NEAR(f2, 125.0, 12.5);
  const double c1 = area_by_label(suncg.mesh)[static_cast<int>(SurfaceLabel::kFurniture)] / f1;
  const double c2 = area_by_label(mp3d.mesh)[static_cast<int>(SurfaceLabel::kFurniture)] / f2;
  EXPECT_GT(c2, 1.2 * c1);  // "more clutter"
  for (const Scene* s : {&suncg, &mp3d}) {
    const FloorArea a = area_of(*s);
    EXPECT_EQ(a.components, 1) << s->name;
    EXPECT_GT(a.reachable_m2, 50.0) << s->name;
  }
}

// The builtins are benchmark fixtures: results from different versions compare only if these
// scenes never change. If this fails, a change altered a fixed scene; revert it (or, if the change
// is deliberate, new scene names are needed, not new hashes).
TEST(BuiltinScenes, AreFixedForever) {
  for (const std::string& name : builtin_scene_names()) {
    EXPECT_EQ(scene_content_hash(builtin_scene(name)), scene_content_hash(builtin_scene(name)))
        << name;
  }
  EXPECT_EQ(scene_content_hash(builtin_scene("empty_square")), 5287576650911477789ULL);
  EXPECT_EQ(scene_content_hash(builtin_scene("narrow_cross")), 8888331847778901869ULL);
  EXPECT_EQ(scene_content_hash(builtin_scene("suncg1_like")), 6995790185151871527ULL);
  EXPECT_EQ(scene_content_hash(builtin_scene("mp3d1_like")), 3186548823573037847ULL);
  EXPECT_EQ(scene_content_hash(builtin_scene("table_pass")), 6952998583892761671ULL);
}

TEST(BuiltinScenes, UnknownNameListsTheValidOnes) {
  try {
    builtin_scene("office");
    FAIL() << "no throw";
  } catch (const UnknownNameError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("office"), std::string::npos);
    for (const auto& n : builtin_scene_names()) EXPECT_NE(m.find(n), std::string::npos) << n;
  }
}

}  // namespace
}  // namespace omtscan
