// Task sources: what to scan next. One abstract interface; back-ends (views, frontier_points,
// known_scene) are created by name from task_source_registry() (scanner/tasks/registries.hpp).
#pragma once

#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/solve_status.hpp"
#include "core/vec3.hpp"

namespace omtscan {

struct PlanningMaps;

/// A camera pose worth reaching, with what it would bring.
struct TaskView {
  Pose2 view;               // camera at (x, y, h_s) looking along theta
  double importance = 0.0;  // expected uncertainty reduction, m^2 of surface
  double validness = 0.0;   // rho of the chosen (cell, bin); 0 for sources that do not use it
  Vec3 target{};            // the voxel (or frontier centroid) the view was chosen for
};

struct TaskSet {
  std::vector<TaskView> tasks;  // every task has importance above the context's threshold
  SolveSummary summary;         // kSuccess with tasks, kNoSolution when none is left
  int heads_examined = 0;       // queue heads (or frontier clusters) looked at
  int dropped_low_importance = 0;
  int unreachable = 0;  // heads / clusters with no reachable view position
};

struct TaskContext {
  std::vector<Pose2> robots;  // current poses; R = robots.size(); tasks must be reachable from one
  double threshold = 1.5;     // loop.termination_threshold, m^2
};

class TaskSource {
 public:
  virtual ~TaskSource() = default;
  /// Extracts the tasks of this interval. Never throws for an ordinary "nothing left"; throws
  /// InvalidArgument for inconsistent input (e.g. known_scene created without its reference).
  virtual TaskSet extract(const PlanningMaps& maps, const TaskContext& context) = 0;
  virtual std::string name() const = 0;
};

}  // namespace omtscan
