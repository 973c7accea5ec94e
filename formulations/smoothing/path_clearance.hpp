// The safety rule every smoother's output obeys: the path (its samples and the straight segments
// between them) never enters a cell whose eta is below the clearance (the robot radius), nor, when
// a traversable mask is given, a cell outside it (unknown space is far from obstacles but not
// safe). Cells the raw route itself passes through are accepted: the route was planned on the
// traversable grid, and the robot must be able to drive it (it may start next to a wall).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "core/grid2d.hpp"
#include "formulations/grid/distance_field.hpp"

namespace omtscan {

/// Calls visit(cell) for every grid cell the segment a-b touches (supercover: both side cells where
/// it passes exactly through a corner), a's cell first. Stops early when visit returns false.
/// Returns false when it was stopped.
template <class Visit>
bool for_each_cell_on_segment(const GridGeometry& g, Point2 a, Point2 b, Visit&& visit);

class ClearanceChecker {
 public:
  /// Keeps references to eta and traversable (optional, same geometry as eta): they must outlive
  /// the checker.
  ClearanceChecker(const DistanceField& eta, double clearance, std::span<const Point2> raw_route,
                   const Grid2D<std::uint8_t>* traversable = nullptr);

  bool cell_allowed(Cell c) const;
  bool point_allowed(Point2 p) const {
    return cell_allowed(eta_.grid().geometry().world_to_cell(p));
  }
  bool segment_allowed(Point2 a, Point2 b) const;
  /// True when every sample and every segment is allowed.
  bool path_allowed(std::span<const Point2> path) const;
  double clearance() const { return clearance_; }

 private:
  const DistanceField& eta_;
  const Grid2D<std::uint8_t>* traversable_;
  double clearance_;
  std::vector<std::size_t> route_cells_;  // sorted cell indices of the raw route
};

/// Pulls offending samples back towards the raw route (p_i <- raw_i + a_i (p_i - raw_i), a_i
/// halved each round, then 0) until path_allowed holds; the raw route is always allowed, so this
/// terminates with a safe path. raw and path must have the same size. Returns how many samples
/// moved.
std::size_t enforce_clearance(const ClearanceChecker& checker, std::span<const Point2> raw,
                              std::vector<Point2>& path);

// ---- implementation -------------------------------------------------------------------------

template <class Visit>
bool for_each_cell_on_segment(const GridGeometry& g, Point2 a, Point2 b, Visit&& visit) {
  const Point2 ga = g.world_to_grid(a), gb = g.world_to_grid(b);
  Cell c{static_cast<int>(std::floor(ga.x)), static_cast<int>(std::floor(ga.y))};
  const Cell end{static_cast<int>(std::floor(gb.x)), static_cast<int>(std::floor(gb.y))};
  if (!visit(c)) return false;
  const double dx = gb.x - ga.x, dy = gb.y - ga.y;
  const int sx = dx > 0 ? 1 : (dx < 0 ? -1 : 0), sy = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  constexpr double kInf = 1e300;
  // Parameter t in [0, 1] along the segment at which the next x / y cell boundary is crossed.
  double tx = sx == 0 ? kInf : ((sx > 0 ? c.ix + 1.0 : c.ix) - ga.x) / dx;
  double ty = sy == 0 ? kInf : ((sy > 0 ? c.iy + 1.0 : c.iy) - ga.y) / dy;
  const double dtx = sx == 0 ? kInf : std::abs(1.0 / dx), dty = sy == 0 ? kInf : std::abs(1.0 / dy);
  const int steps = std::abs(end.ix - c.ix) + std::abs(end.iy - c.iy);
  constexpr double kTie = 1e-12;
  for (int k = 0; k < steps && !(c == end); ++k) {
    if (std::abs(tx - ty) <= kTie) {  // through a corner: both side cells, then the diagonal one
      if (!visit(Cell{c.ix + sx, c.iy}) || !visit(Cell{c.ix, c.iy + sy})) return false;
      c.ix += sx;
      c.iy += sy;
      tx += dtx;
      ty += dty;
      ++k;
    } else if (tx < ty) {
      c.ix += sx;
      tx += dtx;
    } else {
      c.iy += sy;
      ty += dty;
    }
    if (!visit(c)) return false;
  }
  return true;
}

}  // namespace omtscan
