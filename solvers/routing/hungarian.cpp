#include "solvers/routing/hungarian.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>

#include "solvers/assignment/hungarian.hpp"

namespace omtscan::routing_detail {

std::vector<int> min_cost_assignment(int rows, int cols, const std::vector<double>& cost) {
  if (rows == 0) return {};
  return hungarian(cost, rows, cols);  // the one Kuhn-Munkres implementation (solvers/assignment)
}

std::vector<int> bottleneck_assignment(int rows, int cols, const std::vector<double>& cost) {
  if (rows == 0) return {};
  std::vector<double> levels(cost);
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  double total = 0.0;
  for (double c : cost) total += c;
  const double big = 2.0 * total + 1.0;  // more than any assignment of allowed pairs
  auto solve_under = [&](double level, std::vector<int>& out) {
    std::vector<double> c(cost);
    for (double& x : c) {
      if (x > level) x = big;
    }
    out = min_cost_assignment(rows, cols, c);
    for (int i = 0; i < rows; ++i) {
      if (cost[static_cast<std::size_t>(i) * cols + out[i]] > level) return false;
    }
    return true;
  };
  // The largest level always admits an assignment; binary search the smallest that does.
  std::size_t lo = 0, hi = levels.size() - 1;
  std::vector<int> best;
  solve_under(levels[hi], best);
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    std::vector<int> cand;
    if (solve_under(levels[mid], cand)) {
      hi = mid;
      best = std::move(cand);
    } else {
      lo = mid + 1;
    }
  }
  return best;
}

}  // namespace omtscan::routing_detail
