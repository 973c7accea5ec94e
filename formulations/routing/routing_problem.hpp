// One robot's routing problem: visit every task once on a path that starts at the robot.
// The order is the answer; how it was found is the business of solvers/routing/.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/enum_names.hpp"
#include "formulations/routing/distance_matrix.hpp"

namespace omtscan {

/// How a route ends.
enum class EndRule {
  kFree,    // open path, ends at whichever task is last (the planner's case)
  kFixed,   // open path that must end at `end` (one of the tasks)
  kClosed,  // tour: returns to the start (TSPLIB)
};
const EnumNames<EndRule>& end_rule_names();  // "free", "fixed", "closed"

struct RoutingProblem {
  int start = 0;           // node index of the robot (row of `distances`)
  std::vector<int> tasks;  // node indices to visit, each once; none equal to start
  EndRule end_rule = EndRule::kFree;
  int end = -1;              // kFixed only: the task node that must come last
  DistanceMatrix distances;  // symmetric, finite, >= 0 over every node used

  /// Empty when the problem is well formed, else which field is broken and why
  /// (e.g. "tasks[3]: node 7 appears twice").
  std::string validate() const;
  /// Throws InvalidArgument with validate()'s message when the problem is not well formed.
  void require_valid() const;

  /// Number of nodes on a route: the start plus the tasks.
  std::size_t route_size() const { return tasks.size() + 1; }

  /// Length of a route given as node indices (start first); closed tours add the way back.
  /// Does not check the route (see check_route).
  double route_length(std::span<const int> order) const;

  /// Empty when `order` is a valid route for this problem: start first, every task exactly once,
  /// nothing else, and the fixed end last for kFixed. Else what is wrong.
  std::string check_route(std::span<const int> order) const;
};

}  // namespace omtscan
