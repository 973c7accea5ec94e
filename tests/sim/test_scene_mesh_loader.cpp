#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "robots/sim/mesh_builder.hpp"
#include "robots/sim/scene_builtin.hpp"
#include "robots/sim/scene_mesh_loader.hpp"
#include "scene_test_support.hpp"
#include "tests/support/shared_data.hpp"

namespace omtscan {
namespace {

using test::extent_x;
using test::extent_y;
using test::extent_z;
using test::ScratchDir;
using test::write_text;

// A 1 x 2 x 3 m box (x, y, z) as OBJ text.
std::string box_obj() {
  TriangleMesh m;
  append_box(m, {0, 0, 0}, {1, 2, 3}, SurfaceLabel::kFurniture);
  return mesh_file_bytes(m, "obj");
}

std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += k[(v >> s) & 63];
  }
  if (i < in.size()) {
    unsigned v = static_cast<unsigned char>(in[i]) << 16;
    if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < in.size() ? k[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// One triangle standing 2 m tall along glTF's up axis (+y), embedded buffer.
std::string triangle_gltf() {
  const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 2, 0};
  const std::uint16_t idx[4] = {0, 1, 2, 0};
  std::string buf(reinterpret_cast<const char*>(pos), sizeof pos);
  buf.append(reinterpret_cast<const char*>(idx), sizeof idx);
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
         R"("buffers":[{"byteLength":44,"uri":"data:application/octet-stream;base64,)" +
         base64(buf) +
         R"("}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],)"
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,2,0]},)"
         R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})";
}

TEST(MeshLoader, PlyAndObjRoundTripOurExports) {
  ScratchDir dir;
  const Scene s = builtin_scene("suncg1_like");
  for (const char* ext : {"ply", "obj"}) {
    const auto path = dir / (std::string("apartment.") + ext);
    write_text(path, mesh_file_bytes(s.mesh, ext));
    const TriangleMesh m = import_mesh_file(path);
    EXPECT_EQ(m.triangle_count(), s.mesh.triangle_count()) << ext;
    EXPECT_NEAR(total_area(m), total_area(s.mesh), 1e-3 * total_area(s.mesh)) << ext;
    const Bounds3 a = mesh_bounds(m), b = mesh_bounds(s.mesh);
    EXPECT_NEAR((a.lo - b.lo).norm() + (a.hi - b.hi).norm(), 0.0, 1e-5) << ext;
  }
}

TEST(MeshLoader, ScaleAndUpAxis) {
  ScratchDir dir;
  write_text(dir / "box.obj", box_obj());
  const Bounds3 z = mesh_bounds(import_mesh_file(dir / "box.obj"));
  EXPECT_NEAR(extent_x(z), 1, 1e-6);
  EXPECT_NEAR(extent_y(z), 2, 1e-6);
  EXPECT_NEAR(extent_z(z), 3, 1e-6);
  MeshImportOptions o;
  o.up = UpAxis::kY;
  o.scale = 0.5;
  const TriangleMesh m = import_mesh_file(dir / "box.obj", o);
  const Bounds3 y = mesh_bounds(m);
  EXPECT_NEAR(extent_x(y), 0.5, 1e-6);
  EXPECT_NEAR(extent_y(y), 1.5, 1e-6);     // file z is horizontal now
  EXPECT_NEAR(extent_z(y), 1.0, 1e-6);     // file y is up
  EXPECT_GT(test::signed_volume(m), 0.0);  // a rotation keeps the faces outward
  EXPECT_EQ(parse_up_axis("y"), UpAxis::kY);
  EXPECT_THROW(parse_up_axis("x"), UnknownNameError);
}

TEST(MeshLoader, UpperCaseExtensionsAndStl) {
  ScratchDir dir;
  write_text(dir / "BOX.OBJ", box_obj());
  EXPECT_EQ(import_mesh_file(dir / "BOX.OBJ").triangle_count(), 12u);
  write_text(
      dir / "tri.stl",
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 2 0 0\nvertex 0 2 0\nendloop\n"
      "endfacet\nendsolid t\n");
  const TriangleMesh stl = import_mesh_file(dir / "tri.stl");
  EXPECT_EQ(stl.triangle_count(), 1u);
  EXPECT_NEAR(total_area(stl), 2.0, 1e-9);
  EXPECT_TRUE(is_mesh_file("a/b/C.DAE"));
  EXPECT_TRUE(is_mesh_file("x.glb"));
  EXPECT_FALSE(is_mesh_file("x.world"));
}

TEST(MeshLoader, GltfIsYUpByDefault) {
  ScratchDir dir;
  write_text(dir / "tri.gltf", triangle_gltf());
  const Bounds3 b = mesh_bounds(import_mesh_file(dir / "tri.gltf"));
  EXPECT_NEAR(extent_z(b), 2.0, 1e-6);  // glTF +y became +z
  EXPECT_NEAR(extent_y(b), 0.0, 1e-6);
  MeshImportOptions o;
  o.up = UpAxis::kZ;
  EXPECT_NEAR(extent_y(mesh_bounds(import_mesh_file(dir / "tri.gltf", o))), 2.0, 1e-6);
}

TEST(MeshLoader, ColladaUnitsHonouredAndUpAxisIgnored) {
  OMTSCAN_REQUIRE_SHARED_DATA("worlds");
  // The Turtlebot3 arena wall declares inches and Y_UP; its nodes already stand it up along z.
  const auto wall =
      test::shared_data_dir() / "worlds/turtlebot3/models/turtlebot3_world/meshes/wall.dae";
  const Bounds3 b = mesh_bounds(import_mesh_file(wall));
  EXPECT_NEAR(extent_x(b), 900 * 0.0254, 0.01);
  EXPECT_NEAR(extent_y(b), 2 * 519.615 * 0.0254, 0.01);
  EXPECT_NEAR(extent_z(b), 200 * 0.0254, 0.01);
  // Upper-case ".DAE" of the AWS house.
  const auto bed =
      test::shared_data_dir() /
      "worlds/aws_small_house/models/aws_robomaker_residential_Bed_01/meshes/aws_Bed_01_visual.DAE";
  const TriangleMesh m = import_mesh_file(bed);
  EXPECT_GT(m.triangle_count(), 100u);
  const Bounds3 bb = mesh_bounds(m);
  EXPECT_GT(extent_x(bb), 1.0);
  EXPECT_LT(extent_z(bb), 2.0);  // a bed, not a bed on its side
}

TEST(MeshLoader, FloorDetectionAndScene) {
  ScratchDir dir;
  TriangleMesh room;
  append_horizontal_rect(room, 0, 0, 5, 4, -1.2, true, SurfaceLabel::kUnknown);   // floor
  append_horizontal_rect(room, 1, 1, 2, 2, -0.45, true, SurfaceLabel::kUnknown);  // table top
  append_horizontal_rect(room, 0, 0, 5, 4, 1.3, false, SurfaceLabel::kUnknown);   // ceiling
  append_box(room, {-0.1, -0.1, -1.2}, {0, 4.1, 1.3}, SurfaceLabel::kUnknown);    // a wall
  append_horizontal_rect(room, 6, 6, 6.5, 6.5, -3.0, true,
                         SurfaceLabel::kUnknown);  // small thing below
  EXPECT_NEAR(*detect_floor_height(room), -1.2, 1e-9);
  write_text(dir / "room.ply", mesh_file_bytes(room, "ply"));
  const Scene s = load_mesh_scene(dir / "room.ply");
  EXPECT_NEAR(s.floor_z, -1.2, 1e-6);
  EXPECT_EQ(s.mesh.labels[0], SurfaceLabel::kFloor);
  EXPECT_EQ(s.mesh.labels[2], SurfaceLabel::kFurniture);
  EXPECT_EQ(s.mesh.labels[4], SurfaceLabel::kCeiling);
  MeshSceneOptions given;
  given.floor_z = -0.45;
  EXPECT_NEAR(load_mesh_scene(dir / "room.ply", given).floor_z, -0.45, 1e-12);
  TriangleMesh walls_only;
  append_quad(walls_only, {0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}, SurfaceLabel::kUnknown);
  EXPECT_FALSE(detect_floor_height(walls_only).has_value());
}

TEST(MeshLoader, FromMemory) {
  TriangleMesh m;
  append_box(m, {0, 0, 0}, {1, 1, 1}, SurfaceLabel::kWall);
  const std::string ply = mesh_file_bytes(m, "ply");
  const std::vector<std::uint8_t> bytes(ply.begin(), ply.end());
  EXPECT_EQ(import_mesh_memory(bytes, "ply").triangle_count(), 12u);
  EXPECT_EQ(import_mesh_memory(bytes, "PLY").triangle_count(), 12u);
  EXPECT_THROW(import_mesh_memory({}, "ply"), InputError);
  EXPECT_THROW(import_mesh_memory(bytes, "fbx"), InputError);
}

TEST(MeshLoader, BadInputIsAClearError) {
  ScratchDir dir;
  auto message = [](const auto& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const auto missing = dir / "nope.obj";
  EXPECT_NE(message([&] { import_mesh_file(missing); }).find("nope.obj: mesh file not found"),
            std::string::npos);
  write_text(dir / "corrupt.ply",
             "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\n"
             "element face 10\nproperty list uchar int vertex_indices\nend_header\n\x01\x02");
  const std::string corrupt = message([&] { import_mesh_file(dir / "corrupt.ply"); });
  EXPECT_NE(corrupt.find("corrupt.ply"), std::string::npos) << corrupt;
  EXPECT_EQ(corrupt.find("no error"), std::string::npos);
  write_text(dir / "garbage.obj", "this is not a mesh\n\x7f\x45\x4c\x46 nonsense\n");
  EXPECT_NE(message([&] { import_mesh_file(dir / "garbage.obj"); }).find("garbage.obj"),
            std::string::npos);
  write_text(dir / "thing.fbx", "x");
  EXPECT_NE(message([&] { import_mesh_file(dir / "thing.fbx"); }).find("supported: dae, glb"),
            std::string::npos);
}

}  // namespace
}  // namespace omtscan
