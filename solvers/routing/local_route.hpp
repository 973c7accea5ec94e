// Internal: the nodes of one route renumbered 0..m-1 (0 = the start, then the tasks in problem
// order) with a dense local distance matrix, so that the algorithms work on small contiguous data.
#pragma once

#include <cstddef>
#include <vector>

#include "formulations/routing/routing_problem.hpp"

namespace omtscan::routing_detail {

struct LocalRoute {
  std::vector<int> nodes;    // local -> problem node; nodes[0] = start
  std::vector<double> dist;  // m x m row-major
  EndRule end_rule = EndRule::kFree;
  int end = -1;  // local index of the fixed end (kFixed), else -1

  explicit LocalRoute(const RoutingProblem& p);
  int size() const { return static_cast<int>(nodes.size()); }
  double operator()(int a, int b) const {
    return dist[static_cast<std::size_t>(a) * nodes.size() + b];
  }
  /// Route length of local ids, closed tours included.
  double length(const std::vector<int>& order) const;
  std::vector<int> to_nodes(const std::vector<int>& order) const;
};

}  // namespace omtscan::routing_detail
