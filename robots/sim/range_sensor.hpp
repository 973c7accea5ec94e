// A simulated multi-ring lidar low on the robot (Velodyne VLP-16 style: 16 rings over +-15 deg,
// 360 deg around): the depth camera at h_s sees low furniture and table tops beside the robot only
// from afar, a bumper only when it is too late. Its hits inside the obstacle band become occupied
// floor cells in the loop's maps.
#pragma once

#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "core/vec3.hpp"
#include "robots/sim/bodies.hpp"
#include "robots/sim/ray_caster.hpp"

namespace omtscan::sim {

struct RangeSensorOptions {
  bool enabled = true;
  double height = 0.35;            // sensor centre above the floor, m
  int rings = 16;                  // beam elevations, evenly over [-fov/2, +fov/2]
  double vertical_fov_deg = 30.0;  // deg
  int beams = 360;                 // azimuths per ring, evenly over 360 deg
  double max_range = 5.0;          // m; beams without a return this near report nothing
  double trigger_distance = 0.2;   // a sweep after moving this far (and at the first step), m
  /// Throws InvalidArgument naming the broken field.
  void validate() const;
};

/// Where the beams of one sweep from `at` (on a floor at floor_z) hit the mesh, or one of `bodies`
/// not owned by `self` where that is nearer (teammates), in the world frame.
std::vector<Vec3> range_sweep(const RayCaster& caster, double floor_z, const Pose2& at,
                              const RangeSensorOptions& options,
                              std::span<const TeammateBody> bodies = {}, int self = -1);

}  // namespace omtscan::sim
