// A small 2D floor plan of a scene for area checks, start points and top-view pictures: which
// 0.1 m cells have geometry in the robot's height band, which have floor, and what a robot disc
// can reach. (The metric ground-truth map for evaluation is a separate, richer product.)
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "core/grid2d.hpp"
#include "formulations/grid/geodesic.hpp"
#include "robots/sim/scene.hpp"

namespace omtscan {

struct PlanOptions {
  double resolution = 0.1;
  double band_low = 0.1;  // above floor_z: the band a ground robot can collide with
  double band_high = 1.5;
  double margin_m = 1.0;  // free border around the scene's bounds (> the gap closing radius)
  double robot_radius = 0.18;
};

struct ScenePlan {
  /// 0 free; otherwise 1 + SurfaceLabel of what crosses the band there (walls win over others).
  Grid2D<std::uint8_t> occupied;
  /// 1 where there is floor under the cell (floor geometry, or inferred when the scene has none).
  Grid2D<std::uint8_t> floor;
  bool floor_inferred = false;  // too little floor geometry: inside the walls (see rasterize_plan)
  PlanOptions options;

  bool is_occupied(Cell c) const { return occupied[c] != 0; }
  bool is_free_floor(Cell c) const { return occupied[c] == 0 && floor[c] != 0; }
};

/// Rasterises the mesh: a cell is occupied when any triangle, clipped to the height band
/// [floor_z + band_low, floor_z + band_high], overlaps it. Floor cells are those whose centre lies
/// under an up-facing horizontal triangle within 5 cm of floor_z. When such geometry covers less
/// than 30% of the inside of the walls (a Gazebo world whose ground plane is remote), the cells
/// enclosed by occupied cells, or failing that every cell within the mesh's bounds, are floor too.
ScenePlan rasterize_plan(const Scene& scene, const PlanOptions& options = {});

/// Adds the band occupancy of more triangles (e.g. a furniture piece) to an existing plan.
void add_to_plan(ScenePlan& plan, const TriangleMesh& mesh, double floor_z);

/// 1 where a robot disc of the given radius centred on the cell stays on free floor
/// (distance from the cell centre to the nearest non-free cell >= radius + half a cell).
TraversableGrid robot_free_space(const ScenePlan& plan, double robot_radius);

/// Distance (m) from each cell centre to the nearest cell centre that is not free floor.
Grid2D<double> floor_clearance(const ScenePlan& plan);
/// robot_free_space from a clearance computed once (several radii on one plan).
TraversableGrid robot_free_space(const Grid2D<double>& clearance, double robot_radius);

/// Cells 8-connected (no corner cutting) to any of the start points through free cells.
/// Start points off the free space are snapped to the nearest free cell within 0.5 m.
Grid2D<std::uint8_t> reachable_cells(const TraversableGrid& free, std::span<const Point2> starts);

/// Number of 8-connected pieces (no corner cutting) of free cells.
int count_components(const TraversableGrid& free);

struct FloorArea {
  double floor_m2 = 0;      // cells with floor
  double free_m2 = 0;       // free floor cells (floor, nothing in the band)
  double reachable_m2 = 0;  // free floor swept by a robot disc reachable from the start points
  double center_m2 = 0;     // where the robot centre can go from the start points
  int components = 0;       // connected pieces of robot free space
};

/// Floor areas of a scene from its plan and start points.
FloorArea measure_floor_area(const Scene& scene, const ScenePlan& plan);

/// A start point for a scene without one: the cell with the most clearance in the largest
/// connected piece of robot free space. Empty when there is no free space at all.
std::vector<Point2> choose_start_points(const ScenePlan& plan);

}  // namespace omtscan
