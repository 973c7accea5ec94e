#include "solvers/routing/sequencer_base.hpp"

#include <fmt/format.h>

namespace omtscan::routing_detail {

RoutingResult SequencerBase::sequence(const RoutingProblem& problem) const {
  RoutingResult result;
  if (const std::string err = problem.validate(); !err.empty()) {
    result.summary = SolveSummary::failure(name_, SolveStatus::kInvalidInput, err);
    return result;
  }
  const LocalRoute local(problem);
  std::vector<int> order;
  std::string note;
  if (local.size() <= 2) {
    for (int i = 0; i < local.size(); ++i) order.push_back(i);
    note = "trivial";
  } else {
    order = construct(local, note);
  }
  const PolishStats stats = polish_local(local, order, polish_);
  if (!polish_.moves.empty() && local.size() >= 3) {
    note += fmt::format("; polish {} moves, {:.6g} -> {:.6g}", stats.improvements, stats.before,
                        stats.after);
  }
  result.order = local.to_nodes(order);
  result.length = problem.route_length(result.order);
  if (const std::string err = problem.check_route(result.order); !err.empty()) {
    // A construction bug, never a property of the input: report it rather than hand out a bad
    // route.
    result.summary = SolveSummary::failure(name_, SolveStatus::kFailed, "internal error: " + err);
    result.order.clear();
    return result;
  }
  result.summary = SolveSummary::success(name_, stats.improvements, note);
  return result;
}

}  // namespace omtscan::routing_detail
