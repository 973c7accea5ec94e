#include "solvers/routing/dispatcher.hpp"

#include <algorithm>

namespace omtscan {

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
