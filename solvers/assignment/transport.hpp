// The capacitated transportation problem behind min_cost_flow: tasks of unit mass, robots with
// integer capacities, a cost per (robot, task) pair (infinite = forbidden), and a cost for every
// task left unassigned. Solved exactly by LEMON's NetworkSimplex (kept out of this header).
#pragma once

#include <vector>

namespace omtscan {

struct TransportProblem {
  int robots = 0;
  int tasks = 0;
  std::vector<double> cost;   // robots x tasks, row-major; kUnreachable forbids the pair
  std::vector<int> capacity;  // per robot, >= 0
  /// Cost of leaving one task unassigned; a negative value means default_unassigned_cost().
  double unassigned_cost = -1.0;

  /// Throws InvalidArgument naming the broken field.
  void validate() const;
  double cost_of(int robot, int task) const {
    return cost[static_cast<std::size_t>(robot) * tasks + task];
  }
  /// 1 + the sum over tasks of their largest finite cost: larger than any saving from leaving a
  /// task out, so the optimum assigns as many tasks as the capacities and reachability allow and,
  /// among those, the cheapest.
  double default_unassigned_cost() const;
  double effective_unassigned_cost() const {
    return unassigned_cost < 0.0 ? default_unassigned_cost() : unassigned_cost;
  }
};

struct TransportSolution {
  std::vector<int> robot_of_task;  // -1 = unassigned
  double cost = 0.0;               // transport_cost(problem, robot_of_task)
  bool optimal = false;            // false only if the network simplex failed
};

/// The exact optimum. Costs are rounded to integers internally (micrometre-like resolution, scaled
/// down only if needed to stay clear of 64-bit overflow), so `cost` is optimal to within
/// tasks * (largest cost * 1e-6) or better.
TransportSolution solve_transport(const TransportProblem& problem);

/// The cost of a labelling under the problem: sum of chosen pair costs + unassigned cost for each
/// -1; kUnreachable when it uses a forbidden pair or exceeds a capacity.
double transport_cost(const TransportProblem& problem, const std::vector<int>& robot_of_task);

}  // namespace omtscan
