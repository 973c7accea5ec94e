// Where the robots of a run start: close together, at random (seeded) within `spread` of a start
// point, as the paper's "random initialisations". Each disc is clear of obstacles by a margin,
// on free floor connected to the start point, and apart from the other robots.
#pragma once

#include <optional>
#include <vector>

#include "core/geometry.hpp"
#include "core/rng.hpp"
#include "robots/sim/disc_collider.hpp"
#include "robots/sim/ground_truth.hpp"

namespace omtscan::sim {

struct StartPlacementOptions {
  double spread = 1.0;             // m from the start point
  double robot_radius = 0.18;      // m
  double clearance_radius = 0.27;  // m of obstacle-free disc around each centre (1.5 r)
  /// When the robots do not fit with clearance_radius, it shrinks in 0.05 m steps down to this
  /// (unset: no shrinking).
  std::optional<double> min_clearance_radius;
  double separation = 0.05;       // m gap between two robots' discs
  int attempts_per_robot = 2000;  // random candidates before a restart
  int restarts = 20;              // full restarts before giving up
  bool random_yaw = true;         // else every robot faces +x
  /// Throws InvalidArgument naming the broken field.
  void validate() const;
};

/// Places `count` robots. A candidate is drawn uniformly (by area) in the disc of radius spread
/// around `start`; it must be a centre the robot can reach from the start in the ground-truth
/// map (reachable_free_area at robot_radius), have no obstacle within clearance_radius
/// (collider; relaxed towards min_clearance_radius when they do not fit), and keep 2 robot_radius +
/// separation from every robot placed. Throws Error, saying how many fitted, when that fails after
/// all restarts, and when the start point has no free floor near it; InvalidArgument for count < 1
/// or bad options.
std::vector<Pose2> place_robots(int count, Point2 start, const GroundTruthMap& map,
                                const DiscCollider& collider, const StartPlacementOptions& options,
                                Rng& rng);

}  // namespace omtscan::sim
