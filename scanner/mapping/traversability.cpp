#include "scanner/mapping/traversability.hpp"

#include <cmath>

namespace omtscan {

FloorLayers floor_layers(double resolution, const MapOptions& options) {
  const double inv = 1.0 / resolution;
  FloorLayers l;
  l.band_first = voxel_coord(options.band_min + 1e-9, inv);
  l.band_last = voxel_coord(options.band_max - 1e-9, inv);
  l.scanner = voxel_coord(options.scanner_height, inv);
  return l;
}

Grid2D<std::uint8_t> project_floor(const ScanState& state, const MapOptions& options) {
  const GridGeometry geo = state.floor_geometry();
  Grid2D<std::uint8_t> out(geo, static_cast<std::uint8_t>(FloorState::kUnknown));
  const DenseVoxels<std::uint8_t>& s = state.occupancy().states();
  const VoxelBox& box = s.box();
  if (box.empty()) return out;
  const FloorLayers l = floor_layers(state.resolution(), options);
  const auto occ = static_cast<std::uint8_t>(VoxelState::kOccupied);
  const auto fre = static_cast<std::uint8_t>(VoxelState::kFree);
  const int zf = std::max(l.band_first, box.lo.z), zl = std::min(l.band_last, box.hi.z - 1);
  const bool scanner_inside = l.scanner >= box.lo.z && l.scanner < box.hi.z;
  for (int j = 0; j < geo.height; ++j) {
    for (int i = 0; i < geo.width; ++i) {
      const int x = box.lo.x + i, y = box.lo.y + j;
      FloorState f = FloorState::kUnknown;
      if (scanner_inside && s[s.index({x, y, l.scanner})] == fre) f = FloorState::kFree;
      for (int z = zf; z <= zl; ++z) {
        if (s[s.index({x, y, z})] == occ) {
          f = FloorState::kOccupied;
          break;
        }
      }
      out[Cell{i, j}] = static_cast<std::uint8_t>(f);
    }
  }
  // A range sensor near the floor hit something here (low furniture the camera missed).
  for (const auto& [x, y] : state.obstacle_cells()) {
    const Cell c{x - box.lo.x, y - box.lo.y};
    if (geo.in_bounds(c)) out[c] = static_cast<std::uint8_t>(FloorState::kOccupied);
  }
  // Robots stood or drove here: known free whatever the camera saw (or could not see).
  for (const auto& [x, y] : state.footprint_cells()) {
    const Cell c{x - box.lo.x, y - box.lo.y};
    if (geo.in_bounds(c)) out[c] = static_cast<std::uint8_t>(FloorState::kFree);
  }
  // Outside the scan region: a virtual wall.
  if (options.region) {
    const auto& [x0, y0, x1, y1] = *options.region;
    for (int j = 0; j < geo.height; ++j) {
      for (int i = 0; i < geo.width; ++i) {
        const Point2 p = geo.cell_center({i, j});
        if (p.x < x0 || p.x > x1 || p.y < y0 || p.y > y1)
          out[Cell{i, j}] = static_cast<std::uint8_t>(FloorState::kOccupied);
      }
    }
  }
  // A robot bumped into something here: occupied, even if a footprint covered the cell.
  for (const auto& [x, y] : state.contact_cells()) {
    const Cell c{x - box.lo.x, y - box.lo.y};
    if (geo.in_bounds(c)) out[c] = static_cast<std::uint8_t>(FloorState::kOccupied);
  }
  return out;
}

Traversability2D Traversability2D::build(const ScanState& state, const MapOptions& options) {
  options.validate();
  Traversability2D t;
  t.floor = project_floor(state, options);
  const GridGeometry& geo = t.floor.geometry();
  Grid2D<std::uint8_t> nonfree(geo, 0), occupied(geo, 0);
  for (std::size_t i = 0; i < t.floor.size(); ++i) {
    nonfree[i] = t.floor[i] != static_cast<std::uint8_t>(FloorState::kFree);
    occupied[i] = t.floor[i] == static_cast<std::uint8_t>(FloorState::kOccupied);
  }
  t.clearance = euclidean_distance_transform(nonfree);
  t.eta = DistanceField::from_occupancy(occupied);
  t.traversable = TraversableGrid(geo, 0);
  const double keep = nav_clearance(options.robot_radius, geo.resolution);
  const double near = keep + geo.resolution;
  const auto near_cost = static_cast<std::uint8_t>(options.near_obstacle_cost);
  for (std::size_t i = 0; i < t.floor.size(); ++i) {
    // An occupied cell's surface can lie anywhere in it: keep the radius plus half its diagonal
    // from its centre. Unknown cells hold no known surface: the radius from their centres (so
    // that a robot's footprint, all that is known free beside it at first, lets it leave).
    if (nonfree[i] || !(t.clearance[i] > options.robot_radius) || !(t.eta.grid()[i] > keep))
      continue;
    t.traversable[i] = t.eta.grid()[i] < near ? near_cost : std::uint8_t{1};
  }
  return t;
}

}  // namespace omtscan
