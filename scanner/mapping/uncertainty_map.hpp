// Uncertainty per occupancy voxel (DESIGN section 5): unknown 1, known free 0, occupied 1 / (1 + W)
// with W the largest TSDF weight inside the voxel (the number of frames that saw that surface).
// A light view over a ScanState; 2D projections for pictures and summaries.
#pragma once

#include "core/grid2d.hpp"
#include "scanner/mapping/scan_state.hpp"

namespace omtscan {

/// The uncertainty of a voxel in a given state with surface weight W.
double voxel_uncertainty(VoxelState state, double weight);

class UncertaintyMap {
 public:
  explicit UncertaintyMap(const ScanState& state) : state_(&state) {}

  double at(const VoxelIndex& v) const;
  /// Per floor cell (ScanState::floor_geometry) over the voxels whose centres lie in
  /// [z_lo, z_hi]: the largest, or the mean, uncertainty of the column.
  Grid2D<float> max_projection(double z_lo, double z_hi) const { return project(z_lo, z_hi, true); }
  Grid2D<float> mean_projection(double z_lo, double z_hi) const {
    return project(z_lo, z_hi, false);
  }
  /// Sum over the mirror box's voxels with centres in [z_lo, z_hi] (voxels outside the box, all
  /// unknown, are not counted).
  double total(double z_lo, double z_hi) const;

 private:
  Grid2D<float> project(double z_lo, double z_hi, bool max) const;
  const ScanState* state_;
};

}  // namespace omtscan
