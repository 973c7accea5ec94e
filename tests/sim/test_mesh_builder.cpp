#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/geometry.hpp"
#include "robots/sim/mesh_builder.hpp"
#include "scene_test_support.hpp"

namespace omtscan {
namespace {

using test::signed_volume;

TEST(MeshBuilder, BoxIsClosedOutwardWithExactAreaAndVolume) {
  TriangleMesh m;
  append_box(m, {0, 0, 0}, {2, 3, 4}, SurfaceLabel::kWall);
  EXPECT_EQ(m.triangle_count(), 12u);
  EXPECT_NEAR(total_area(m), 2 * (6 + 8 + 12), 1e-12);
  EXPECT_NEAR(signed_volume(m), 24.0, 1e-12);
  validate_mesh(m);
  // Every face normal points away from the centre.
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const auto& tri = m.triangles[t];
    const Vec3 c = (m.vertices[tri[0]] + m.vertices[tri[1]] + m.vertices[tri[2]]) / 3.0;
    EXPECT_GT(triangle_normal(m, t).dot(c - Vec3{1, 1.5, 2}), 0.0) << t;
  }
}

TEST(MeshBuilder, TessellatedBoxKeepsAreaVolumeAndEdgeBound) {
  TriangleMesh m;
  append_box(m, {0, 0, 0}, {2, 1, 1}, SurfaceLabel::kFurniture, Affine3::identity(),
             BoxOptions{kAllFaces, 0.3});
  EXPECT_GT(m.triangle_count(), 12u);
  EXPECT_NEAR(total_area(m), 2 * (2 + 2 + 1), 1e-9);
  EXPECT_NEAR(signed_volume(m), 2.0, 1e-9);
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = m.vertices[t[(k + 1) % 3]] - m.vertices[t[k]];
      EXPECT_LE(e.norm(), 0.3 * std::sqrt(2.0) + 1e-9);
    }
}

TEST(MeshBuilder, FaceMaskLeavesOutHiddenFaces) {
  TriangleMesh m;
  append_box(m, {0, 0, 0}, {1, 1, 1}, SurfaceLabel::kWall, Affine3::identity(),
             BoxOptions{static_cast<std::uint8_t>(kAllFaces & ~(kFaceMinZ | kFaceMaxZ)), 0.0});
  EXPECT_EQ(m.triangle_count(), 8u);
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    EXPECT_NEAR(triangle_normal(m, t).z, 0.0, 1e-12);
}

TEST(MeshBuilder, CylinderAndSphereApproachAnalyticVolumes) {
  TriangleMesh c;
  append_cylinder(c, 0.5, 2.0, SurfaceLabel::kFurniture, Affine3::identity(), 64);
  const double vc = kPi * 0.25 * 2.0;
  EXPECT_GT(signed_volume(c), 0.99 * vc);
  EXPECT_LT(signed_volume(c), vc);  // inscribed polygon
  const Bounds3 bc = mesh_bounds(c);
  EXPECT_NEAR(bc.lo.z, -1.0, 1e-12);
  EXPECT_NEAR(bc.hi.z, 1.0, 1e-12);

  TriangleMesh s;
  append_sphere(s, 2.0, SurfaceLabel::kFurniture, Affine3::identity(), 32, 64);
  const double vs = 4.0 / 3.0 * kPi * 8.0;
  EXPECT_GT(signed_volume(s), 0.98 * vs);
  EXPECT_LT(signed_volume(s), vs);
  EXPECT_THROW(append_sphere(s, -1.0, SurfaceLabel::kFurniture), InvalidArgument);
  EXPECT_THROW(append_cylinder(s, 1.0, 0.0, SurfaceLabel::kFurniture), InvalidArgument);
}

TEST(MeshBuilder, PlaneFacesItsNormal) {
  for (const Vec3 n : {Vec3{0, 0, 1}, Vec3{0, 0, -1}, Vec3{1, 0, 0}, Vec3{0.3, -0.4, 0.5}}) {
    TriangleMesh m;
    append_plane(m, n, 3.0, 2.0, SurfaceLabel::kFloor);
    EXPECT_NEAR(total_area(m), 6.0, 1e-12);
    for (std::size_t t = 0; t < m.triangle_count(); ++t)
      EXPECT_NEAR(triangle_normal(m, t).dot(n.normalized()), 1.0, 1e-12);
  }
  TriangleMesh m;
  EXPECT_THROW(append_plane(m, {0, 0, 0}, 1, 1, SurfaceLabel::kFloor), InvalidArgument);
}

TEST(MeshBuilder, AffineComposesAndMirrorsKeepOutwardWinding) {
  const Affine3 a = Affine3::pose({1, 2, 3}, 0.1, -0.2, 0.7);
  const Affine3 q = Affine3::rotation_quaternion(std::cos(0.35), 0, 0, std::sin(0.35));  // yaw 0.7
  const Vec3 p{0.4, -1.1, 2.0};
  const Vec3 r1 = (Affine3::translate({1, 2, 3}) * Affine3::rotation_rpy(0.1, -0.2, 0.7)).apply(p);
  const Vec3 r2 = a.apply(p);
  EXPECT_NEAR((r1 - r2).norm(), 0.0, 1e-12);
  const Vec3 yz = q.apply({1, 0, 0});
  EXPECT_NEAR(yz.x, std::cos(0.7), 1e-12);
  EXPECT_NEAR(yz.y, std::sin(0.7), 1e-12);
  EXPECT_NEAR(Affine3::rotation_rpy(0.3, 0.2, 0.1).determinant(), 1.0, 1e-12);

  TriangleMesh box;
  append_box(box, {0, 0, 0}, {1, 2, 3}, SurfaceLabel::kWall);
  TriangleMesh mirrored;
  append_mesh(mirrored, box, Affine3::scale({-2, 1, 1}));
  EXPECT_NEAR(signed_volume(mirrored), 12.0, 1e-12);  // winding flipped with the mirror
  transform_mesh(mirrored, Affine3::scale({1, -1, 1}));
  EXPECT_NEAR(signed_volume(mirrored), 12.0, 1e-12);
  EXPECT_EQ(mirrored.labels.size(), mirrored.triangle_count());
}

TEST(MeshBuilder, MergeBoundsAndAreaByLabel) {
  TriangleMesh a, b;
  append_box(a, {0, 0, 0}, {1, 1, 1}, SurfaceLabel::kWall);
  append_horizontal_rect(b, -2, -3, 4, 5, 0.0, true, SurfaceLabel::kFloor);
  const TriangleMesh parts[] = {a, b};
  const TriangleMesh m = merge_meshes(parts);
  const Bounds3 bb = mesh_bounds(m);
  EXPECT_EQ((bb.lo), (Vec3{-2, -3, 0}));
  EXPECT_EQ((bb.hi), (Vec3{4, 5, 1}));
  const auto areas = area_by_label(m);
  EXPECT_NEAR(areas[static_cast<int>(SurfaceLabel::kWall)], 6.0, 1e-12);
  EXPECT_NEAR(areas[static_cast<int>(SurfaceLabel::kFloor)], 48.0, 1e-12);
  EXPECT_GT(triangle_normal(m, m.triangle_count() - 1).z, 0.99);
  EXPECT_EQ(mesh_bounds(TriangleMesh{}).hi, (Vec3{}));
}

TEST(MeshBuilder, LabelsByOrientation) {
  TriangleMesh m;
  append_horizontal_rect(m, 0, 0, 5, 5, 0.0, true, SurfaceLabel::kUnknown);   // floor
  append_horizontal_rect(m, 0, 0, 5, 5, 2.5, false, SurfaceLabel::kUnknown);  // ceiling
  append_quad(m, {0, 0, 0}, {5, 0, 0}, {5, 0, 2.5}, {0, 0, 2.5}, SurfaceLabel::kUnknown);  // wall
  append_horizontal_rect(m, 1, 1, 2, 2, 0.7, true, SurfaceLabel::kUnknown);  // table top
  append_horizontal_rect(m, 3, 3, 4, 4, 0.0, true, SurfaceLabel::kDoor);     // already labelled
  label_by_orientation(m, 0.0);
  const SurfaceLabel want[] = {SurfaceLabel::kFloor, SurfaceLabel::kCeiling, SurfaceLabel::kWall,
                               SurfaceLabel::kFurniture, SurfaceLabel::kDoor};
  for (std::size_t q = 0; q < 5; ++q) {
    EXPECT_EQ(m.labels[2 * q], want[q]) << q;
    EXPECT_EQ(m.labels[2 * q + 1], want[q]) << q;
  }
}

TEST(MeshBuilder, ValidateNamesTheProblem) {
  TriangleMesh m;
  append_box(m, {0, 0, 0}, {1, 1, 1}, SurfaceLabel::kWall);
  m.triangles.back()[2] = 999;
  EXPECT_THROW(validate_mesh(m), InvalidArgument);
  m.triangles.back()[2] = 0;
  m.vertices[0].x = std::nan("");
  EXPECT_THROW(validate_mesh(m), InvalidArgument);
  m.vertices[0].x = 0;
  m.labels.pop_back();
  EXPECT_THROW(validate_mesh(m), InvalidArgument);
}

}  // namespace
}  // namespace omtscan
