// The 2D maps a planner reads (DESIGN section 5, "Maps"): the floor projection of the occupancy,
// where robots may drive, the clearance of every cell, and the outside distance field eta.
// Geodesic distances on `traversable` come from formulations/grid/geodesic.hpp: 8-connected
// Dijkstra (edge costs 1 and sqrt 2 cells, no corner cutting), single- and multi-source
// (geodesic_field), with path extraction (descend_path, GeodesicOracle::path).
#pragma once

#include <cstdint>
#include <span>

#include "core/grid2d.hpp"
#include "formulations/grid/distance_field.hpp"
#include "formulations/grid/geodesic.hpp"
#include "scanner/mapping/map_options.hpp"
#include "scanner/mapping/scan_state.hpp"

namespace omtscan {

enum class FloorState : std::uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

/// Occupancy layers [first, last] (inclusive) that intersect the band, and the scanner layer.
struct FloorLayers {
  int band_first = 0;
  int band_last = 0;
  int scanner = 0;
};
FloorLayers floor_layers(double resolution, const MapOptions& options);

/// Per floor cell (ScanState::floor_geometry): occupied if any voxel in the height band is
/// occupied; free if the scanner-height voxel is known free and none in the band is occupied, or
/// if a robot footprint covers it; else unknown. Values are FloorState.
Grid2D<std::uint8_t> project_floor(const ScanState& state, const MapOptions& options);

/// Whether world voxel column (x, y) has a voxel not yet known between MapOptions::seen_min and
/// band_max (outside the mapped box: yes), the test behind Traversability2D::unseen.
bool column_unseen(const ScanState& state, const MapOptions& options, int x, int y);

struct Traversability2D {
  Grid2D<std::uint8_t> floor;   // FloorState per cell
  Grid2D<double> clearance;     // m from the cell centre to the nearest non-free cell centre
  TraversableGrid traversable;  // free, clearance > robot radius and eta > nav_clearance(): 1, or
                                // near_obstacle_cost near an obstacle
  DistanceField eta;            // outside distance: m to the nearest occupied cell (0 on them)
  /// 1 on free cells whose column is not yet known from MapOptions::seen_min to band_max (a
  /// table top the camera has not looked at may be there), else 0.
  Grid2D<std::uint8_t> unseen;
  /// 1 on unseen cells within MapOptions::overhang_reach of an overhang (a top seen above the
  /// lidar) and on the cells within the robot radius of them; all 0 with the rule off. Routes
  /// avoid them (a high cost factor in `traversable`) and no task view stands on them, until the
  /// camera has seen their columns.
  Grid2D<std::uint8_t> near_overhang;
  double robot_radius = 0.18;  // what `traversable` was built for
  std::uint8_t near_cost = 3;  // its cost near obstacles

  static Traversability2D build(const ScanState& state, const MapOptions& options);
  const GridGeometry& geometry() const { return floor.geometry(); }
  /// `traversable` opened around the robots standing at `robots` (open_around_robots).
  TraversableGrid traversable_around(std::span<const Pose2> robots) const;
  /// Free cell whose clearance exceeds min_clearance (candidate task-view positions).
  bool clear(Cell c, double min_clearance) const {
    return floor.in_bounds(c) && floor[c] == static_cast<std::uint8_t>(FloorState::kFree) &&
           clearance[c] > min_clearance && (near_overhang.size() == 0 || near_overhang[c] == 0);
  }
};

/// `grid` with the cells each robot's disc touches (centres within nav_clearance(radius) of it)
/// open wherever the
/// floor there is known free and keeps the clearance from obstacles: a robot's disc stands on
/// them. Without this a robot whose cell touches the free space it sees only at a corner, or
/// across a cell of too little clearance from unknown space (a frame at a diagonal heading), is
/// an island: nothing it sees is reachable. Opened cells get the near-obstacle cost.
TraversableGrid open_around_robots(TraversableGrid grid, const Traversability2D& floor,
                                   std::span<const Pose2> robots, double radius, std::uint8_t cost);

}  // namespace omtscan
