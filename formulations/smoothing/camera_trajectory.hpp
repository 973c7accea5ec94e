// The timed trajectory a robot follows: its path at the robot's speed plus the camera yaw, which
// must equal each task view's theta at the task's sample. Between key samples (the start and each
// task) the yaw is a cubic Hermite spline in time over the unwrapped angles with Catmull-Rom
// tangents (zero at the first and last key: the camera starts and ends at rest), or linear; where
// the yaw-rate limit would be exceeded the base slows down over that stretch (a turn in place
// where the stretch has no length). The NoPO mode holds the yaw while driving and turns in place
// at each task.
#pragma once

#include <span>
#include <vector>

#include "core/enum_names.hpp"
#include "core/geometry.hpp"
#include "formulations/smoothing/smoothing_problem.hpp"

namespace omtscan {

enum class YawInterpolation { kHermite, kLinear, kTurnInPlace };
const EnumNames<YawInterpolation>& yaw_interpolation_names();  // hermite, linear, turn_in_place

struct CameraOptions {
  double speed = 0.3;             // robot speed, m/s
  double max_yaw_rate = kPi / 2;  // rad/s
  YawInterpolation interpolation = YawInterpolation::kHermite;
  double max_time_step = 0.1;  // extra points so consecutive points are at most this far apart, s
};

struct TrajectoryPoint {
  double t = 0.0;  // s from the start
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;  // unwrapped (continuous); wrap_angle(yaw) is the heading
  int task = -1;     // index of the task view reached at this point, else -1
  bool is_task() const { return task >= 0; }
};

struct TimedTrajectory {
  std::vector<TrajectoryPoint> points;  // strictly increasing t, except turns in place keep x, y
  double duration() const { return points.empty() ? 0.0 : points.back().t; }
  /// Linear interpolation between the stored points (t clamped to [0, duration]); task = -1.
  TrajectoryPoint at(double t) const;
};

/// The trajectory along `path` (p_0 first) with the camera starting at start_yaw and looking along
/// tasks[k].theta at sample tasks[k].sample. Throws InvalidArgument for bad options or tasks.
TimedTrajectory plan_camera_trajectory(std::span<const Point2> path,
                                       std::span<const SmoothingTask> tasks, double start_yaw,
                                       const CameraOptions& options);

}  // namespace omtscan
