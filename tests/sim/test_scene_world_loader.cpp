#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "robots/sim/mesh_builder.hpp"
#include "robots/sim/scene_mesh_loader.hpp"
#include "robots/sim/scene_plan.hpp"
#include "robots/sim/scene_spec.hpp"
#include "robots/sim/scene_world_loader.hpp"
#include "scene_test_support.hpp"
#include "tests/support/shared_data.hpp"

namespace omtscan {
namespace {

using test::extent_x;
using test::extent_y;
using test::extent_z;
using test::ScratchDir;
using test::write_text;

std::string world(const std::string& body) {
  return "<?xml version='1.0'?>\n<sdf version='1.8'>\n<world name='w'>\n" + body +
         "\n</world>\n</sdf>\n";
}

std::string box_model(const std::string& name, const std::string& pose, const std::string& size) {
  return "<model name='" + name + "'><static>true</static><pose>" + pose +
         "</pose><link name='l'><visual name='v'>" + "<geometry><box><size>" + size +
         "</size></box></geometry></visual></link></model>\n";
}

bool has_warning(const WorldLoadReport& r, const std::string& part) {
  for (const auto& w : r.warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

// A model folder with a 1 x 1 x 1 m OBJ cube (file name lower case).
void write_cube_model(const std::filesystem::path& models, const std::string& name,
                      const std::string& uri_file) {
  TriangleMesh cube;
  append_box(cube, {-0.5, -0.5, 0}, {0.5, 0.5, 1}, SurfaceLabel::kUnknown);
  write_text(models / name / "meshes" / "cube.obj", mesh_file_bytes(cube, "obj"));
  write_text(models / name / "model.config",
             "<?xml version='1.0'?><model><name>" + name +
                 "</name><sdf version='1.6'>model.sdf</sdf></model>");
  write_text(models / name / "model.sdf",
             "<?xml version='1.0'?><sdf version='1.6'><model name='" + name +
                 "'><link name='link'>"
                 "<collision name='collision'><geometry><box><size>3 3 "
                 "0.5</size></box></geometry></collision>"
                 "<visual name='visual'><geometry><mesh><uri>model://" +
                 name + "/meshes/" + uri_file +
                 "</uri><scale>2 2 2</scale></mesh></geometry></visual></link></model></sdf>");
}

TEST(WorldLoader, ComposesModelLinkVisualAndNestedPoses) {
  const std::string sdf = world(
      "<model name='room'><static>true</static><pose>1 2 0 0 0 1.5707963267948966</pose>"
      "<link name='l'><pose>0.5 0 0 0 0 0</pose><visual name='box'><pose>0 0 1 0 0 0</pose>"
      "<geometry><box><size>2 1 2</size></box></geometry></visual></link>"
      "<model name='inner'><pose>0 3 0 0 0 0</pose><link name='l2'><visual name='c'><pose>0 0 0.5 "
      "0 0 0</pose>"
      "<geometry><cylinder><radius>0.5</radius><length>1</length></cylinder></geometry></visual></"
      "link></model>"
      "</model>");
  WorldLoadReport r;
  const Scene s = load_world_string(sdf, "/nonexistent", {}, &r, "poses.world");
  EXPECT_EQ(r.models, 1);
  // The box: link (0.5, 0) turned 90 deg -> (0, 0.5), plus the model at (1, 2); x and y sizes swap.
  TriangleMesh box;
  box.vertices = s.mesh.vertices;
  box.triangles.assign(s.mesh.triangles.begin(), s.mesh.triangles.begin() + 12);
  const Bounds3 b = mesh_bounds(box);
  EXPECT_NEAR(b.lo.x, 0.5, 1e-9);
  EXPECT_NEAR(b.hi.x, 1.5, 1e-9);
  EXPECT_NEAR(b.lo.y, 1.5, 1e-9);
  EXPECT_NEAR(b.hi.y, 3.5, 1e-9);
  EXPECT_NEAR(b.lo.z, 0.0, 1e-9);
  EXPECT_NEAR(b.hi.z, 2.0, 1e-9);
  // The nested cylinder: (0, 3) in the turned model frame -> (-3, 0) + (1, 2).
  const Bounds3 all = mesh_bounds(s.mesh);
  EXPECT_NEAR(all.lo.x, -2.5, 1e-6);
  EXPECT_NEAR(all.hi.z, 2.0, 1e-9);
}

TEST(WorldLoader, PrimitivesAreTessellated) {
  const std::string sdf = world(
      box_model("b", "0 0 0.5 0 0 0", "1 1 1") +
      "<model name='s'><static>1</static><pose>3 0 1 0 0 0</pose><link name='l'><visual "
      "name='v'><geometry>"
      "<sphere><radius>0.5</radius></sphere></geometry></visual></link></model>"
      "<model name='c'><static>1</static><pose>-3 0 1 0 0 0</pose><link name='l'><visual "
      "name='v'><geometry>"
      "<capsule><radius>0.2</radius><length>1</length></capsule></geometry></visual></link></model>"
      "<model name='g'><static>1</static><link name='l'><visual name='v'><geometry>"
      "<plane><normal>0 0 1</normal><size>100 "
      "100</size></plane></geometry></visual></link></model>");
  const Scene s = load_world_string(sdf, "/nonexistent", {}, nullptr, "prims.world");
  const Bounds3 b = mesh_bounds(s.mesh);
  // The 100 m ground plane is cut to the other geometry plus 1 m.
  EXPECT_NEAR(b.lo.x, -3.2 - 1.0, 1e-6);
  EXPECT_NEAR(b.hi.x, 3.5 + 1.0, 1e-6);
  EXPECT_NEAR(b.hi.z, 1.7, 1e-6);  // capsule top
  EXPECT_NEAR(s.floor_z, 0.0, 1e-9);
  EXPECT_GT(area_by_label(s.mesh)[static_cast<int>(SurfaceLabel::kFloor)], 8.0);
}

TEST(WorldLoader, ModelUrisMeshScaleAndCaseMismatch) {
  ScratchDir dir;
  write_cube_model(dir / "lib", "cube_a", "cube.obj");
  write_cube_model(dir / "lib", "cube_b", "CUBE.OBJ");  // the file is cube.obj
  write_text(
      dir / "w" / "x.world",
      world("<include><uri>model://cube_a</uri><pose>0 0 0 0 0 0</pose></include>"
            "<include><uri>model://Cube_B</uri><name>b2</name><pose>5 0 0 0 0 0</pose></include>"));
  WorldLoadOptions o;
  o.model_paths = {dir / "lib"};
  WorldLoadReport r;
  const Scene s = load_world_scene(dir / "w" / "x.world", o, &r);
  EXPECT_EQ(r.models, 2);
  EXPECT_GE(r.case_mismatches, 2);  // the model folder and the mesh file
  EXPECT_TRUE(has_warning(r, "only ignoring case"));
  const Bounds3 b = mesh_bounds(s.mesh);
  EXPECT_NEAR(b.lo.x, -1.0, 1e-6);  // scale 2
  EXPECT_NEAR(b.hi.x, 6.0, 1e-6);
  EXPECT_NEAR(b.hi.z, 2.0, 1e-6);
  // Without the model path nothing is found: no geometry is an error naming the file.
  EXPECT_THROW(load_world_scene(dir / "w" / "x.world"), InputError);
}

TEST(WorldLoader, MissingVisualMeshFallsBackToCollision) {
  ScratchDir dir;
  write_cube_model(dir / "models", "thing", "missing.dae");
  write_text(dir / "w.world", world("<include><uri>model://thing</uri></include>"));
  WorldLoadReport r;
  const Scene s = load_world_scene(dir / "w.world", {}, &r);
  EXPECT_EQ(r.missing_meshes, 1);
  EXPECT_EQ(r.collision_fallbacks, 1);
  EXPECT_TRUE(has_warning(r, "missing.dae' not found"));
  EXPECT_TRUE(has_warning(r, "using its collision geometry"));
  const Bounds3 b = mesh_bounds(s.mesh);
  EXPECT_NEAR(extent_x(b), 3.0, 1e-9);  // the 3 x 3 x 0.5 collision box
  // Asked for collision geometry: the same box, no warning about meshes.
  WorldLoadOptions o;
  o.use_collision = true;
  WorldLoadReport rc;
  EXPECT_NEAR(extent_z(mesh_bounds(load_world_scene(dir / "w.world", o, &rc).mesh)), 0.5, 1e-9);
  EXPECT_EQ(rc.missing_meshes, 0);
}

TEST(WorldLoader, FarOutlierModelIsDroppedAndRemoteIncludeSkipped) {
  std::string body =
      "<include><uri>https://fuel.gazebosim.org/1.0/OpenRobotics/models/Sun</uri></include>";
  for (int i = 0; i < 6; ++i)
    body += box_model("m" + std::to_string(i), std::to_string(i) + " 1 0.5 0 0 0", "0.5 0.5 1");
  body += box_model("book", "2 1 343000 0 0 0", "0.2 0.3 0.05");
  WorldLoadReport r;
  const Scene s = load_world_string(world(body), "/nonexistent", {}, &r, "outlier.world");
  EXPECT_EQ(r.remote_includes, 1);
  EXPECT_EQ(r.dropped_models, 1);
  EXPECT_EQ(r.models, 6);
  EXPECT_TRUE(has_warning(r, "model 'book'"));
  EXPECT_TRUE(has_warning(r, "remote include 'https://fuel.gazebosim.org"));
  EXPECT_LT(mesh_bounds(s.mesh).hi.z, 2.0);
}

TEST(WorldLoader, BadWorldsAreClearErrors) {
  ScratchDir dir;
  auto message = [](const auto& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([&] {
              load_world_scene(dir / "none.world");
            }).find("none.world: world file not found"),
            std::string::npos);
  write_text(dir / "broken.world", "<sdf version='1.8'><world name='w'><model name='a'>");
  const std::string broken = message([&] { load_world_scene(dir / "broken.world"); });
  EXPECT_NE(broken.find("broken.world"), std::string::npos) << broken;
  EXPECT_NE(broken.find("cannot read SDF"), std::string::npos) << broken;
  write_text(
      dir / "nomesh.world",
      world("<model name='a'><static>1</static><link name='l'><visual name='v'><geometry><mesh>"
            "<uri>meshes/gone.dae</uri></mesh></geometry></visual></link></model>"));
  WorldLoadReport r;
  const std::string nomesh = message([&] { load_world_scene(dir / "nomesh.world", {}, &r); });
  EXPECT_NE(nomesh.find("no geometry"), std::string::npos) << nomesh;
  EXPECT_TRUE(has_warning(r, "gone.dae' not found"));
}

// ---- the real worlds in ../shared/data/worlds -------------------------------------------------

struct RealWorld {
  Scene scene;
  WorldLoadReport report;
};

RealWorld load_real(const std::string& rel) {
  RealWorld w;
  SceneSpecOptions o;
  w.scene = load_scene((test::shared_data_dir() / "worlds" / rel).string(), o, &w.report);
  return w;
}

TEST(RealWorlds, Turtlebot3House) {
  OMTSCAN_REQUIRE_SHARED_DATA("worlds");
  const RealWorld w = load_real("turtlebot3/worlds/turtlebot3_house.world");
  const Bounds3 b = mesh_bounds(w.scene.mesh);
  EXPECT_NEAR(extent_x(b), 15.2, 0.3);
  EXPECT_NEAR(extent_y(b), 10.7, 0.3);
  EXPECT_NEAR(extent_z(b), 2.5, 0.3);
  EXPECT_GT(w.scene.mesh.triangle_count(), 5000u);
  EXPECT_EQ(w.report.remote_includes, 2);  // ground plane and sun
  EXPECT_TRUE(has_warning(w.report, "Ground Plane"));
  const FloorArea a = measure_floor_area(w.scene, rasterize_plan(w.scene));
  EXPECT_GT(a.reachable_m2, 60.0);
  EXPECT_LT(a.free_m2,
            0.75 * extent_x(b) * extent_y(b));  // the courtyard outside the L is not floor
}

TEST(RealWorlds, Turtlebot3WorldArenaIsUpright) {
  OMTSCAN_REQUIRE_SHARED_DATA("worlds");
  const RealWorld w = load_real("turtlebot3/worlds/turtlebot3_world.world");
  const Bounds3 b = mesh_bounds(w.scene.mesh);
  // Honouring the COLLADA Y_UP would lay the 6.6 m hexagon on its side (z extent > 5 m).
  EXPECT_LT(extent_z(b), 2.5);
  EXPECT_GT(extent_z(b), 1.0);
  EXPECT_EQ(w.report.remote_includes, 2);
  // The robot drives inside the hexagonal arena (about 6.6 x 5.7 m outside its wall).
  const ScenePlan plan = rasterize_plan(w.scene);
  const auto reach = reachable_cells(robot_free_space(plan, 0.18), w.scene.start_points);
  const GridGeometry& g = plan.occupied.geometry();
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (std::size_t i = 0; i < reach.size(); ++i) {
    if (!reach[i]) continue;
    const Point2 c = g.cell_center(g.cell_of_index(i));
    x0 = std::min(x0, c.x);
    x1 = std::max(x1, c.x);
    y0 = std::min(y0, c.y);
    y1 = std::max(y1, c.y);
  }
  EXPECT_LT(x1 - x0, 6.6);
  EXPECT_GT(x1 - x0, 4.0);
  EXPECT_LT(y1 - y0, 5.7);
  EXPECT_GT(y1 - y0, 3.5);
}

TEST(RealWorlds, AwsSmallHouse) {
  OMTSCAN_REQUIRE_SHARED_DATA("worlds");
  const RealWorld w = load_real("aws_small_house/worlds/small_house.world");
  const Bounds3 b = mesh_bounds(w.scene.mesh);
  EXPECT_NEAR(extent_x(b), 19.0, 0.3);
  EXPECT_NEAR(extent_y(b), 11.4, 0.3);
  EXPECT_NEAR(extent_z(b), 3.0, 0.3);
  // ~135k polygons over the 87 instances; assimp splits the quads, so somewhat more triangles.
  EXPECT_GT(w.scene.mesh.triangle_count(), 125000u);
  EXPECT_LT(w.scene.mesh.triangle_count(), 160000u);
  EXPECT_EQ(w.report.models, 87);
  EXPECT_EQ(w.report.dropped_models, 0);
  EXPECT_EQ(w.report.missing_meshes, 0);
  EXPECT_NEAR(w.scene.floor_z, 0.0, 0.05);
  const FloorArea a = measure_floor_area(w.scene, rasterize_plan(w.scene));
  EXPECT_NEAR(a.free_m2, 157.6, 0.15 * 157.6);  // the repository's occupancy map: 157.6 m^2 free
}

}  // namespace
}  // namespace omtscan
