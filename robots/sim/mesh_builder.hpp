// Building labelled triangle meshes: boxes, cylinders, spheres and planes appended to a mesh,
// affine transforms, bounds, areas and merging. Every scene maker (procedural, hand-made, SDF
// primitives) goes through these so that tessellation and labelling are done in one place.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "core/vec3.hpp"
#include "robots/sim/scene.hpp"

namespace omtscan {

/// p' = linear * p + translation (rotation, scale, or any affine map; no projection).
struct Affine3 {
  std::array<double, 9> linear{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major 3 x 3
  Vec3 translation{};

  static Affine3 identity() { return {}; }
  static Affine3 translate(Vec3 t);
  static Affine3 scale(Vec3 s);
  /// Rotation about z by yaw (radians).
  static Affine3 rotate_z(double yaw);
  /// Rotation from a unit quaternion (w, x, y, z); normalised here.
  static Affine3 rotation_quaternion(double w, double x, double y, double z);
  /// Rotation from roll, pitch, yaw (fixed axes x, y, z: R = Rz(yaw) Ry(pitch) Rx(roll), as SDF).
  static Affine3 rotation_rpy(double roll, double pitch, double yaw);
  /// Rigid pose: translation then rotation from roll, pitch, yaw.
  static Affine3 pose(Vec3 t, double roll, double pitch, double yaw);

  Vec3 apply(Vec3 p) const;
  /// Applies the linear part only (directions).
  Vec3 apply_linear(Vec3 v) const;
  /// this * o: first o, then this.
  Affine3 operator*(const Affine3& o) const;
  double determinant() const;
};

/// Which faces of a box to emit (hidden faces, e.g. a wall's bottom on the floor, can be left out).
enum BoxFace : std::uint8_t {
  kFaceMinX = 1,
  kFaceMaxX = 2,
  kFaceMinY = 4,
  kFaceMaxY = 8,
  kFaceMinZ = 16,
  kFaceMaxZ = 32,
  kAllFaces = 63,
};

struct BoxOptions {
  std::uint8_t faces = kAllFaces;
  /// Faces are split into a grid of quads no longer than this (0: two triangles per face).
  double max_edge_m = 0.0;
};

/// Axis-aligned box [lo, hi] (before `xf`), outward-facing triangles.
void append_box(TriangleMesh& mesh, Vec3 lo, Vec3 hi, SurfaceLabel label,
                const Affine3& xf = Affine3::identity(), const BoxOptions& options = {});
/// Cylinder about the z axis, centred at the origin (SDF convention), capped.
void append_cylinder(TriangleMesh& mesh, double radius, double length, SurfaceLabel label,
                     const Affine3& xf = Affine3::identity(), int segments = 24);
/// Sphere centred at the origin (UV tessellation).
void append_sphere(TriangleMesh& mesh, double radius, SurfaceLabel label,
                   const Affine3& xf = Affine3::identity(), int rings = 12, int segments = 24);
/// A rectangle of size sx x sy centred at the origin with the given normal (SDF plane).
void append_plane(TriangleMesh& mesh, Vec3 normal, double sx, double sy, SurfaceLabel label,
                  const Affine3& xf = Affine3::identity());
/// A planar quad a-b-c-d (counter-clockwise seen from the side it faces), two triangles.
void append_quad(TriangleMesh& mesh, Vec3 a, Vec3 b, Vec3 c, Vec3 d, SurfaceLabel label);
/// An axis-aligned horizontal rectangle at height z facing up (floor) or down (ceiling).
void append_horizontal_rect(TriangleMesh& mesh, double x0, double y0, double x1, double y1,
                            double z, bool facing_up, SurfaceLabel label);

/// Appends src (transformed) to dst, keeping its labels.
void append_mesh(TriangleMesh& dst, const TriangleMesh& src,
                 const Affine3& xf = Affine3::identity());
/// Transforms every vertex; flips triangle winding when xf mirrors (negative determinant).
void transform_mesh(TriangleMesh& mesh, const Affine3& xf);
/// One mesh from several.
TriangleMesh merge_meshes(std::span<const TriangleMesh> parts);

/// Axis-aligned bounds of the vertices that triangles use; zero box for an empty mesh.
Bounds3 mesh_bounds(const TriangleMesh& mesh);
Vec3 triangle_normal(const TriangleMesh& mesh, std::size_t t);  // unit; zero when degenerate
double triangle_area(const TriangleMesh& mesh, std::size_t t);
double total_area(const TriangleMesh& mesh);
/// Summed triangle area per label, indexed by static_cast<int>(SurfaceLabel).
std::array<double, 6> area_by_label(const TriangleMesh& mesh);
const char* label_name(SurfaceLabel label);

/// Gives kUnknown triangles a label from their orientation: up-facing near floor_z is floor,
/// down-facing at least 1.8 m above it is ceiling, near-vertical is wall, the rest furniture.
void label_by_orientation(TriangleMesh& mesh, double floor_z);

/// Checks indices, label count and finite coordinates; throws InvalidArgument naming the problem.
void validate_mesh(const TriangleMesh& mesh);

}  // namespace omtscan
