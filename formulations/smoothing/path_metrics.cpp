#include "formulations/smoothing/path_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace omtscan {

double path_length(std::span<const Point2> path) {
  double l = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) l += distance(path[i], path[i + 1]);
  return l;
}

double max_curvature(std::span<const Point2> path) {
  // Drop repeated points so each turn is measured between real segments.
  std::vector<Point2> p;
  for (const Point2& q : path) {
    if (p.empty() || distance(p.back(), q) > 1e-9) p.push_back(q);
  }
  double best = 0.0;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Point2 a = p[i] - p[i - 1], b = p[i + 1] - p[i];
    const double turn = std::abs(std::atan2(a.cross(b), a.dot(b)));
    best = std::max(best, turn / (0.5 * (a.norm() + b.norm())));
  }
  return best;
}

double min_clearance(const DistanceField& eta, std::span<const Point2> path) {
  double m = std::numeric_limits<double>::infinity();
  for (const Point2& q : path) m = std::min(m, eta.value(q));
  return m;
}

}  // namespace omtscan
