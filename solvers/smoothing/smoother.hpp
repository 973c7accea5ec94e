// The smoother family: turns one robot's raw route into a smooth, collision-free path and the
// camera-yaw trajectory the robot follows. Back-ends (ipopt, nlopt, cholmod, none) are created by
// name from smoother_registry() (solvers/registries.hpp); every registered one is wrapped by the
// safety and fallback decorator (safe_smoother.hpp).
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry.hpp"
#include "core/solve_status.hpp"
#include "formulations/smoothing/camera_trajectory.hpp"
#include "formulations/smoothing/smoothing_problem.hpp"

namespace omtscan {

struct SmoothingResult {
  std::vector<Point2> path;          // same sample count as the problem's polyline; path[0] = robot
  double energy_before = 0.0;        // of the raw route
  double energy_after = 0.0;         // of `path`
  double min_clearance = 0.0;        // smallest eta over the samples, m
  std::size_t repaired_samples = 0;  // samples pulled back towards the route by the safety pass
  bool turn_in_place = false;        // NoPO: the camera turns in place at each task
  TimedTrajectory trajectory;        // filled by the registered (wrapped) smoothers
  SolveSummary summary;  // backend after any fallback; fallback_from names the first choice
};

class Smoother {
 public:
  virtual ~Smoother() = default;
  /// Never throws for an ordinary failure: the summary says what happened. An invalid problem gives
  /// SolveStatus::kInvalidInput with the validation message.
  virtual SmoothingResult smooth(const SmoothingProblem& problem) const = 0;
};

}  // namespace omtscan
