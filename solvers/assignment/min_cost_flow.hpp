// min_cost_flow (beyond the paper): the exact capacitated transportation optimum. Tasks have unit
// mass, robot r takes at most ceil(C_r) tasks, a task may go only to robots that reach it, and as
// many tasks as capacity allows are assigned (solve_transport's default unassigned cost).
//   cost `robot`:    one transport with cost gamma(R_r, T_t);
//   cost `centroid`: iterated: transport with cost gamma(T_t, w_r), w_r the snapped centroids of
//                    the previous solution (the robots' cells at first), until the assignment
//                    repeats or max_iterations; the iterate of lowest OMT objective is returned.
// The result's linear_optimum is the transport optimum of the returned iterate.
#pragma once

#include <optional>
#include <vector>

#include "core/enum_names.hpp"
#include "solvers/assignment/assigner.hpp"
#include "solvers/assignment/transport.hpp"

namespace omtscan {

enum class FlowCost { kRobot, kCentroid };
const EnumNames<FlowCost>& flow_cost_names();

struct MinCostFlowOptions {
  FlowCost cost = FlowCost::kCentroid;
  int max_iterations = 20;
};

/// The transportation problem of an assignment problem: capacities ceil(C_r), cost gamma(T_t, w_r)
/// for the given centres, or gamma(R_r, T_t) where a centre is nullopt (and for all robots when
/// `centres` is empty); kUnreachable where robot r cannot reach task t.
TransportProblem assignment_transport_problem(const AssignmentGeodesics& geo,
                                              const std::vector<std::optional<Cell>>& centres = {});

class MinCostFlowAssigner final : public Assigner {
 public:
  explicit MinCostFlowAssigner(MinCostFlowOptions options = {});
  std::string_view name() const override { return "min_cost_flow"; }

 protected:
  AssignmentResult solve(const AssignmentGeodesics& geo) const override;

 private:
  MinCostFlowOptions options_;
};

}  // namespace omtscan
