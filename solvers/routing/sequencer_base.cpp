#include "solvers/routing/sequencer_base.hpp"

#include <fmt/format.h>

namespace omtscan::routing_detail {

RoutingResult SequencerBase::solve(const RoutingProblem& problem) const {
  RoutingResult result;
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
  result.summary = SolveSummary::success(name_, stats.improvements, note);
  return result;
}

}  // namespace omtscan::routing_detail
