// Ray and proximity queries against a scene's triangle mesh, backed by one Embree 3 BVH that is
// built once per mesh and shared (read-only, thread-safe) by the depth camera, the ground truth and
// collision checks. Embree types stay in ray_caster.cpp.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>

#include "core/geometry.hpp"
#include "core/vec3.hpp"
#include "robots/sim/scene.hpp"

namespace omtscan::sim {

inline constexpr std::uint32_t kNoTriangle = std::numeric_limits<std::uint32_t>::max();

struct RayHit {
  double distance = std::numeric_limits<double>::infinity();  // along the ray, in |direction| units
  std::uint32_t triangle = kNoTriangle;                       // index into the mesh's triangles
  bool hit() const { return triangle != kNoTriangle; }
};

struct Ray {
  Vec3 origin{};
  Vec3 direction{};  // need not be unit; distances come back in multiples of its length
  double max_distance = std::numeric_limits<double>::infinity();
};

struct SurfacePoint {
  Vec3 point{};
  double distance = std::numeric_limits<double>::infinity();  // metres from the query point
  std::uint32_t triangle = kNoTriangle;
};

/// How a batch of primary rays is handed to Embree (the benchmark compares them).
enum class RayQueryMode : std::uint8_t { kSingle, kPacket4, kPacket8, kPacket16, kStream };

struct RayCasterOptions {
  /// Embree robust mode: watertight edges at a small cost (no rays slipping between triangles).
  bool robust = true;
};

class RayCaster {
 public:
  /// Builds the BVH (Embree works in single precision). Throws InvalidArgument on triangle indices
  /// outside the vertex list or a label count that does not match; an empty mesh is allowed.
  explicit RayCaster(const TriangleMesh& mesh, RayCasterOptions options = {});
  ~RayCaster();
  RayCaster(RayCaster&&) noexcept;
  RayCaster& operator=(RayCaster&&) noexcept;
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  std::size_t triangle_count() const;

  /// First hit along origin + t * direction for t in (0, max_distance]. `direction` need not be
  /// unit: the distance is in multiples of its length (unit direction -> metres).
  RayHit cast(const Ray& ray) const;
  RayHit cast(const Vec3& origin, const Vec3& direction, double max_distance) const {
    return cast(Ray{origin, direction, max_distance});
  }
  /// Casts rays.size() rays into hits (same size) in the given mode; 2048 rays or more in
  /// chunks on every core (the same hits). Packet modes assume neighbouring rays are coherent
  /// (image tiles).
  void cast(std::span<const Ray> rays, std::span<RayHit> hits,
            RayQueryMode mode = RayQueryMode::kPacket16) const;
  /// True when nothing lies strictly between a and b (ends excluded by a small margin).
  bool visible(const Vec3& a, const Vec3& b) const;

  /// The closest point of the mesh to p within max_distance (Embree point query), if any.
  std::optional<SurfacePoint> nearest(
      const Vec3& p, double max_distance = std::numeric_limits<double>::infinity()) const;

  /// Horizontal (xy) distance from `centre` to the part of the mesh inside the height band
  /// [z_lo, z_hi], capped at max_distance (returned when nothing is closer). Exact: triangles are
  /// clipped to the band and their footprints measured in the plane. 0 when `centre` lies under or
  /// on such a footprint.
  double horizontal_clearance(Point2 centre, double z_lo, double z_hi, double max_distance) const;

  /// The mesh the BVH was built from (a copy, in double precision).
  const TriangleMesh& mesh() const;

 private:
  void cast_chunk(std::span<const Ray> rays, std::span<RayHit> hits, RayQueryMode mode) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Closest point to p on triangle (a, b, c) (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace omtscan::sim
