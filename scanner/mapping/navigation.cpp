#include "scanner/mapping/navigation.hpp"

#include <cmath>
#include <utility>

#include "core/error.hpp"
#include "scanner/mapping/voxel_grid.hpp"

namespace omtscan {

void block_around(TraversableGrid& grid, Point2 centre, double reach) {
  const GridGeometry& g = grid.geometry();
  const int r = static_cast<int>(std::ceil(reach / g.resolution));
  const Cell c = g.world_to_cell(centre);
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const Cell q{c.ix + dx, c.iy + dy};
      if (g.in_bounds(q) && std::hypot(dx, dy) * g.resolution <= reach) grid[q] = 0;
    }
}

TraversableGrid ScannedFloorNavigation::free_cells(const PlanningMaps& maps, double) const {
  return maps.floor.traversable;
}

KnownSceneNavigation::KnownSceneNavigation(std::shared_ptr<const PlanningMaps> reference)
    : reference_(std::move(reference)) {
  if (!reference_) throw InvalidArgument("KnownSceneNavigation: no reference maps");
}

const Traversability2D& KnownSceneNavigation::floor(const PlanningMaps&) const {
  return reference_->floor;
}

TraversableGrid KnownSceneNavigation::free_cells(const PlanningMaps& maps, double radius) const {
  TraversableGrid nav_free = reference_->floor.traversable;
  if (!maps.state) return nav_free;
  const double res = maps.state->resolution();
  // Cells whose centres are within `reach` of a marked cell's centre are blocked: one cell more
  // than the radius around contacts (the robot touched it), the radius itself around range hits
  // (the traversability rule; more would close doorways, whose walls the sensor hits too).
  const auto block = [&](const std::vector<std::pair<int, int>>& cells, double reach) {
    for (const auto& [x, y] : cells) {
      const Vec3 centre = voxel_center({x, y, 0}, res);
      block_around(nav_free, {centre.x, centre.y}, reach);
    }
  };
  block(maps.state->contact_cells(), radius + res);
  block(maps.state->obstacle_cells(), radius);
  return nav_free;
}

}  // namespace omtscan
