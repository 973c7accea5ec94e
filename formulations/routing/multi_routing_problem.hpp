// The joint problem of dispatchers (genetic mTSP, AmTSP): split the tasks among R robots and order
// each robot's share as an open path from its own start.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/enum_names.hpp"
#include "core/geometry.hpp"
#include "formulations/routing/distance_matrix.hpp"

namespace omtscan {

enum class MultiObjective {
  kMinSum,  // total length of all routes (energy)
  kMinMax,  // longest route (makespan)
};
const EnumNames<MultiObjective>& multi_objective_names();  // "min_sum", "min_max"

struct MultiRoutingProblem {
  std::vector<int> robot_starts;       // node index of each robot's start, one per robot
  std::vector<int> tasks;              // node indices to visit, each by exactly one robot
  DistanceMatrix distances;            // one symmetric matrix over all nodes
  std::vector<Point2> task_positions;  // optional: empty, or the position of each task (k-means)
  MultiObjective objective = MultiObjective::kMinSum;

  /// Empty when well formed, else the broken field and why.
  std::string validate() const;
  /// Throws InvalidArgument with validate()'s message when the problem is not well formed.
  void require_valid() const;

  std::size_t robot_count() const { return robot_starts.size(); }
  /// Length of one open route given as node indices (robot start first).
  double route_length(std::span<const int> route) const;
  /// The objective value of a set of routes (one per robot).
  double cost(const std::vector<std::vector<int>>& routes) const;
  /// Empty when `routes` has one route per robot, each starting at its robot, and every task
  /// appears in exactly one route exactly once (and nothing else appears). Else what is wrong.
  std::string check_routes(const std::vector<std::vector<int>>& routes) const;
  /// Like check_routes, but a task may be in no route (the dispatcher contract): one route per
  /// robot, each starting at its robot, after it only task nodes, each task at most once.
  std::string check_partial_routes(const std::vector<std::vector<int>>& routes) const;
};

}  // namespace omtscan
