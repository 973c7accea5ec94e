// The 2D maps a planner reads (DESIGN section 5, "Maps"): the floor projection of the occupancy,
// where robots may drive, the clearance of every cell, and the outside distance field eta.
// Geodesic distances on `traversable` come from formulations/grid/geodesic.hpp: 8-connected
// Dijkstra (edge costs 1 and sqrt 2 cells, no corner cutting), single- and multi-source
// (geodesic_field), with path extraction (descend_path, GeodesicOracle::path).
#pragma once

#include <cstdint>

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

struct Traversability2D {
  Grid2D<std::uint8_t> floor;   // FloorState per cell
  Grid2D<double> clearance;     // m from the cell centre to the nearest non-free cell centre
  TraversableGrid traversable;  // free, clearance > robot radius and eta > nav_clearance(): 1, or
                                // near_obstacle_cost near an obstacle
  DistanceField eta;            // outside distance: m to the nearest occupied cell (0 on them)

  static Traversability2D build(const ScanState& state, const MapOptions& options);
  const GridGeometry& geometry() const { return floor.geometry(); }
  /// Free cell whose clearance exceeds min_clearance (candidate task-view positions).
  bool clear(Cell c, double min_clearance) const {
    return floor.in_bounds(c) && floor[c] == static_cast<std::uint8_t>(FloorState::kFree) &&
           clearance[c] > min_clearance;
  }
};

}  // namespace omtscan
