#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "robots/sim/mesh_builder.hpp"
#include "robots/sim/ply_reader.hpp"
#include "robots/sim/scene_builtin.hpp"
#include "robots/sim/scene_mesh_loader.hpp"
#include "tests/support/bytes.hpp"

namespace omtscan {
namespace {

using test::bytes_of;

std::string ply_error_of(const std::string& text) {
  try {
    read_ply(bytes_of(text), "t.ply");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

const std::string kHeader =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float "
    "z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";

TEST(PlyReader, AsciiQuadIsFanned) {
  const TriangleMesh m =
      read_ply(bytes_of(kHeader + "0 0 0\n2 0 0\n2 1 0\n0 1 0\n4 0 1 2 3\n"), "q.ply");
  ASSERT_EQ(m.triangle_count(), 2u);
  EXPECT_NEAR(total_area(m), 2.0, 1e-12);
  EXPECT_EQ(m.labels[0], SurfaceLabel::kUnknown);
  EXPECT_GT(triangle_normal(m, 0).z, 0.99);
}

TEST(PlyReader, BinaryBothEndiansAndLabelsRoundTrip) {
  const Scene s = builtin_scene("narrow_cross");
  const std::string le = mesh_file_bytes(s.mesh, "ply");
  const TriangleMesh a = read_ply(bytes_of(le), "le.ply");
  ASSERT_EQ(a.triangle_count(), s.mesh.triangle_count());
  EXPECT_EQ(a.labels, s.mesh.labels);
  EXPECT_EQ(a.triangles, s.mesh.triangles);
  // The same mesh big-endian with doubles and an extra element and property to skip.
  std::string be =
      "ply\r\nformat binary_big_endian 1.0\r\ncomment x\r\nelement vertex 3\r\nproperty double "
      "x\r\n"
      "property double y\r\nproperty double z\r\nproperty uchar red\r\nelement edge 1\r\n"
      "property list uchar int vertex\r\nelement face 1\r\nproperty list uchar uint "
      "vertex_indices\r\n"
      "property uchar label\r\nend_header\r\n";
  auto put_be = [&](const void* p, std::size_t n) {
    const auto* c = static_cast<const char*>(p);
    for (std::size_t i = 0; i < n; ++i) be.push_back(c[n - 1 - i]);
  };
  const double vs[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 3, 0}};
  for (const auto& v : vs) {
    for (double c : v) put_be(&c, 8);
    be.push_back('\x07');
  }
  be.push_back(2);
  for (std::int32_t i : {0, 1}) put_be(&i, 4);
  be.push_back(3);
  for (std::uint32_t i : {0u, 1u, 2u}) put_be(&i, 4);
  be.push_back(static_cast<char>(SurfaceLabel::kDoor));
  const TriangleMesh b = read_ply(bytes_of(be), "be.ply");
  ASSERT_EQ(b.triangle_count(), 1u);
  EXPECT_NEAR(total_area(b), 1.5, 1e-12);
  EXPECT_EQ(b.labels[0], SurfaceLabel::kDoor);
}

TEST(PlyReader, HeaderErrorsNameTheLine) {
  EXPECT_NE(ply_error_of("obj\n").find("t.ply:1"), std::string::npos);
  EXPECT_NE(ply_error_of("ply\nformat ascii 2.0\nend_header\n").find("t.ply:2"), std::string::npos);
  const std::string bad_type =
      ply_error_of("ply\nformat ascii 1.0\nelement vertex 1\nproperty real x\nend_header\n");
  EXPECT_NE(bad_type.find("t.ply:4"), std::string::npos) << bad_type;
  EXPECT_NE(bad_type.find("unknown property type 'real'"), std::string::npos) << bad_type;
  EXPECT_NE(ply_error_of("ply\nformat ascii 1.0\nelement vertex 0\n").find("no end_header"),
            std::string::npos);
  EXPECT_NE(ply_error_of("ply\nelement vertex 0\nend_header\n").find("no format"),
            std::string::npos);
  // assimp 5.2 hangs on this one (found by fuzz_mesh_loader): it must be a quick, clear error.
  const std::string hang =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float "
      "z\n"
      "element face 1\npropertyst uchar int vertex_in vertex 3\nproper\nperty float "
      "xply\nfo\nproperty fr";
  EXPECT_NE(ply_error_of(hang).find("t.ply:8: unknown PLY header line"), std::string::npos)
      << ply_error_of(hang);
}

TEST(PlyReader, DataErrors) {
  EXPECT_NE(
      ply_error_of(kHeader + "0 0 0\n2 0 0\n2 1 0\n0 1 0\n3 0 1 9\n").find("uses vertex 9 of 4"),
      std::string::npos);
  EXPECT_NE(ply_error_of(kHeader + "0 0 0\n2 0 0\n").find("declares 4 instances"),
            std::string::npos);
  std::string cut =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  cut.append(12, '\0');
  cut.push_back(static_cast<char>(200));  // 200 indices announced, none there
  EXPECT_NE(ply_error_of(cut).find("data ends inside element 'face'"), std::string::npos)
      << ply_error_of(cut);
  EXPECT_NE(ply_error_of(kHeader + "0 0 0\n2 zero 0\n2 1 0\n0 1 0\n3 0 1 2\n").find("'zero'"),
            std::string::npos);
  EXPECT_NE(
      ply_error_of(kHeader + "0 0 0\n2 0 0\n2 1 0\n0 1 0\n3 0 1.5 2\n").find("must be an integer"),
      std::string::npos);
  // Counts the data cannot hold are refused before anything is allocated.
  const std::string huge = ply_error_of(
      "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\nproperty "
      "float y\n"
      "property float z\nelement face 1\nproperty list uchar int "
      "vertex_indices\nend_header\n\x01\x02\x03");
  EXPECT_NE(huge.find("declares 4000000000 instances"), std::string::npos) << huge;
  EXPECT_NE(
      ply_error_of("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n")
          .find("x, y and z"),
      std::string::npos);
  EXPECT_NE(
      ply_error_of("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float "
                   "y\nproperty float z\n"
                   "end_header\n1 2 3\n")
          .find("no 'face' element"),
      std::string::npos);
}

}  // namespace
}  // namespace omtscan
