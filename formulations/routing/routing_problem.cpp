#include "formulations/routing/routing_problem.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace omtscan {

const EnumNames<EndRule>& end_rule_names() {
  static const EnumNames<EndRule> names(
      "end rule",
      {{EndRule::kFree, "free"}, {EndRule::kFixed, "fixed"}, {EndRule::kClosed, "closed"}});
  return names;
}

namespace {

// Checks the distances among `nodes`: finite, non-negative, symmetric, zero diagonal. Empty if
// fine.
std::string check_distances(const DistanceMatrix& d, std::span<const int> nodes) {
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    const auto i = static_cast<std::size_t>(nodes[a]);
    if (d(i, i) != 0.0)
      return fmt::format("distances({0}, {0}): diagonal must be 0, got {1}", i, d(i, i));
    for (std::size_t b = a + 1; b < nodes.size(); ++b) {
      const auto j = static_cast<std::size_t>(nodes[b]);
      const double dij = d(i, j), dji = d(j, i);
      if (!std::isfinite(dij) || dij < 0.0) {
        return fmt::format("distances({}, {}): must be finite and >= 0, got {}", i, j, dij);
      }
      if (std::abs(dij - dji) > 1e-9 * std::max(1.0, std::abs(dij))) {
        return fmt::format("distances: not symmetric at ({}, {}): {} vs {}", i, j, dij, dji);
      }
    }
  }
  return {};
}

}  // namespace

std::string RoutingProblem::validate() const {
  const auto n = static_cast<long long>(distances.size());
  if (start < 0 || start >= n)
    return fmt::format("start: node {} outside the {} x {} distance matrix", start, n, n);
  std::unordered_set<int> seen;
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    const int t = tasks[k];
    if (t < 0 || t >= n)
      return fmt::format("tasks[{}]: node {} outside the {} x {} distance matrix", k, t, n, n);
    if (t == start) return fmt::format("tasks[{}]: node {} is the start", k, t);
    if (!seen.insert(t).second) return fmt::format("tasks[{}]: node {} appears twice", k, t);
  }
  if (end_rule == EndRule::kFixed) {
    if (!seen.count(end))
      return fmt::format("end: node {} is not one of the tasks (end rule 'fixed')", end);
  }
  std::vector<int> nodes{start};
  nodes.insert(nodes.end(), tasks.begin(), tasks.end());
  return check_distances(distances, nodes);
}

void RoutingProblem::require_valid() const {
  if (std::string e = validate(); !e.empty()) throw InvalidArgument(e);
}

double RoutingProblem::route_length(std::span<const int> order) const {
  double len = 0.0;
  for (std::size_t k = 1; k < order.size(); ++k) {
    len += distances(static_cast<std::size_t>(order[k - 1]), static_cast<std::size_t>(order[k]));
  }
  if (end_rule == EndRule::kClosed && order.size() > 1) {
    len +=
        distances(static_cast<std::size_t>(order.back()), static_cast<std::size_t>(order.front()));
  }
  return len;
}

std::string RoutingProblem::check_route(std::span<const int> order) const {
  if (order.size() != route_size()) {
    return fmt::format("route has {} nodes, expected {} (start + {} tasks)", order.size(),
                       route_size(), tasks.size());
  }
  if (order.front() != start)
    return fmt::format("route starts at node {}, not at the start {}", order.front(), start);
  std::unordered_set<int> want(tasks.begin(), tasks.end());
  for (std::size_t k = 1; k < order.size(); ++k) {
    if (!want.erase(order[k]))
      return fmt::format("route[{}]: node {} is not an unvisited task", k, order[k]);
  }
  if (end_rule == EndRule::kFixed && order.back() != end) {
    return fmt::format("route ends at node {}, not at the fixed end {}", order.back(), end);
  }
  return {};
}

}  // namespace omtscan
