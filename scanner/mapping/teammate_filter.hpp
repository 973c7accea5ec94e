// Teammates are not obstacles: the planner knows where every robot is, so depth pixels and range
// hits that fall on a teammate's body are removed before fusion. Otherwise a robot in view leaves
// a phantom obstacle in the map where it stood, and the ray it blocked never clears what lies
// behind it.
#pragma once

#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "core/vec3.hpp"
#include "scanner/mapping/depth_frame.hpp"

namespace omtscan {

/// A robot's body as the filter sees it: an upright cylinder on the floor.
struct TeammateBody {
  int robot = -1;
  Point2 centre{};
  double radius = 0.18;
  double z_lo = 0.0;
  double z_hi = 0.5;
};

/// True when p lies in `body` grown by `margin` (radius, and height at both ends).
bool in_teammate_body(const Vec3& p, const TeammateBody& body, double margin);

/// The smallest t > 0 with origin + t * direction on the surface of `body` (its side or its top
/// or bottom cap), or +inf. `direction` need not be unit (t is in multiples of its length). A ray
/// starting inside the body sees nothing of it. (The simulator's cameras and lidars see teammates
/// with it.)
double ray_body_distance(const Vec3& origin, const Vec3& direction, const TeammateBody& body);

/// True when the segment from the sensor at `origin` to the return `p` passes through `body`
/// grown by `margin`: p is on the body or behind it, where the body hides everything. What a
/// sensor reports there is the body, a mixed ("flying") pixel at its silhouette (a depth between
/// the body and the background, which can float anywhere behind it, and which the edge filter no
/// longer sees once the body's own pixels are gone) or a return grazing it within the margin.
/// A return in front of the body is kept.
bool behind_teammate_body(const Vec3& origin, const Vec3& p, const TeammateBody& body,
                          double margin);

/// Marks kDroppedDepth every valid pixel of `frame` on or behind one of `bodies` grown by
/// `margin` (behind_teammate_body), except the frame's own robot's. Returns how many.
int drop_teammate_pixels(DepthFrame& frame, std::span<const TeammateBody> bodies, double margin);

/// Removes from `hits` (seen from `origin`) the points on or behind one of `bodies` (grown by
/// `margin`) other than robot `self`'s. Returns how many were removed.
int drop_teammate_hits(std::vector<Vec3>& hits, const Vec3& origin, int self,
                       std::span<const TeammateBody> bodies, double margin);

}  // namespace omtscan
