#include "scanner/mapping/traversability.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "formulations/grid/distance_field.hpp"

namespace omtscan {

namespace {
// Cost factor of cells beside unseen floor near an overhang: a route takes a detour up to about
// this many times as long to stay off them.
constexpr std::uint8_t kOverhangCost = 40;
}  // namespace

FloorLayers floor_layers(double resolution, const MapOptions& options) {
  const double inv = 1.0 / resolution;
  FloorLayers l;
  l.band_first = voxel_coord(options.band_min + 1e-9, inv);
  l.band_last = voxel_coord(options.band_max - 1e-9, inv);
  l.scanner = voxel_coord(options.scanner_height, inv);
  return l;
}

namespace {
// Sets `value` on the cells of `cells` (voxel x, y of the state's box) that lie in `grid`.
void mark_cells(Grid2D<std::uint8_t>& grid, const std::vector<std::pair<int, int>>& cells,
                const VoxelBox& box, std::uint8_t value) {
  for (const auto& [x, y] : cells) {
    const Cell c{x - box.lo.x, y - box.lo.y};
    if (grid.geometry().in_bounds(c)) grid[c] = value;
  }
}
}  // namespace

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
  const auto occupied = static_cast<std::uint8_t>(FloorState::kOccupied);
  // A range sensor near the floor hit something here (low furniture the camera missed).
  mark_cells(out, state.obstacle_cells(), box, occupied);
  // Robots stood or drove here: known free whatever the camera saw (or could not see).
  mark_cells(out, state.footprint_cells(), box, static_cast<std::uint8_t>(FloorState::kFree));
  // Outside the scan region: a virtual wall.
  if (options.region) {
    const auto& [x0, y0, x1, y1] = *options.region;
    for (int j = 0; j < geo.height; ++j) {
      for (int i = 0; i < geo.width; ++i) {
        const Point2 p = geo.cell_center({i, j});
        if (p.x < x0 || p.x > x1 || p.y < y0 || p.y > y1) out[Cell{i, j}] = occupied;
      }
    }
  }
  if (options.region_cells) {
    const Grid2D<std::uint8_t>& mask = *options.region_cells;
    for (int j = 0; j < geo.height; ++j) {
      for (int i = 0; i < geo.width; ++i) {
        const Cell m = mask.geometry().world_to_cell(geo.cell_center({i, j}));
        if (!mask.geometry().in_bounds(m) || mask[m] == 0) out[Cell{i, j}] = occupied;
      }
    }
  }
  // A robot bumped into something here: occupied, even if a footprint covered the cell.
  mark_cells(out, state.contact_cells(), box, occupied);
  return out;
}

namespace {
// The occupancy layers of the seen test: seen_min to band_max.
std::pair<int, int> seen_layers(const ScanState& state, const MapOptions& options) {
  const double inv = 1.0 / state.resolution();
  return {voxel_coord(options.seen_min + 1e-9, inv), voxel_coord(options.band_max - 1e-9, inv)};
}

bool unseen_column(const DenseVoxels<std::uint8_t>& s, int z0, int z1, int x, int y) {
  const VoxelBox& box = s.box();
  if (box.empty() || x < box.lo.x || y < box.lo.y || x >= box.hi.x || y >= box.hi.y ||
      z0 < box.lo.z || z1 >= box.hi.z)
    return true;
  const auto unknown = static_cast<std::uint8_t>(VoxelState::kUnknown);
  for (int z = z0; z <= z1; ++z)
    if (s[s.index({x, y, z})] == unknown) return true;
  return false;
}
}  // namespace

bool column_unseen(const ScanState& state, const MapOptions& options, int x, int y) {
  const auto [z0, z1] = seen_layers(state, options);
  return unseen_column(state.occupancy().states(), z0, z1, x, y);
}

namespace {

// Free cells with an unknown voxel in [seen_min, band_max] (outside the mapped box: unknown).
Grid2D<std::uint8_t> unseen_cells(const ScanState& state, const MapOptions& options,
                                  const Grid2D<std::uint8_t>& floor) {
  Grid2D<std::uint8_t> out(floor.geometry(), 0);
  const DenseVoxels<std::uint8_t>& s = state.occupancy().states();
  const VoxelBox& box = s.box();
  const auto fre = static_cast<std::uint8_t>(FloorState::kFree);
  if (box.empty()) return out;
  const auto [z0, z1] = seen_layers(state, options);
  const GridGeometry& geo = floor.geometry();
  for (int j = 0; j < geo.height; ++j) {
    for (int i = 0; i < geo.width; ++i) {
      if (floor[Cell{i, j}] != fre) continue;
      out[Cell{i, j}] = unseen_column(s, z0, z1, box.lo.x + i, box.lo.y + j) ? 1 : 0;
    }
  }
  return out;
}

// Unseen free cells within overhang_reach of an overhang: an occupied cell with no occupied voxel
// below seen_min and no lidar or contact mark, something seen only above the low lidar's reach (a
// table top, a shelf) whose underside is open. Not where a robot stood or drove (free at its full
// height). All 0 when there is no overhang.
Grid2D<std::uint8_t> unseen_near_overhangs(const ScanState& state, const MapOptions& options,
                                           const Grid2D<std::uint8_t>& floor,
                                           const Grid2D<std::uint8_t>& unseen) {
  const GridGeometry& geo = floor.geometry();
  Grid2D<std::uint8_t> over(geo, 0);
  const DenseVoxels<std::uint8_t>& s = state.occupancy().states();
  const VoxelBox& box = s.box();
  if (box.empty()) return over;
  const double inv = 1.0 / state.resolution();
  const int z_lo = std::max(voxel_coord(options.band_min + 1e-9, inv), box.lo.z);
  const int z_seen = std::min(voxel_coord(options.seen_min + 1e-9, inv), box.hi.z);
  const auto occ = static_cast<std::uint8_t>(VoxelState::kOccupied);
  for (int j = 0; j < geo.height; ++j) {
    for (int i = 0; i < geo.width; ++i) {
      if (floor[Cell{i, j}] != static_cast<std::uint8_t>(FloorState::kOccupied)) continue;
      const int x = box.lo.x + i, y = box.lo.y + j;
      bool low = false;
      for (int z = z_lo; !low && z < z_seen; ++z) low = s[s.index({x, y, z})] == occ;
      over[Cell{i, j}] = low ? 0 : 1;
    }
  }
  mark_cells(over, state.obstacle_cells(), box, 0);
  mark_cells(over, state.contact_cells(), box, 0);
  Grid2D<std::uint8_t> out(geo, 0);
  if (std::find(over.data().begin(), over.data().end(), 1) == over.data().end()) return out;
  const Grid2D<double> to_over = euclidean_distance_transform(over);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = unseen[i] && to_over[i] <= options.overhang_reach;
  mark_cells(out, state.footprint_cells(), box, 0);
  return out;
}

}  // namespace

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
  t.unseen = unseen_cells(state, options, t.floor);
  t.clearance = euclidean_distance_transform(nonfree);
  t.eta = DistanceField::from_occupancy(occupied);
  t.traversable = TraversableGrid(geo, 0);
  t.robot_radius = options.robot_radius;
  t.near_cost = static_cast<std::uint8_t>(options.near_obstacle_cost);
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
  t.near_overhang = Grid2D<std::uint8_t>(geo, 0);
  const Grid2D<std::uint8_t> near_over =
      options.overhang_reach > 0.0 ? unseen_near_overhangs(state, options, t.floor, t.unseen)
                                   : Grid2D<std::uint8_t>(geo, 0);
  if (std::find(near_over.data().begin(), near_over.data().end(), 1) != near_over.data().end()) {
    // A robot centre this close to such a cell would put its disc there: routes avoid it where any
    // other way exists (not forbidden: a frontier behind a table must stay reachable, and the
    // camera clears the cells once it sees their columns), and no task view stands there.
    const Grid2D<double> to_near = euclidean_distance_transform(near_over);
    for (std::size_t i = 0; i < t.floor.size(); ++i) {
      if (!(to_near[i] <= options.robot_radius)) continue;
      t.near_overhang[i] = 1;
      if (t.traversable[i] != 0) t.traversable[i] = std::max(t.traversable[i], kOverhangCost);
    }
  }
  return t;
}

TraversableGrid Traversability2D::traversable_around(std::span<const Pose2> robots) const {
  return open_around_robots(traversable, *this, robots, robot_radius, near_cost);
}

TraversableGrid open_around_robots(TraversableGrid grid, const Traversability2D& floor,
                                   std::span<const Pose2> robots, double radius,
                                   std::uint8_t cost) {
  const GridGeometry& g = grid.geometry();
  if (!(g == floor.geometry())) return grid;
  // The cells the disc touches: centres within the radius plus half a cell diagonal.
  const double keep = nav_clearance(radius, g.resolution);
  const int reach = static_cast<int>(std::ceil(keep / g.resolution));
  for (const Pose2& r : robots) {
    const Cell c0 = g.world_to_cell(r.position());
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const Cell c{c0.ix + dx, c0.iy + dy};
        if (!g.in_bounds(c) || grid[c] != 0) continue;
        if (distance(g.cell_center(c), r.position()) > keep) continue;
        if (floor.floor[c] != static_cast<std::uint8_t>(FloorState::kFree)) continue;
        if (!(floor.eta.grid()[c] > keep)) continue;
        grid[c] = std::max<std::uint8_t>(cost, 1);
      }
    }
  }
  return grid;
}

}  // namespace omtscan
