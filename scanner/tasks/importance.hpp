// Importance of a view (DESIGN section 5): the expected reduction of total uncertainty if the
// camera scanned from it once more. Subsampled camera rays are walked through the occupancy grid
// up to the sensor range: every distinct unknown voxel a ray crosses would be observed (counts
// fully, 1; rays go on through unknown space, assumed free as the sensor would find most of it),
// and the occupied voxel that stops the ray contributes 1/(1+W) - 1/(1+W+w) (w = 1, the TSDF
// weight per observation). Voxels closer than the minimum sensor range are not observed. The sum
// is reported in m^2 of surface (voxel count times the voxel face area), so the threshold 1.5
// reads "less than 1.5 m^2 of surface would improve".
//
// Only voxels within the counting band are scored (default: the obstacle band [0.1, 1.5] m):
// the floor, the ceiling, and the air a horizontal camera can only graze are not surface it is
// asked to scan, and counting unknown air there would keep every episode from terminating.
#pragma once

#include <vector>

#include "core/geometry.hpp"
#include "scanner/mapping/map_options.hpp"
#include "scanner/mapping/scan_state.hpp"
#include "scanner/mapping/uncertainty_map.hpp"
#include "scanner/tasks/task_source.hpp"

namespace omtscan {

struct ImportanceOptions {
  int stride_px = 5;                // ray subsampling at the simulated resolution (32 x 24 rays)
  double observation_weight = 1.0;  // w, as in the TSDF
  double count_z_min = 0.1;         // counting band, m
  double count_z_max = 1.5;
};

struct ImportanceResult {
  double importance = 0.0;  // m^2
  int unknown_voxels = 0;
  int surface_voxels = 0;  // occupied voxels that would improve
  int rays = 0;
};

ImportanceResult view_importance(const ScanState& state, const MapOptions& maps, const Pose2& view,
                                 const ImportanceOptions& options = {});

/// `views` re-scored on the scan so far (the sources with a fixed list: known_scene, oracle): each
/// still above `threshold` is added to out.tasks with its new importance; every view counts in
/// out.heads_examined, the others in out.dropped_low_importance.
void keep_views_worth_it(const std::vector<TaskView>& views, const ScanState& state,
                         const MapOptions& maps, double threshold, const ImportanceOptions& options,
                         TaskSet& out);

}  // namespace omtscan
