// The sequencer family: orders one robot's tasks (open path from the robot, or a closed tour).
#pragma once

#include <vector>

#include "core/solve_status.hpp"
#include "formulations/routing/routing_problem.hpp"

namespace omtscan {

struct RoutingResult {
  std::vector<int>
      order;  // node indices: start first, each task once, fixed end last; empty unless usable
  double length = 0.0;  // RoutingProblem::route_length(order)
  SolveSummary summary;
};

class Sequencer {
 public:
  virtual ~Sequencer() = default;
  /// Never throws for a bad problem: returns status kInvalidInput with validate()'s message.
  virtual RoutingResult sequence(const RoutingProblem& problem) const = 0;
};

}  // namespace omtscan
