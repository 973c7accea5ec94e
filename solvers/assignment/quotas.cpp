#include "solvers/assignment/quotas.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace omtscan {

std::vector<int> proportional_quotas(const std::vector<double>& weights, int total) {
  const std::size_t n = weights.size();
  std::vector<int> q(n, 0);
  if (n == 0 || total <= 0) return q;
  // Weights scaled by the largest first, so huge finite ones cannot overflow the sum into inf/inf.
  double w_max = 0.0;
  for (double w : weights) w_max = std::max(w_max, w);
  std::vector<double> scaled(n, 0.0);
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    scaled[i] = w_max > 0.0 ? std::max(0.0, weights[i]) / w_max : 0.0;
    sum += scaled[i];
  }
  std::vector<double> share(n);
  for (std::size_t i = 0; i < n; ++i) {
    share[i] = sum > 0.0 ? total * scaled[i] / sum : static_cast<double>(total) / n;
  }
  int given = 0;
  for (std::size_t i = 0; i < n; ++i) {
    q[i] = static_cast<int>(std::floor(share[i] + 1e-9));
    given += q[i];
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return share[a] - q[a] > share[b] - q[b]; });
  for (std::size_t k = 0; given < total; k = (k + 1) % n, ++given) ++q[order[k]];
  while (given > total) {  // only if rounding overshot (shares within 1e-9 of an integer)
    auto it = std::max_element(q.begin(), q.end());
    --*it;
    --given;
  }
  if (total >= static_cast<int>(n)) {
    for (std::size_t i = 0; i < n; ++i) {
      if (q[i] > 0) continue;
      auto it = std::max_element(q.begin(), q.end());
      --*it;
      q[i] = 1;
    }
  }
  return q;
}

}  // namespace omtscan
