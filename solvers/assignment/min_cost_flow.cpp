#include "solvers/assignment/min_cost_flow.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace omtscan {

const EnumNames<FlowCost>& flow_cost_names() {
  static const EnumNames<FlowCost> names(
      "min_cost_flow cost", {{FlowCost::kRobot, "robot"}, {FlowCost::kCentroid, "centroid"}});
  return names;
}

TransportProblem assignment_transport_problem(const AssignmentGeodesics& geo,
                                              const std::vector<std::optional<Cell>>& centres) {
  TransportProblem p;
  p.robots = static_cast<int>(geo.robots());
  p.tasks = static_cast<int>(geo.tasks());
  p.cost.assign(geo.robots() * geo.tasks(), kUnreachable);
  for (std::size_t r = 0; r < geo.robots(); ++r) {
    p.capacity.push_back(capacity_limit(geo.capacities()[r]));
    const bool at_centre = r < centres.size() && centres[r].has_value();
    for (std::size_t t = 0; t < geo.tasks(); ++t) {
      if (!geo.reachable(r, t)) continue;
      p.cost[r * geo.tasks() + t] =
          at_centre ? geo.task_to_cell(t, *centres[r]) : geo.robot_task(r, t);
    }
  }
  return p;
}

MinCostFlowAssigner::MinCostFlowAssigner(MinCostFlowOptions options) : options_(options) {
  if (options_.max_iterations < 1)
    throw InvalidArgument("min_cost_flow: max_iterations must be >= 1");
}

AssignmentResult MinCostFlowAssigner::solve(const AssignmentGeodesics& geo) const {
  const int cap = options_.cost == FlowCost::kRobot ? 1 : options_.max_iterations;
  AssignmentResult best;
  double best_total = kUnreachable;
  std::vector<std::optional<Cell>> centres;
  std::vector<int> previous;
  std::vector<double> history;
  bool repeated = options_.cost == FlowCost::kRobot;
  int it = 0;
  while (it < cap) {
    ++it;
    const TransportProblem tp = assignment_transport_problem(geo, centres);
    const TransportSolution sol = solve_transport(tp);
    if (!sol.optimal) {
      best.assignment = Assignment::empty(geo.robots(), geo.tasks());
      best.summary = SolveSummary::failure("", SolveStatus::kFailed,
                                           "network simplex did not find an optimum");
      return best;
    }
    const Assignment a = Assignment::from_labels(sol.robot_of_task, geo.robots());
    const ObjectiveTerms obj = evaluate_objective(geo, a);
    history.push_back(obj.total());
    // The first iterate is always kept: its objective may be infinite (an unreachable task, or a
    // capacity so large that the balance term overflows), and inf >= inf would drop it.
    if (it == 1 || obj.total() < best_total) {
      best_total = obj.total();
      best.assignment = a;
      best.linear_optimum = sol.cost;
    }
    if (sol.robot_of_task == previous) {
      repeated = true;
      break;
    }
    previous = sol.robot_of_task;
    centres = obj.centroids;
  }
  best.objective_history = options_.cost == FlowCost::kRobot ? std::vector<double>{} : history;
  best.respects_capacities = true;
  best.summary = repeated ? SolveSummary::success("", it)
                          : SolveSummary::failure("", SolveStatus::kApproximate,
                                                  "stopped at the iteration cap");
  best.summary.iterations = it;
  return best;
}

}  // namespace omtscan
