#include "solvers/assignment/greedy.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace omtscan {

GreedyAssigner::GreedyAssigner(GreedyOptions options) : options_(options) {
  if (options_.targets < 1) throw InvalidArgument("greedy: targets must be >= 1");
}

AssignmentResult GreedyAssigner::solve(const AssignmentGeodesics& geo) const {
  const std::size_t R = geo.robots(), K = geo.tasks();
  const double floor_m = geo.geometry().resolution;
  std::vector<int> label(K, -1), last(R, -1);
  auto distance_from = [&](std::size_t r, std::size_t t) {
    if (last[r] < 0) return geo.robot_task(r, t);
    const auto& c = geo.task_cell(t);
    return c ? geo.task_to_cell(static_cast<std::size_t>(last[r]), *c) : kUnreachable;
  };
  int steps = 0;
  for (int step = 0; step < options_.targets; ++step) {
    std::vector<char> served(R, 0);
    bool any = false;
    while (true) {
      double best = -1.0;
      std::size_t br = 0, bt = 0;
      for (std::size_t r = 0; r < R; ++r) {
        if (served[r]) continue;
        for (std::size_t t = 0; t < K; ++t) {
          if (label[t] >= 0) continue;
          const double d = distance_from(r, t);
          if (!std::isfinite(d)) continue;
          const double score = geo.problem().tasks[t].importance / std::max(d, floor_m);
          if (score > best) {
            best = score;
            br = r;
            bt = t;
          }
        }
      }
      if (best < 0.0) break;
      label[bt] = static_cast<int>(br);
      last[br] = static_cast<int>(bt);
      served[br] = 1;
      any = true;
    }
    if (!any) break;
    ++steps;
  }
  AssignmentResult result;
  result.assignment = Assignment::from_labels(label, R);
  result.respects_capacities = true;
  for (std::size_t r = 0; r < R; ++r) {
    if (static_cast<int>(result.assignment.tasks_of_robot[r].size()) >
        capacity_limit(geo.capacities()[r])) {
      result.respects_capacities = false;
    }
  }
  result.summary = SolveSummary::success("", steps);
  return result;
}

}  // namespace omtscan
