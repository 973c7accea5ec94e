// The sequencer family: orders one robot's tasks (open path from the robot, or a closed tour).
#pragma once

#include <memory>
#include <string_view>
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
  virtual std::string_view name() const = 0;

  /// Validates the problem, solves, and checks the route (start first, every task exactly once,
  /// fixed end last; else kFailed with what is wrong and no order). Never throws for a bad
  /// problem: returns status kInvalidInput with validate()'s message. With fallbacks attached, a
  /// result that is not usable passes to the next fallback; the result taken records it
  /// (summary.fallback_from, summary.message).
  RoutingResult sequence(const RoutingProblem& problem) const;

  /// The fallbacks sequence() tries, in order (Registry::create_with_fallbacks attaches the
  /// declared ones); none by default.
  void set_fallbacks(std::vector<std::unique_ptr<Sequencer>> chain) {
    fallbacks_ = std::move(chain);
  }

 protected:
  /// The back-end proper: the order (node indices) and the summary. The problem is valid here.
  virtual RoutingResult solve(const RoutingProblem& problem) const = 0;

 private:
  RoutingResult sequence_alone(const RoutingProblem& problem) const;

  std::vector<std::unique_ptr<Sequencer>> fallbacks_;
};

}  // namespace omtscan
