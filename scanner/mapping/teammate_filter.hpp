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

/// Marks kDroppedDepth every valid pixel of `frame` whose point lies in one of `bodies` grown by
/// `margin`, except the frame's own robot's. Returns how many were dropped.
int drop_teammate_pixels(DepthFrame& frame, std::span<const TeammateBody> bodies, double margin);

/// Removes from `hits` the points in one of `bodies` (grown by `margin`) other than robot
/// `self`'s. Returns how many were removed.
int drop_teammate_hits(std::vector<Vec3>& hits, int self, std::span<const TeammateBody> bodies,
                       double margin);

}  // namespace omtscan
