#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "robots/sim/mesh_builder.hpp"
#include "robots/sim/obj_reader.hpp"
#include "robots/sim/scene_builtin.hpp"
#include "robots/sim/scene_mesh_loader.hpp"
#include "tests/support/bytes.hpp"

namespace omtscan {
namespace {

using test::bytes_of;

std::string obj_error_of(const std::string& text) {
  try {
    read_obj(bytes_of(text), "t.obj");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ObjReader, IndexFormsNegativeIndicesAndFans) {
  const std::string text =
      "# comment\nmtllib x.mtl\no thing\nv 0 0 0\nv 2 0 0\nv 2 1 0 1.0\nv 0 1 0 0.1 0.2 0.3\nvt 0 "
      "0\nvn 0 0 1\n"
      "usemtl m\ns off\nf 1/1/1 2/1/1 3//1 4\nf -4 -3 -2 # tail comment\nl 1 2\np 3\n";
  const TriangleMesh m = read_obj(bytes_of(text), "t.obj");
  ASSERT_EQ(m.triangle_count(), 3u);
  EXPECT_NEAR(total_area(m), 2.0 + 1.0, 1e-12);
  EXPECT_EQ((m.triangles[2]), (std::array<std::uint32_t, 3>{0, 1, 2}));
}

TEST(ObjReader, LabelGroupsRoundTripAndSubmesh) {
  const Scene s = builtin_scene("suncg1_like");
  const TriangleMesh m = read_obj(bytes_of(mesh_file_bytes(s.mesh, "obj")), "apt.obj");
  ASSERT_EQ(m.triangle_count(), s.mesh.triangle_count());
  const auto got = area_by_label(m), want = area_by_label(s.mesh);
  for (std::size_t l = 0; l < got.size(); ++l)
    EXPECT_NEAR(got[l], want[l], 1e-6 * (1 + want[l])) << l;
  auto sorted = [](std::vector<SurfaceLabel> v) {  // the exporter groups faces by label
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(sorted(m.labels), sorted(s.mesh.labels));
  const std::string two =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\no a\nf 1 2 3\no b\nf 1 2 4\nf 1 3 4\n";
  EXPECT_EQ(read_obj(bytes_of(two), "t.obj", "b").triangle_count(), 2u);
  EXPECT_THROW(read_obj(bytes_of(two), "t.obj", "c"), InputError);
}

TEST(ObjReader, ErrorsNameTheLine) {
  EXPECT_NE(obj_error_of("v 0 0 0\nv 1 x 0\n").find("t.obj:2: vertex coordinate 'x'"),
            std::string::npos);
  EXPECT_NE(obj_error_of("v 0 0\n").find("t.obj:1"), std::string::npos);
  EXPECT_NE(
      obj_error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n").find("t.obj:4: face uses vertex 7 of 3"),
      std::string::npos);
  EXPECT_NE(obj_error_of("v 0 0 0\nf 1 -5 1\n").find("refers before the first vertex"),
            std::string::npos);
  EXPECT_NE(obj_error_of("v 0 0 0\nf 1 0 1\n").find("not a vertex index"), std::string::npos);
  EXPECT_NE(obj_error_of("v 0 0 0\nf 1 1\n").find("at least three"), std::string::npos);
  // The input that crashed assimp's OBJ parser (fuzz_mesh_loader) reads or fails cleanly.
  const std::string crash =
      "mtllib none.mtl\no thing\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 1\n 0vt 0 0\nvt 1 0\nf "
      "1/1/1 2/2/1 3/3/1\n";
  EXPECT_NE(obj_error_of(crash).find("t.obj:7"), std::string::npos) << obj_error_of(crash);
}

}  // namespace
}  // namespace omtscan
