// The OMT assignment problem (DESIGN.md section 5): robots with a pose and a speed, task views with
// an importance, a geodesic distance oracle over the 2D traversability grid, and per-robot
// capacities C_r = (K / R) * (v_r / v_max).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "formulations/grid/geodesic.hpp"

namespace omtscan {

struct AssignmentRobot {
  Pose2 pose;          // where the robot is now
  double speed = 0.3;  // m/s, > 0
};

struct AssignmentTask {
  Pose2 view;               // camera pose to reach; only (x, y) enters the distances
  double importance = 1.0;  // expected uncertainty reduction (m^2 of surface), >= 0
};

struct AssignmentProblem {
  std::vector<AssignmentRobot> robots;
  std::vector<AssignmentTask> tasks;
  /// Geodesic distances over the traversability grid; not owned, must outlive the problem.
  const GeodesicOracle* geodesic = nullptr;
  /// Optional explicit capacities, one per robot. Empty means the paper's
  /// C_r = (K / R) * (v_r / v_max) with K = number of tasks.
  std::vector<double> capacities;

  /// Empty when the problem is well formed, else the first broken field and why
  /// ("AssignmentProblem: robots[2].speed must be finite and > 0").
  std::string validate() const;
  /// Throws InvalidArgument with validate()'s message when the problem is not well formed.
  void require_valid() const;
  /// The capacity of every robot: the explicit ones, or the paper's formula.
  std::vector<double> resolved_capacities() const;
};

/// The paper's capacities C_r = (K / R) * (v_r / v_max); empty for no robots.
std::vector<double> speed_capacities(const std::vector<AssignmentRobot>& robots, std::size_t tasks);

/// The largest task count within a capacity: ceil(C) (with a tolerance, so 6.0000000001 -> 6);
/// INT_MAX for a capacity beyond int's range.
/// Back-ends that claim to respect capacities keep |Omega_r| <= capacity_limit(C_r).
int capacity_limit(double capacity);

}  // namespace omtscan
