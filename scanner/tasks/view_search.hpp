// The paper's task-view extraction (DESIGN section 5, "Task views"), shared by the `views` and
// `known_scene` task sources: seed voxels are taken in order of decreasing priority; for each head
// not yet covered, the reachable view position with the required clearance, the head inside its
// field of view (unoccluded, within range) and the highest validness is chosen; every later seed
// inside a chosen view's frustum (and, by default, visible from it) is removed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/grid2d.hpp"
#include "core/param.hpp"
#include "scanner/mapping/planning_maps.hpp"
#include "scanner/tasks/importance.hpp"
#include "scanner/tasks/task_source.hpp"

namespace omtscan {

struct SeedVoxel {
  VoxelIndex voxel{};
  float priority = 1.0f;  // uncertainty: 1 for frontier voxels, 1 / (1 + W) for surfaces
};

/// Frontier voxels (known free, 6-adjacent to unknown; priority 1) and poorly scanned surface
/// voxels (occupied with W < poor_weight; priority 1 / (1 + W)) with centres in [z_min, z_max].
std::vector<SeedVoxel> uncertain_seeds(const ScanState& state, double z_min, double z_max,
                                       double poor_weight);
/// Every occupied voxel with centre in [z_min, z_max], priority 1 (known_scene).
std::vector<SeedVoxel> surface_seeds(const ScanState& state, double z_min, double z_max);

/// 1 on traversable cells some robot can reach (multi-source geodesic field from the robots'
/// snapped cells, on the grid opened around the robots: Traversability2D::traversable_around);
/// all zero when no robot can be snapped within snap_radius.
Grid2D<std::uint8_t> reachable_cells(const Traversability2D& floor, std::span<const Pose2> robots,
                                     double snap_radius = 0.5);

struct ViewSearchOptions {
  std::size_t max_views = 0;        // stop after this many accepted views; 0 = until seeds run out
  double clearance_factor = 1.5;    // view positions need clearance > factor * robot radius
  double preferred_distance = 1.5;  // tie-break among equally valid views: 3D distance to the head
  double fov_margin = 0.8;          // heads must lie within this share of the half fields of view
  int max_candidates = 64;          // visibility checks per head before it is given up
  int failure_radius = 1;  // a head without a view suppresses seeds this many voxels around it
  std::size_t max_heads = 4000;  // heads examined at most; 0 = no cap
  bool occlusion_aware = true;   // frustum removal only removes seeds the view sees
  bool score = true;             // compute importance and drop views at or below threshold
  double threshold = 1.5;        // m^2
  ImportanceOptions importance{};
};

struct ViewSearchResult {
  std::vector<TaskView> views;
  int heads = 0;       // heads a view was searched for
  int no_view = 0;     // heads without any admissible, unoccluded view
  int dropped = 0;     // views found but at or below the importance threshold
  int covered = 0;     // seeds removed by an earlier view's frustum
  int suppressed = 0;  // seeds next to a head without a view
};

/// Runs the extraction on `maps` (seeds are sorted here). `importance_state` scores the views
/// (usually *maps.state). `reachable` (same grid as maps.floor) restricts view positions; null
/// means any clear cell.
ViewSearchResult search_views(const PlanningMaps& maps, std::vector<SeedVoxel> seeds,
                              const ScanState& importance_state,
                              const Grid2D<std::uint8_t>* reachable,
                              const ViewSearchOptions& options);

/// True when voxel centre p is inside the camera frustum of `view` (pinhole, full field of view,
/// 3D distance up to max_range).
bool in_frustum(const Pose2& view, const MapOptions& maps, const Vec3& p, double max_range);

/// The view-search parameters the view-placing task sources (views, known_scene) declare alike:
/// clearance_factor, preferred_distance, fov_margin, max_candidates; and their reader.
std::vector<ParamSpec> view_search_params();
void read_view_search_params(const ParamSet& p, ViewSearchOptions& options);

/// importance_stride, declared by every task source that scores its tasks.
ParamSpec importance_stride_param();

}  // namespace omtscan
