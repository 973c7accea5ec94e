// The dispatcher family: joint assignment and routing for all robots (genetic mTSP, AmTSP).
#pragma once

#include <memory>
#include <string_view>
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
  virtual std::string_view name() const = 0;

  /// Validates the problem, solves, and checks the routes (one per robot, each starting at its
  /// robot's start, after it only task nodes, each task at most once; else kFailed with what is
  /// wrong and no routes). Never throws for a bad problem: returns status kInvalidInput with
  /// validate()'s message. With fallbacks attached (none is declared today), a result that is not
  /// usable passes to the next fallback; the result taken records it (summary.fallback_from,
  /// summary.message).
  DispatchResult dispatch(const MultiRoutingProblem& problem) const;

  /// The fallbacks dispatch() tries, in order (Registry::create_with_fallbacks attaches the
  /// declared ones); none by default.
  void set_fallbacks(std::vector<std::unique_ptr<Dispatcher>> chain) {
    fallbacks_ = std::move(chain);
  }

 protected:
  /// The back-end proper: routes, their measures and the summary. The problem is valid here.
  virtual DispatchResult solve(const MultiRoutingProblem& problem) const = 0;

 private:
  DispatchResult dispatch_alone(const MultiRoutingProblem& problem) const;

  std::vector<std::unique_ptr<Dispatcher>> fallbacks_;
};

/// Fills lengths, total_length and makespan of `result` from its routes.
void measure_routes(const MultiRoutingProblem& problem, DispatchResult& result);

}  // namespace omtscan
