// Moving bodies the sensors see besides the scene's mesh: the robots themselves, each an upright
// cylinder (its disc footprint from the floor up to its height; the same `TeammateBody` the loop's
// teammate filter uses). They move every step, so they are intersected analytically after the
// mesh is cast rather than put into the mesh's BVH: exact, with no rebuild per step. One body:
// ray_body_distance (scanner/mapping/teammate_filter.hpp, which the filter shares).
#pragma once

#include <span>

#include "core/vec3.hpp"
#include "scanner/mapping/teammate_filter.hpp"

namespace omtscan::sim {

/// The nearest body along the ray that does not belong to robot `self`, or +inf.
double ray_bodies_distance(const Vec3& origin, const Vec3& direction,
                           std::span<const TeammateBody> bodies, int self);

}  // namespace omtscan::sim
