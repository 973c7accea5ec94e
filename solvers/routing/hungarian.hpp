// Internal: assignment problems for the dispatchers. min_cost_assignment forwards to the shared
// Kuhn-Munkres in solvers/assignment/hungarian.hpp; the bottleneck (min-max) variant is routing's
// own.
#pragma once

#include <vector>

namespace omtscan::routing_detail {

/// rows <= cols; cost row-major rows x cols (finite). Returns the column of each row, all distinct,
/// minimising the summed cost.
std::vector<int> min_cost_assignment(int rows, int cols, const std::vector<double>& cost);

/// Among assignments whose largest cost is smallest, one of least summed cost (min-max objective).
std::vector<int> bottleneck_assignment(int rows, int cols, const std::vector<double>& cost);

}  // namespace omtscan::routing_detail
