#include "formulations/smoothing/path_clearance.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace omtscan {

ClearanceChecker::ClearanceChecker(const DistanceField& eta, double clearance,
                                   std::span<const Point2> raw_route,
                                   const Grid2D<std::uint8_t>* traversable)
    : eta_(eta), traversable_(traversable), clearance_(clearance) {
  if (traversable_ && !(traversable_->geometry() == eta_.grid().geometry())) {
    throw InvalidArgument("ClearanceChecker: traversable and eta grids differ in geometry");
  }
  const GridGeometry& g = eta_.grid().geometry();
  auto add = [&](Cell c) {
    if (g.in_bounds(c)) route_cells_.push_back(g.index(c));
    return true;
  };
  if (raw_route.size() == 1) add(g.world_to_cell(raw_route[0]));
  for (std::size_t i = 0; i + 1 < raw_route.size(); ++i) {
    for_each_cell_on_segment(g, raw_route[i], raw_route[i + 1], add);
  }
  std::sort(route_cells_.begin(), route_cells_.end());
  route_cells_.erase(std::unique(route_cells_.begin(), route_cells_.end()), route_cells_.end());
}

bool ClearanceChecker::cell_allowed(Cell c) const {
  const Grid2D<double>& grid = eta_.grid();
  if (!grid.in_bounds(c)) return false;
  if (grid[c] >= clearance_ && (!traversable_ || (*traversable_)[c])) return true;
  return std::binary_search(route_cells_.begin(), route_cells_.end(), grid.geometry().index(c));
}

bool ClearanceChecker::segment_allowed(Point2 a, Point2 b) const {
  return for_each_cell_on_segment(eta_.grid().geometry(), a, b,
                                  [this](Cell c) { return cell_allowed(c); });
}

bool ClearanceChecker::path_allowed(std::span<const Point2> path) const {
  if (path.size() == 1) return point_allowed(path[0]);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    if (!segment_allowed(path[i], path[i + 1])) return false;
  }
  return true;
}

std::size_t enforce_clearance(const ClearanceChecker& checker, std::span<const Point2> raw,
                              std::vector<Point2>& path) {
  const std::size_t n = path.size();
  if (n == 0 || raw.size() != n) return 0;
  std::vector<Point2> target = path;  // the smoothed positions the blend starts from
  std::vector<double> alpha(n, 1.0);
  std::vector<char> bad(n, 0), moved(n, 0);
  constexpr int kHalvings = 4;  // 1, 1/2, 1/4, 1/8, 1/16, then the raw sample
  // Every round lowers at least one alpha; each can be lowered kHalvings + 1 times.
  for (std::size_t round = 0; round <= n * (kHalvings + 1) + 1; ++round) {
    std::fill(bad.begin(), bad.end(), 0);
    bool any = false;
    if (n == 1 && !checker.point_allowed(path[0])) bad[0] = any = true;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      if (!checker.segment_allowed(path[i], path[i + 1])) {
        // Blame the end(s) that moved away from the raw route.
        if (alpha[i] > 0.0) bad[i] = 1;
        if (alpha[i + 1] > 0.0) bad[i + 1] = 1;
        any = true;
      }
    }
    if (!any) break;
    for (std::size_t i = 0; i < n; ++i) {
      if (!bad[i]) continue;
      moved[i] = 1;
      alpha[i] = alpha[i] > 1.0 / (1 << kHalvings) ? 0.5 * alpha[i] : 0.0;
      path[i] = raw[i] + (target[i] - raw[i]) * alpha[i];
    }
  }
  return static_cast<std::size_t>(std::count(moved.begin(), moved.end(), 1));
}

}  // namespace omtscan
