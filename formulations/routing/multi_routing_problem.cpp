#include "formulations/routing/multi_routing_problem.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace omtscan {

const EnumNames<MultiObjective>& multi_objective_names() {
  static const EnumNames<MultiObjective> names(
      "objective", {{MultiObjective::kMinSum, "min_sum"}, {MultiObjective::kMinMax, "min_max"}});
  return names;
}

std::string MultiRoutingProblem::validate() const {
  const auto n = static_cast<long long>(distances.size());
  if (robot_starts.empty()) return "robot_starts: at least one robot is needed";
  std::unordered_map<int, std::string> owner;  // node -> field that uses it
  for (std::size_t r = 0; r < robot_starts.size(); ++r) {
    const int s = robot_starts[r];
    if (s < 0 || s >= n)
      return fmt::format("robot_starts[{}]: node {} outside the {} x {} distance matrix", r, s, n,
                         n);
    const std::string me = fmt::format("robot_starts[{}]", r);
    if (auto [it, fresh] = owner.emplace(s, me); !fresh)
      return fmt::format("{}: node {} is also {}", me, s, it->second);
  }
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    const int t = tasks[k];
    if (t < 0 || t >= n)
      return fmt::format("tasks[{}]: node {} outside the {} x {} distance matrix", k, t, n, n);
    const std::string me = fmt::format("tasks[{}]", k);
    if (auto [it, fresh] = owner.emplace(t, me); !fresh)
      return fmt::format("{}: node {} is also {}", me, t, it->second);
  }
  if (!task_positions.empty() && task_positions.size() != tasks.size()) {
    return fmt::format("task_positions: {} positions for {} tasks (give none or one per task)",
                       task_positions.size(), tasks.size());
  }
  for (std::size_t k = 0; k < task_positions.size(); ++k) {
    if (!std::isfinite(task_positions[k].x) || !std::isfinite(task_positions[k].y)) {
      return fmt::format("task_positions[{}]: not finite", k);
    }
  }
  std::vector<int> nodes(robot_starts);
  nodes.insert(nodes.end(), tasks.begin(), tasks.end());
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    const auto i = static_cast<std::size_t>(nodes[a]);
    if (distances(i, i) != 0.0)
      return fmt::format("distances({0}, {0}): diagonal must be 0, got {1}", i, distances(i, i));
    for (std::size_t b = a + 1; b < nodes.size(); ++b) {
      const auto j = static_cast<std::size_t>(nodes[b]);
      const double dij = distances(i, j), dji = distances(j, i);
      if (!std::isfinite(dij) || dij < 0.0)
        return fmt::format("distances({}, {}): must be finite and >= 0, got {}", i, j, dij);
      if (std::abs(dij - dji) > 1e-9 * std::max(1.0, std::abs(dij))) {
        return fmt::format("distances: not symmetric at ({}, {}): {} vs {}", i, j, dij, dji);
      }
    }
  }
  return {};
}

void MultiRoutingProblem::require_valid() const {
  if (std::string e = validate(); !e.empty()) throw InvalidArgument(e);
}

double MultiRoutingProblem::route_length(std::span<const int> route) const {
  double len = 0.0;
  for (std::size_t k = 1; k < route.size(); ++k) {
    len += distances(static_cast<std::size_t>(route[k - 1]), static_cast<std::size_t>(route[k]));
  }
  return len;
}

double MultiRoutingProblem::cost(const std::vector<std::vector<int>>& routes) const {
  double sum = 0.0, worst = 0.0;
  for (const auto& r : routes) {
    const double len = route_length(r);
    sum += len;
    worst = std::max(worst, len);
  }
  return objective == MultiObjective::kMinSum ? sum : worst;
}

std::string MultiRoutingProblem::check_routes(const std::vector<std::vector<int>>& routes) const {
  if (std::string e = check_partial_routes(routes); !e.empty()) return e;
  std::unordered_map<int, int> visited;
  for (const auto& route : routes) {
    for (std::size_t k = 1; k < route.size(); ++k) visited[route[k]] = 1;
  }
  for (int t : tasks) {
    if (!visited.count(t)) return fmt::format("task node {} is in no route", t);
  }
  return {};
}

std::string MultiRoutingProblem::check_partial_routes(
    const std::vector<std::vector<int>>& routes) const {
  if (routes.size() != robot_starts.size()) {
    return fmt::format("{} routes for {} robots", routes.size(), robot_starts.size());
  }
  std::unordered_map<int, int> pending;  // task node -> 1 while unvisited
  for (int t : tasks) pending[t] = 1;
  for (std::size_t r = 0; r < routes.size(); ++r) {
    const auto& route = routes[r];
    if (route.empty() || route.front() != robot_starts[r]) {
      return fmt::format("route {} does not start at its robot's node {}", r, robot_starts[r]);
    }
    for (std::size_t k = 1; k < route.size(); ++k) {
      auto it = pending.find(route[k]);
      if (it == pending.end() || it->second == 0) {
        return fmt::format("route {}[{}]: node {} is not an unvisited task", r, k, route[k]);
      }
      it->second = 0;
    }
  }
  return {};
}

}  // namespace omtscan
