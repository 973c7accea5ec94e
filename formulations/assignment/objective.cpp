#include "formulations/assignment/objective.hpp"

#include "core/error.hpp"

namespace omtscan {

std::optional<Cell> robot_centroid(const AssignmentGeodesics& geo, std::size_t robot,
                                   const std::vector<int>& tasks) {
  return geo.snapped_mean(tasks, geo.robot_field(robot));
}

ObjectiveTerms evaluate_objective(const AssignmentGeodesics& geo, const Assignment& a) {
  if (const std::string e = check_partition(a, geo.robots(), geo.tasks()); !e.empty()) {
    throw InvalidArgument("evaluate_objective: the assignment " + e);
  }
  ObjectiveTerms out;
  out.centroids.resize(geo.robots());
  out.centroid_points.resize(geo.robots());
  out.per_robot.assign(geo.robots(), 0.0);
  for (std::size_t r = 0; r < geo.robots(); ++r) {
    const std::vector<int>& set = a.tasks_of_robot[r];
    const double dev = static_cast<double>(set.size()) - geo.capacities()[r];
    out.balance += dev * dev;
    out.per_robot[r] = dev * dev;
    if (set.empty()) continue;
    const std::optional<Cell> w = robot_centroid(geo, r, set);
    if (!w) {  // the robot is off the map: none of its tasks is reachable
      out.compactness = out.approach = out.per_robot[r] = kUnreachable;
      continue;
    }
    out.centroids[r] = w;
    out.centroid_points[r] = geo.geometry().cell_center(*w);
    const double approach = geo.robot_to_cell(r, *w);
    double compact = 0.0;
    for (int t : set) compact += geo.task_to_cell(static_cast<std::size_t>(t), *w);
    out.approach += approach;
    out.compactness += compact;
    out.per_robot[r] += approach + compact;
  }
  return out;
}

ObjectiveTerms evaluate_objective(const AssignmentProblem& problem, const Assignment& a) {
  const AssignmentGeodesics geo(problem);
  return evaluate_objective(geo, a);
}

}  // namespace omtscan
