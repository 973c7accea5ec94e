// The smoother family: turns one robot's raw route into a smooth, collision-free path and the
// camera-yaw trajectory the robot follows. Back-ends (ipopt, nlopt, cholmod, none) are created by
// name from smoother_registry() (solvers/registries.hpp). Smoother::smooth() is the one entry
// point: it validates, runs the back-end (and its fallbacks), checks and repairs the result, and
// plans the camera trajectory.
#pragma once

#include <cstddef>
#include <memory>
#include <string_view>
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
  TimedTrajectory trajectory;        // filled by smooth() (not by smooth_unchecked())
  SolveSummary summary;  // backend after any fallback; fallback_from names the first choice
};

class Smoother {
 public:
  virtual ~Smoother() = default;
  virtual std::string_view name() const = 0;

  /// Never throws for an ordinary failure: the summary says what happened. An invalid problem gives
  /// SolveStatus::kInvalidInput with the validation message. Runs the back-end and then, while the
  /// result is not acceptable (not usable, threw, wrong sample count, not finite, or - after the
  /// start is pinned and every sample that would enter a cell closer than the clearance to an
  /// obstacle is pulled back towards the route - a higher energy than the raw route), each
  /// attached fallback in turn; records the fallback (summary.backend, fallback_from, message);
  /// with nothing acceptable returns the raw route (safe by definition) with kFailed. Then plans
  /// the camera trajectory with this smoother's yaw interpolation.
  SmoothingResult smooth(const SmoothingProblem& problem) const;

  /// The back-end alone: no check, no repair, no fallback, no trajectory (warm starts, tests).
  SmoothingResult smooth_unchecked(const SmoothingProblem& problem) const { return solve(problem); }

  /// The fallbacks smooth() tries, in order (the registry attaches the declared ones while the
  /// back-end's `fallback` parameter is true); none by default. Only their back-end proper runs:
  /// the checks, the repair and the yaw interpolation are this smoother's.
  void set_fallbacks(std::vector<std::unique_ptr<Smoother>> chain) {
    fallbacks_ = std::move(chain);
  }
  void set_yaw_interpolation(YawInterpolation yaw) { yaw_ = yaw; }
  YawInterpolation yaw_interpolation() const { return yaw_; }

 protected:
  /// The back-end proper: path, energies, summary (trajectory and clearance repair are left to
  /// smooth()).
  virtual SmoothingResult solve(const SmoothingProblem& problem) const = 0;

 private:
  YawInterpolation yaw_ = YawInterpolation::kHermite;
  std::vector<std::unique_ptr<Smoother>> fallbacks_;
};

}  // namespace omtscan
