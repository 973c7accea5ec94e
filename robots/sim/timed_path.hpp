// A path in time for one robot: positions and camera yaw at increasing times, as the smoothing
// stage hands it to a robot, with the samples that are task views marked (a frame is taken there).
#pragma once

#include <vector>

#include "core/geometry.hpp"

namespace omtscan::sim {

struct TimedPathSample {
  double t = 0.0;  // seconds from the start of the path
  double x = 0.0;  // metres, world frame
  double y = 0.0;
  double yaw = 0.0;  // camera heading, radians
  bool task_view = false;

  Point2 position() const { return {x, y}; }
  Pose2 pose() const { return {x, y, yaw}; }
};

struct TimedPath {
  std::vector<TimedPathSample> samples;

  bool empty() const { return samples.empty(); }
  double start_time() const { return samples.empty() ? 0.0 : samples.front().t; }
  double duration() const { return samples.empty() ? 0.0 : samples.back().t - samples.front().t; }
  /// Throws InvalidArgument naming the broken sample: at least one sample, finite values,
  /// strictly increasing times.
  void validate() const;
};

/// Camera yaw of every sample unwrapped so that consecutive samples turn the short way
/// (a turn of more than pi between two samples needs an intermediate sample).
std::vector<double> unwrapped_yaws(const TimedPath& path);

/// Cumulative path length at each sample.
std::vector<double> cumulative_lengths(const TimedPath& path);

}  // namespace omtscan::sim
