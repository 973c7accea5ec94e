#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "robots/sim/mesh_builder.hpp"
#include "robots/sim/scene_builtin.hpp"
#include "robots/sim/scene_mesh_loader.hpp"
#include "robots/sim/scene_procedural.hpp"
#include "robots/sim/scene_spec.hpp"
#include "scene_test_support.hpp"

namespace omtscan {
namespace {

using test::ScratchDir;
using test::write_text;

template <class E, class F>
std::string error_of(const F& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "no error of the expected type";
}

TEST(SceneSpec, BuiltinsAndApartments) {
  for (const auto& name : builtin_scene_names()) {
    const Scene s = load_scene("builtin:" + name);
    EXPECT_EQ(s.name, "builtin:" + name);
    EXPECT_FALSE(s.start_points.empty());
  }
  const Scene a = load_scene("apartment:5:80");
  EXPECT_EQ(a.name, "apartment:5:80");
  EXPECT_EQ(scene_content_hash(a), scene_content_hash(apartment(5, 80)));
}

TEST(SceneSpec, UnknownNamesListTheValidOnes) {
  const std::string b = error_of<UnknownNameError>([] { load_scene("builtin:castle"); });
  EXPECT_NE(b.find("castle"), std::string::npos);
  EXPECT_NE(b.find("narrow_cross"), std::string::npos);
  const std::string k = error_of<UnknownNameError>([] { load_scene("office:3"); });
  EXPECT_NE(k.find("apartment:SEED:AREA"), std::string::npos) << k;
  EXPECT_NE(k.find("builtin:NAME"), std::string::npos) << k;
}

TEST(SceneSpec, MalformedApartmentSpecs) {
  EXPECT_NE(error_of<InvalidArgument>([] { load_scene("apartment:x:80"); }).find("seed 'x'"),
            std::string::npos);
  EXPECT_NE(
      error_of<InvalidArgument>([] { load_scene("apartment:3"); }).find("apartment:SEED:AREA"),
      std::string::npos);
  EXPECT_NE(error_of<InvalidArgument>([] { load_scene("apartment:3:big"); }).find("area 'big'"),
            std::string::npos);
  EXPECT_NE(
      error_of<InvalidArgument>([] { load_scene("apartment:3:20"); }).find("outside [35, 2000]"),
      std::string::npos);
  EXPECT_THROW(load_scene(""), InvalidArgument);
}

TEST(SceneSpec, MeshFilesWithOptions) {
  ScratchDir dir;
  const Scene room = builtin_scene("empty_square");
  write_text(dir / "room.obj", mesh_file_bytes(room.mesh, "obj"));
  // Exported in centimetres and y-up, loaded back with --scale 0.01 --up y.
  TriangleMesh cm = room.mesh;
  Affine3 to_y_up;
  to_y_up.linear = {1, 0, 0, 0, 0, 1, 0, -1, 0};
  transform_mesh(cm, Affine3::scale({100, 100, 100}) * to_y_up);
  write_text(dir / "room_cm.PLY", mesh_file_bytes(cm, "ply"));
  SceneSpecOptions o;
  o.mesh.scale = 0.01;
  o.mesh.up = UpAxis::kY;
  const Scene a = load_scene((dir / "room.obj").string());
  const Scene b = load_scene((dir / "room_cm.PLY").string(), o);
  const Bounds3 ba = mesh_bounds(a.mesh), bb = mesh_bounds(b.mesh);
  EXPECT_NEAR((ba.lo - bb.lo).norm() + (ba.hi - bb.hi).norm(), 0.0, 1e-4);
  EXPECT_NEAR(b.floor_z, 0.0, 1e-5);
  ASSERT_EQ(b.start_points.size(), 1u);
  EXPECT_LT(b.start_points[0].norm(), 0.2);
}

TEST(SceneSpec, BadInputOneClearErrorEach) {
  ScratchDir dir;
  // A missing file.
  const std::string missing =
      error_of<InputError>([&] { load_scene((dir / "gone.dae").string()); });
  EXPECT_NE(missing.find("gone.dae"), std::string::npos) << missing;
  EXPECT_NE(missing.find("not found"), std::string::npos) << missing;
  // A corrupt mesh.
  write_text(dir / "corrupt.ply",
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1 2\n");
  EXPECT_NE(
      error_of<InputError>([&] { load_scene((dir / "corrupt.ply").string()); }).find("corrupt.ply"),
      std::string::npos);
  // No free floor: a solid block where the robot would stand.
  TriangleMesh block;
  append_box(block, {0, 0, 0}, {6, 6, 1}, SurfaceLabel::kUnknown);  // its top covers the band
  write_text(dir / "block.obj", mesh_file_bytes(block, "obj"));
  SceneSpecOptions o;
  o.floor_z = 0.0;
  const std::string floor =
      error_of<InputError>([&] { load_scene((dir / "block.obj").string(), o); });
  EXPECT_NE(floor.find("block.obj"), std::string::npos) << floor;
  EXPECT_NE(floor.find("no free floor"), std::string::npos) << floor;
  // A world whose only mesh is missing.
  write_text(dir / "w.world",
             "<sdf version='1.8'><world name='w'><model name='m'><static>1</static><link "
             "name='l'><visual name='v'>"
             "<geometry><mesh><uri>model://nothing/meshes/x.dae</uri></mesh></geometry></visual></"
             "link></model>"
             "</world></sdf>");
  WorldLoadReport r;
  const std::string world =
      error_of<InputError>([&] { load_scene((dir / "w.world").string(), {}, &r); });
  EXPECT_NE(world.find("w.world"), std::string::npos) << world;
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings.front().find("x.dae' not found"), std::string::npos) << r.warnings.front();
  // A file of another kind.
  write_text(dir / "notes.txt", "hello");
  EXPECT_NE(error_of<InputError>([&] {
              load_scene((dir / "notes.txt").string());
            }).find("not a scene file"),
            std::string::npos);
}

}  // namespace
}  // namespace omtscan
