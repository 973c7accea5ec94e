// Geodesic distances on the 2D traversability grid: 8-connected Dijkstra (edge costs 1 and sqrt 2
// times the resolution, times the cells' cost factors), single- and multi-source, nearest-source
// labels, and path extraction. This is the one implementation that assignment, routing, smoothing
// and the scanner share.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "core/geometry.hpp"
#include "core/grid2d.hpp"

namespace omtscan {

/// 0 where a robot centre may not be; elsewhere the cell's cost factor: 1 for ordinary free
/// cells, k > 1 for cells a route should avoid if it can (e.g. close to an obstacle). A step
/// between two open cells costs its length times the mean of their factors, so on a 0/1 grid
/// distances are plain path lengths.
using TraversableGrid = Grid2D<std::uint8_t>;

inline constexpr double kUnreachable = std::numeric_limits<double>::infinity();

struct GeodesicField {
  Grid2D<double> distance;      // metres; kUnreachable where no source reaches
  Grid2D<std::int32_t> source;  // index into the sources list of the nearest source; -1 if none
};

/// Multi-source 8-connected Dijkstra. Sources outside the grid or on blocked cells are ignored.
/// Diagonal moves may not cut a blocked corner.
GeodesicField geodesic_field(const TraversableGrid& free, std::span<const Cell> sources);
/// The distance of geodesic_field from one source, without the labels.
Grid2D<double> geodesic_distance(const TraversableGrid& free, Cell source);

/// Cells from `from` down to the nearest source along the field (from first, source last),
/// stepping to the Dijkstra predecessor each time, so its length equals distance[from].
/// Empty when `from` is unreachable.
std::vector<Cell> descend_path(const TraversableGrid& free, const Grid2D<double>& distance,
                               Cell from);

/// The free cell nearest (Euclidean, in cells) to p within max_radius_m, if any.
std::optional<Cell> nearest_free_cell(const TraversableGrid& free, Point2 p, double max_radius_m);

/// Geodesic distances between world points, with one cached Dijkstra field per source cell.
/// Points off the free space are snapped to the nearest free cell within snap_radius_m.
/// Thread-safe.
class GeodesicOracle {
 public:
  explicit GeodesicOracle(TraversableGrid free, double snap_radius_m = 0.5);

  const TraversableGrid& grid() const { return free_; }
  /// Snapped cell of a point, or nullopt when no free cell is near.
  std::optional<Cell> snap(Point2 p) const { return nearest_free_cell(free_, p, snap_radius_m_); }
  /// Geodesic distance in metres; kUnreachable when either end cannot be snapped or is cut off.
  double distance(Point2 a, Point2 b) const;
  /// Row-major n x n symmetric matrix of distance() between the points.
  std::vector<double> matrix(std::span<const Point2> points) const;
  /// World-space polyline (cell centres) from a to b, a first; empty when unreachable.
  std::vector<Point2> path(Point2 a, Point2 b) const;
  /// The whole distance field from one point (cached).
  const Grid2D<double>& field_from(Point2 a) const;
  /// Computes the fields of all these points that are not cached yet, in parallel (TBB).
  void prefetch(std::span<const Point2> points) const;

 private:
  const Grid2D<double>* field_for(Cell c) const;
  TraversableGrid free_;
  double snap_radius_m_;
  Grid2D<double> unreachable_;
  mutable std::mutex mutex_;
  mutable std::unordered_map<std::size_t, std::unique_ptr<Grid2D<double>>> cache_;
};

}  // namespace omtscan
