// Moving bodies the sensors see besides the scene's mesh: the robots themselves, each an upright
// cylinder (its disc footprint from the floor up to its height). They move every step, so they are
// intersected analytically after the mesh is cast rather than put into the mesh's BVH: exact, and
// a few hundred nanoseconds per ray for a team of ten, with no rebuild per step.
#pragma once

#include <limits>
#include <span>

#include "core/geometry.hpp"
#include "core/vec3.hpp"

namespace omtscan::sim {

struct Body {
  Point2 centre{};
  double radius = 0.18;
  double z_lo = 0.0;  // floor
  double z_hi = 0.5;  // top
};

/// A body and the robot it belongs to (so that a robot's own sensors can leave it out).
struct OwnedBody {
  int owner = -1;
  Body body;
};

/// The smallest t > 0 with origin + t * direction on the surface of `body` (its side or its top
/// or bottom cap), or +inf. `direction` need not be unit (t is in multiples of its length). A ray
/// starting inside the body sees nothing of it.
double ray_body_distance(const Vec3& origin, const Vec3& direction, const Body& body);

/// The nearest of `bodies` along the ray, or +inf.
double ray_bodies_distance(const Vec3& origin, const Vec3& direction, std::span<const Body> bodies);

/// The nearest body along the ray that does not belong to `self`, or +inf.
double ray_bodies_distance(const Vec3& origin, const Vec3& direction,
                           std::span<const OwnedBody> bodies, int self);

/// True when point p lies inside `body` grown by `margin` (radius and height).
bool inside_body(const Vec3& p, const Body& body, double margin = 0.0);

}  // namespace omtscan::sim
