#include "solvers/routing/sequencer.hpp"

#include <string>

#include "solvers/fallback.hpp"

namespace omtscan {

RoutingResult Sequencer::sequence(const RoutingProblem& problem) const {
  if (fallbacks_.empty()) return sequence_alone(problem);
  return solver_detail::solve_with_fallbacks<RoutingResult>(
      fallbacks_.size() + 1, name(),
      [&](std::size_t k) {
        return k == 0 ? sequence_alone(problem) : fallbacks_[k - 1]->sequence(problem);
      },
      [](const RoutingResult& r) {
        return r.summary.usable() ? std::string() : r.summary.brief();
      });
}

RoutingResult Sequencer::sequence_alone(const RoutingProblem& problem) const {
  const std::string backend(name());
  if (const std::string err = problem.validate(); !err.empty()) {
    RoutingResult bad;
    bad.summary = SolveSummary::failure(backend, SolveStatus::kInvalidInput, err);
    return bad;
  }
  RoutingResult result = solve(problem);
  result.summary.backend = backend;
  if (!result.summary.usable()) {
    result.order.clear();
    return result;
  }
  if (const std::string err = problem.check_route(result.order); !err.empty()) {
    // A back-end bug, never a property of the input: report it rather than hand out a bad route.
    RoutingResult broken;
    broken.summary =
        SolveSummary::failure(backend, SolveStatus::kFailed, "not a valid route: " + err);
    return broken;
  }
  result.length = problem.route_length(result.order);
  return result;
}

}  // namespace omtscan
