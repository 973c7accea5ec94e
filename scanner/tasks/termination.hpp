// The termination test (DESIGN section 5): the episode ends when no task with importance above
// the threshold can be reached by some robot.
#pragma once

#include <span>

#include "core/geometry.hpp"
#include "scanner/mapping/traversability.hpp"
#include "scanner/tasks/task_source.hpp"

namespace omtscan {

struct TerminationCheck {
  bool terminate = true;
  int reachable_tasks = 0;       // reachable tasks above the threshold
  double best_importance = 0.0;  // largest importance among them (m^2)
};

/// Reachability: geodesic on floor.traversable from the robots' snapped cells to the task's
/// snapped cell (snap radius 0.5 m).
TerminationCheck termination_test(std::span<const TaskView> tasks, const Traversability2D& floor,
                                  std::span<const Pose2> robots, double threshold = 1.5);

}  // namespace omtscan
