// The timed trajectory a robot follows: its path at the robot's speed plus the camera yaw, which
// must equal each task view's theta at the task's sample. Between key samples (the start and each
// task) the yaw is a cubic Hermite spline in time over the unwrapped angles with Catmull-Rom
// tangents (zero at the first and last key: the camera starts and ends at rest), or linear; where
// the yaw-rate limit would be exceeded the base slows down over that stretch (a turn in place
// where the stretch has no length). The NoPO mode holds the yaw while driving and turns in place
// at each task.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/enum_names.hpp"
#include "core/geometry.hpp"
#include "core/grid2d.hpp"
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

/// A yaw the camera must have at a path sample that is no task view (a look ahead).
struct CameraLook {
  std::size_t sample = 0;
  double yaw = 0.0;
};

/// The trajectory along `path` (p_0 first) with the camera starting at start_yaw and looking along
/// tasks[k].theta at sample tasks[k].sample, and along looks[j].yaw at looks[j].sample (sorted by
/// sample; a look on or beside a task's sample gives way to it; turn-in-place mode ignores them).
/// Throws InvalidArgument for bad options, tasks or looks.
TimedTrajectory plan_camera_trajectory(std::span<const Point2> path,
                                       std::span<const SmoothingTask> tasks, double start_yaw,
                                       const CameraOptions& options,
                                       std::span<const CameraLook> looks = {});

/// Where the path enters cells flagged in `unseen` (same world frame; 1 = not yet seen at every
/// height), the camera looks at that point from `distance` metres of path before it (or from the
/// first sample when the robot is closer): one look per 0.5 m of unseen path, none within 0.3 m of
/// a task sample or of the start. Sorted by sample.
std::vector<CameraLook> look_ahead_keys(std::span<const Point2> path,
                                        std::span<const SmoothingTask> tasks,
                                        const Grid2D<std::uint8_t>& unseen, double distance);

}  // namespace omtscan
