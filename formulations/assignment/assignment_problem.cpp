#include "formulations/assignment/assignment_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace omtscan {

namespace {

bool finite_pose(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

std::string assignment_broken(const std::string& field, const std::string& what) {
  return "AssignmentProblem: " + field + " " + what;
}

}  // namespace

std::string AssignmentProblem::validate() const {
  if (geodesic == nullptr) return assignment_broken("geodesic", "must point to a GeodesicOracle");
  if (robots.empty()) return assignment_broken("robots", "must hold at least one robot");
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const std::string f = "robots[" + std::to_string(r) + "]";
    if (!finite_pose(robots[r].pose)) return assignment_broken(f + ".pose", "must be finite");
    if (!(std::isfinite(robots[r].speed) && robots[r].speed > 0.0)) {
      return assignment_broken(f + ".speed", "must be finite and > 0");
    }
  }
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    const std::string f = "tasks[" + std::to_string(t) + "]";
    if (!finite_pose(tasks[t].view)) return assignment_broken(f + ".view", "must be finite");
    if (!(std::isfinite(tasks[t].importance) && tasks[t].importance >= 0.0)) {
      return assignment_broken(f + ".importance", "must be finite and >= 0");
    }
  }
  if (!capacities.empty()) {
    if (capacities.size() != robots.size()) {
      return assignment_broken("capacities", "must be empty or hold one value per robot (" +
                                                 std::to_string(robots.size()) + "), got " +
                                                 std::to_string(capacities.size()));
    }
    for (std::size_t r = 0; r < capacities.size(); ++r) {
      if (!(std::isfinite(capacities[r]) && capacities[r] >= 0.0)) {
        return assignment_broken("capacities[" + std::to_string(r) + "]",
                                 "must be finite and >= 0");
      }
    }
  }
  return {};
}

void AssignmentProblem::require_valid() const {
  if (std::string e = validate(); !e.empty()) throw InvalidArgument(e);
}

std::vector<double> speed_capacities(const std::vector<AssignmentRobot>& robots,
                                     std::size_t tasks) {
  std::vector<double> c;
  if (robots.empty()) return c;
  double v_max = 0.0;
  for (const auto& r : robots) v_max = std::max(v_max, r.speed);
  const double share = static_cast<double>(tasks) / static_cast<double>(robots.size());
  c.reserve(robots.size());
  for (const auto& r : robots) c.push_back(v_max > 0.0 ? share * (r.speed / v_max) : 0.0);
  return c;
}

std::vector<double> AssignmentProblem::resolved_capacities() const {
  return capacities.empty() ? speed_capacities(robots, tasks.size()) : capacities;
}

int capacity_limit(double capacity) {
  if (!(capacity > 0.0)) return 0;
  // A capacity beyond int's range is no limit; casting it would be undefined (found by fuzzing).
  constexpr int kNoLimit = std::numeric_limits<int>::max();
  const double c = std::ceil(capacity - 1e-9);
  return c >= static_cast<double>(kNoLimit) ? kNoLimit : static_cast<int>(c);
}

}  // namespace omtscan
