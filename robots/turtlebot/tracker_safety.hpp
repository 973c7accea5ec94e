// The reactive safety layer on one robot's control tick (scanner/loop/safety_layer.hpp): the
// tracker's command is held, slowed or, after a deadlock, the plan stopped. TurtlebotRobot calls it
// at the control rate with the team's shared layer; it knows no ROS, so tests drive it with fake
// bases.
#pragma once

#include <cstddef>

#include "robots/turtlebot/trajectory_tracker.hpp"
#include "scanner/loop/safety_layer.hpp"

namespace omtscan::turtlebot {

struct SafetyOutcome {
  int blocker = -1;       // the teammate this robot holds for, -1: none
  double scale = 1.0;     // speed fraction applied
  bool deadlock = false;  // held deadlock_s by a teammate that stands still: plan stopped
};

/// Robot `self` at `base` is about to send `cmd` (from `tracker`); `dt` since its last tick.
/// `responsive` false (no fresh pose): the layer only learns it stands where it was last seen.
SafetyOutcome apply_safety(SafetyLayer& layer, std::size_t self, const Pose2& base,
                           TrajectoryTracker& tracker, TrackerCommand& cmd, double dt,
                           bool responsive = true);

}  // namespace omtscan::turtlebot
