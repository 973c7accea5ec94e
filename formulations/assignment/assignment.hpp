// An assignment of tasks to robots: per robot an unordered set of task indices (kept sorted so
// that results compare and print stably), plus the tasks nobody takes this interval.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace omtscan {

struct Assignment {
  std::vector<std::vector<int>> tasks_of_robot;  // one sorted set per robot
  std::vector<int> unassigned;                   // sorted

  /// Every task unassigned.
  static Assignment empty(std::size_t robots, std::size_t tasks);
  /// From one label per task: the robot index, or -1 for unassigned.
  static Assignment from_labels(const std::vector<int>& robot_of_task, std::size_t robots);
  /// One label per task: the robot index, or -1 for unassigned (and for a task listed nowhere).
  std::vector<int> labels(std::size_t tasks) const;

  std::size_t assigned_count() const;

  bool operator==(const Assignment&) const = default;
};

/// Empty when `a` is a partition of tasks 0..tasks-1 over `robots` robot sets plus the unassigned
/// list (every task exactly once, indices in range, one set per robot); else what is wrong.
std::string check_partition(const Assignment& a, std::size_t robots, std::size_t tasks);

}  // namespace omtscan
