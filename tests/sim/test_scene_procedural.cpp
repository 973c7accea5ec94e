#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "robots/sim/mesh_builder.hpp"
#include "robots/sim/scene_builtin.hpp"
#include "robots/sim/scene_mesh_loader.hpp"
#include "robots/sim/scene_plan.hpp"
#include "robots/sim/scene_procedural.hpp"

namespace omtscan {
namespace {

// Every room of the layout holds a cell a robot centre can reach from the start point. With
// `exact` (the generator's own mesh) no pocket of free space is cut off either; otherwise (another
// rasterisation) pockets may appear but hold at most 3% of the free space.
void ExpectEveryRoomReachable(const ApartmentLayout& l, double radius, const std::string& what,
                              bool exact = true) {
  PlanOptions po;
  po.robot_radius = radius;
  const ScenePlan plan = rasterize_plan(l.scene, po);
  const TraversableGrid free = robot_free_space(plan, radius);
  ASSERT_FALSE(l.scene.start_points.empty()) << what;
  const auto reach = reachable_cells(free, l.scene.start_points);
  const GridGeometry& g = free.geometry();
  for (std::size_t r = 0; r < l.rooms.size(); ++r) {
    const Rect2& rect = l.rooms[r].rect;
    bool any = false;
    const Cell lo = g.world_to_cell({rect.x0, rect.y0}), hi = g.world_to_cell({rect.x1, rect.y1});
    for (int y = lo.iy; y <= hi.iy && !any; ++y)
      for (int x = lo.ix; x <= hi.ix && !any; ++x) any = reach[Cell{x, y}] != 0;
    EXPECT_TRUE(any) << what << ": room " << r << " (" << l.rooms[r].kind << ") not reachable";
  }
  if (exact) {
    EXPECT_EQ(count_components(free), 1) << what;
  } else {
    std::size_t n_free = 0, n_reach = 0;
    for (std::size_t i = 0; i < free.size(); ++i) {
      n_free += free[i] != 0;
      n_reach += reach[i] != 0;
    }
    EXPECT_GE(static_cast<double>(n_reach), 0.97 * static_cast<double>(n_free)) << what;
  }
}

TEST(Apartment, SameSeedSameBytesOtherSeedOtherScene) {
  const Scene a = apartment(7, 120);
  const Scene b = apartment(7, 120);
  EXPECT_EQ(a.name, "apartment:7:120");
  EXPECT_EQ(mesh_file_bytes(a.mesh, "ply"), mesh_file_bytes(b.mesh, "ply"));
  EXPECT_EQ(scene_content_hash(a), scene_content_hash(b));
  EXPECT_EQ(a.start_points, b.start_points);
  EXPECT_NE(scene_content_hash(a), scene_content_hash(apartment(8, 120)));
  EXPECT_NE(scene_content_hash(a), scene_content_hash(apartment(7, 121)));
}

TEST(Apartment, FloorAreaWithinTenPercentOverManySeeds) {
  int n = 0;
  for (std::uint64_t seed = 0; seed < 10; ++seed)
    for (double area : {35.0, 60.0, 110.0, 180.0, 300.0}) {
      const ApartmentLayout l = generate_apartment(seed, area);
      // The floor as geometry: floor-labelled triangles, and as the plan's cells with floor.
      const double labelled = area_by_label(l.scene.mesh)[static_cast<int>(SurfaceLabel::kFloor)];
      const double rooms = l.floor_area_m2;
      const FloorArea plan = measure_floor_area(l.scene, rasterize_plan(l.scene));
      EXPECT_NEAR(rooms, area, 0.1 * area) << seed << " " << area;
      EXPECT_NEAR(labelled, area, 0.1 * area) << seed << " " << area;
      EXPECT_NEAR(plan.floor_m2, area, 0.1 * area) << seed << " " << area;
      // Furniture takes floor but leaves most of it for driving.
      EXPECT_GT(plan.reachable_m2, 0.45 * area) << seed << " " << area;
      ++n;
    }
  EXPECT_EQ(n, 50);
}

TEST(Apartment, EveryRoomConnectedAtRobotClearance) {
  for (std::uint64_t seed = 100; seed < 130; ++seed) {
    const double area = 35.0 + static_cast<double>((seed * 37) % 266);
    const ApartmentLayout l = generate_apartment(seed, area);
    ExpectEveryRoomReachable(l, 0.18,
                             "seed " + std::to_string(seed) + " area " + std::to_string(area));
    EXPECT_GE(l.doors.size() + 1, l.rooms.size());  // at least a spanning tree of doors
  }
}

// Floors of offices and warehouses (issue 22's 1000 m^2 benchmark): the same guarantees at scale.
TEST(Apartment, LargeFloorsKeepTheirAreaAndEveryRoomReachable) {
  for (const auto& [seed, area] :
       {std::pair<std::uint64_t, double>{0, 600.0}, {1, 1000.0}, {2, 2000.0}}) {
    const std::string what = "seed " + std::to_string(seed) + " area " + std::to_string(area);
    const ApartmentLayout l = generate_apartment(seed, area);
    EXPECT_NEAR(l.floor_area_m2, area, 0.1 * area) << what;
    const FloorArea plan = measure_floor_area(l.scene, rasterize_plan(l.scene));
    EXPECT_GT(plan.reachable_m2, 0.45 * area) << what;
    ExpectEveryRoomReachable(l, 0.18, what);
  }
}

TEST(Apartment, ConnectivitySurvivesExportWithFloatCoordinates) {
  // The guarantee is kept with slack, so another rasterisation of the same scene (float PLY
  // coordinates shift walls across cell boundaries) still finds one connected free space.
  for (std::uint64_t seed = 40; seed < 52; ++seed) {
    ApartmentLayout l = generate_apartment(seed, 60.0 + 20.0 * static_cast<double>(seed % 8));
    const std::string ply = mesh_file_bytes(l.scene.mesh, "ply");
    l.scene.mesh =
        import_mesh_memory({reinterpret_cast<const std::uint8_t*>(ply.data()), ply.size()}, "ply");
    ExpectEveryRoomReachable(l, 0.18, "exported seed " + std::to_string(seed), false);
  }
}

TEST(Apartment, DenseFurnitureStillConnected) {
  ApartmentOptions o;
  o.furniture_density = 2.5;
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    const ApartmentLayout l = generate_apartment(seed, 90, o);
    ExpectEveryRoomReachable(l, o.robot_radius, "dense seed " + std::to_string(seed));
  }
}

TEST(Apartment, StructureMatchesTheSpecification) {
  const ApartmentLayout l = generate_apartment(3, 200);
  const Bounds3 b = mesh_bounds(l.scene.mesh);
  EXPECT_NEAR(b.lo.z, 0.0, 1e-12);
  EXPECT_NEAR(b.hi.z, 2.6, 1e-12);
  EXPECT_GE(l.rooms.size(), 6u);
  int loops = 0;
  for (const auto& d : l.doors) loops += d.loop;
  EXPECT_EQ(static_cast<int>(l.doors.size()) - loops, static_cast<int>(l.rooms.size()) - 1);
  // Doors are 0.9 m openings: the wall cells beside a door centre are free up to the jambs.
  const ScenePlan plan = rasterize_plan(l.scene);
  const GridGeometry& g = plan.occupied.geometry();
  for (const auto& d : l.doors) {
    const Point2 along = d.wall_along_x ? Point2{1, 0} : Point2{0, 1};
    EXPECT_EQ(plan.occupied[g.world_to_cell(d.center)], 0);
    EXPECT_EQ(plan.occupied[g.world_to_cell(d.center + along * 0.3)], 0);
    EXPECT_NE(plan.occupied[g.world_to_cell(d.center + along * 0.55)], 0);
  }
  // Rooms are separated by 0.1 m walls and never narrower than the minimum side.
  for (const auto& r : l.rooms) {
    EXPECT_GE(std::min(r.rect.width(), r.rect.height()), 0.9 * ApartmentOptions{}.min_room_side);
  }
  const auto areas = area_by_label(l.scene.mesh);
  EXPECT_GT(areas[static_cast<int>(SurfaceLabel::kFurniture)], 10.0);
  EXPECT_NEAR(areas[static_cast<int>(SurfaceLabel::kCeiling)], l.floor_area_m2, 1e-6);
  validate_mesh(l.scene.mesh);
}

TEST(Apartment, RejectsAreasOutsideTheRange) {
  EXPECT_THROW(apartment(1, 34.9), InvalidArgument);
  EXPECT_THROW(apartment(1, 2000.1), InvalidArgument);
  EXPECT_THROW(apartment(1, std::nan("")), InvalidArgument);
  ApartmentOptions o;
  o.door_width = 0.3;
  EXPECT_THROW(apartment(1, 50, o), InvalidArgument);
}

}  // namespace
}  // namespace omtscan
