#include "solvers/routing/dispatcher.hpp"

#include <algorithm>
#include <string>

#include "solvers/fallback.hpp"

namespace omtscan {

DispatchResult Dispatcher::dispatch(const MultiRoutingProblem& problem) const {
  if (fallbacks_.empty()) return dispatch_alone(problem);
  return solver_detail::solve_with_fallbacks<DispatchResult>(
      fallbacks_.size() + 1, name(),
      [&](std::size_t k) {
        return k == 0 ? dispatch_alone(problem) : fallbacks_[k - 1]->dispatch(problem);
      },
      [](const DispatchResult& r) {
        return r.summary.usable() ? std::string() : r.summary.brief();
      });
}

DispatchResult Dispatcher::dispatch_alone(const MultiRoutingProblem& problem) const {
  const std::string backend(name());
  if (const std::string err = problem.validate(); !err.empty()) {
    DispatchResult bad;
    bad.summary = SolveSummary::failure(backend, SolveStatus::kInvalidInput, err);
    return bad;
  }
  DispatchResult result = solve(problem);
  result.summary.backend = backend;
  if (!result.summary.usable()) return result;
  if (const std::string err = problem.check_partial_routes(result.routes); !err.empty()) {
    // A back-end bug, never a property of the input: report it rather than hand out bad routes.
    DispatchResult broken;
    broken.summary =
        SolveSummary::failure(backend, SolveStatus::kFailed, "not valid routes: " + err);
    return broken;
  }
  return result;
}

void measure_routes(const MultiRoutingProblem& problem, DispatchResult& result) {
  result.lengths.clear();
  result.total_length = result.makespan = 0.0;
  for (const auto& route : result.routes) {
    const double len = problem.route_length(route);
    result.lengths.push_back(len);
    result.total_length += len;
    result.makespan = std::max(result.makespan, len);
  }
}

}  // namespace omtscan
