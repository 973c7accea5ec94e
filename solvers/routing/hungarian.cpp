#include "solvers/routing/hungarian.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>

namespace omtscan::routing_detail {

std::vector<int> min_cost_assignment(int rows, int cols, const std::vector<double>& cost) {
  if (rows == 0) return {};
  const double inf = std::numeric_limits<double>::infinity();
  // 1-based arrays as in the classic formulation; column 0 is a virtual start.
  std::vector<double> u(static_cast<std::size_t>(rows) + 1, 0.0),
      v(static_cast<std::size_t>(cols) + 1, 0.0);
  std::vector<int> p(static_cast<std::size_t>(cols) + 1, 0),
      way(static_cast<std::size_t>(cols) + 1, 0);
  auto a = [&](int i, int j) { return cost[static_cast<std::size_t>(i - 1) * cols + (j - 1)]; };
  for (int i = 1; i <= rows; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(static_cast<std::size_t>(cols) + 1, inf);
    std::vector<char> used(static_cast<std::size_t>(cols) + 1, 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= cols; ++j) {
        if (used[j]) continue;
        const double cur = a(i0, j) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= cols; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> col_of(static_cast<std::size_t>(rows), -1);
  for (int j = 1; j <= cols; ++j) {
    if (p[j] != 0) col_of[p[j] - 1] = j - 1;
  }
  return col_of;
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
