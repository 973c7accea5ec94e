// The dispatcher family: joint assignment and routing for all robots (genetic mTSP, AmTSP).
#pragma once

#include <vector>

#include "core/solve_status.hpp"
#include "formulations/routing/multi_routing_problem.hpp"

namespace omtscan {

struct DispatchResult {
  /// One open route per robot as node indices, its start first (just the start when it got
  /// nothing).
  std::vector<std::vector<int>> routes;
  std::vector<double> lengths;  // per robot
  double total_length = 0.0;    // sum of lengths
  double makespan = 0.0;        // longest route
  SolveSummary summary;
};

class Dispatcher {
 public:
  virtual ~Dispatcher() = default;
  /// Never throws for a bad problem: returns status kInvalidInput with validate()'s message.
  virtual DispatchResult dispatch(const MultiRoutingProblem& problem) const = 0;
};

/// Fills lengths, total_length and makespan of `result` from its routes.
void measure_routes(const MultiRoutingProblem& problem, DispatchResult& result);

}  // namespace omtscan
