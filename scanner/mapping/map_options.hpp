// Parameters of the maps derived from a ScanState every interval (2D projection, traversability,
// validness, importance), with the DESIGN section 4 defaults, and their mapping from a run config.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>

#include "core/config.hpp"
#include "core/grid2d.hpp"
#include "scanner/mapping/camera_model.hpp"
#include "scanner/mapping/scan_state.hpp"

namespace omtscan {

struct MapOptions {
  double scanner_height = 1.1;  // h_s, m
  double band_min = 0.1;        // obstacle height band, m
  double band_max = 1.5;
  /// A free floor cell counts as seen (Traversability2D::unseen) once every voxel of its column
  /// from this height to band_max is known: what the camera must have looked at (the low lidar
  /// covers below). m.
  double seen_min = 0.5;
  /// Unseen free cells this close to an overhang (an occupied cell with nothing occupied below
  /// seen_min and no lidar hit: a table top, a shelf, seen above the low lidar) are not
  /// traversable until seen: the rest of the top is likely there, and from up close the camera
  /// cannot see it. m; 0: off (robots.physical sets maps.overhang_reach, else 0).
  double overhang_reach = 0.0;
  /// m; traversable cells are farther than this from unknown cells' centres and from every point
  /// of an occupied cell (their centres farther than nav_clearance(), radius + half a cell
  /// diagonal, from its centre: an obstacle's surface can lie anywhere inside its cell).
  double robot_radius = 0.18;
  /// Cost factor of traversable cells whose centre is within nav_clearance() + one cell of an
  /// occupied cell's centre (1..255; 1: none): routes keep off walls where no clearer way is
  /// much shorter (a costmap's inflation, without closing gaps).
  int near_obstacle_cost = 3;
  int yaw_bins = 72;             // validness view-angle bins (5 deg)
  double validness_sigma = 0.6;  // rad
  double d_min = 0.5;            // valid scanning range, m
  double d_max = 3.0;
  double d_inf = 6.0;      // validness falls to 0 here, m
  CameraModel camera{};    // field of view of task views and importance rays
  double min_range = 0.2;  // depth range the sensor fuses, m (importance rays)
  double max_range = 3.0;
  /// Where the scan happens (x0, y0, x1, y1 in m): floor outside counts as occupied and voxels
  /// outside add no importance. Unset: everywhere. The simulator confines a scan to its scene's
  /// walls, so that robots do not drive out of an open door into an empty world.
  std::optional<std::array<double, 4>> region;
  /// Where the scan happens, finer: floor whose cell centre falls on a 0 (or off the grid) of
  /// this mask counts as occupied too (the region box still bounds importance). Unset: the box
  /// alone.
  std::shared_ptr<const Grid2D<std::uint8_t>> region_cells;
  /// Throws InvalidArgument naming the broken field.
  void validate() const;
};

/// The clearance a robot's centre keeps from the centres of non-free cells of size `resolution`:
/// its radius plus half a cell diagonal (with 0.18 m and 0.1 m cells: 0.251 m; the same cells
/// as measuring to the nearest point of each cell's square).
inline double nav_clearance(double robot_radius, double resolution) {
  return robot_radius + resolution * 0.7071067811865476;
}

/// The depth camera of the `sensor` section (native size, focal lengths, simulation downsample).
CameraModel camera_model_from_config(const ResolvedConfig& config);
/// From the `sensor`, `maps` and `robots` sections of a resolved run config.
MapOptions map_options_from_config(const ResolvedConfig& config);
ScanStateOptions scan_state_options_from_config(const ResolvedConfig& config);

}  // namespace omtscan
