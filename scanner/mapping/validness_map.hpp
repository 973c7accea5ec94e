// The validness map (DESIGN section 5) over free floor cells x yaw bins: how good a scan the camera
// at (cell centre, h_s) looking along the bin's yaw would make. A horizontal ray is walked through
// the scanner-height layer of the occupancy grid (3D DDA, which for a horizontal ray stays in one
// layer): no obstacle within d_inf, or an unknown voxel first -> 1; an occupied voxel at distance d
// -> rho = phi(alpha) * psi(d), alpha between the ray and the surface anti-normal (TSDF gradient,
// else the free 26-neighbours of the voxel, else the face the ray entered by).
//
// Incremental update: a ray's result depends only on the voxels it walked up to where it stopped
// (and the normal there). After a frame, only rays whose walked prefix contains a voxel whose state
// or normal changed are traced again, found by walking back from each changed voxel along every
// bin; cells that became free get all bins. rebuild() recomputes everything; both give identical
// arrays (tests check this bit for bit).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/grid2d.hpp"
#include "scanner/mapping/map_options.hpp"
#include "scanner/mapping/scan_state.hpp"

namespace omtscan {

/// psi: 1 on [d_min, d_max], linear to 0 at 0 and at d_inf, 0 beyond.
double validness_psi(double d, const MapOptions& options);
/// phi = exp(-alpha^2 / sigma^2).
double validness_phi(double alpha, double sigma);

struct ValidnessStats {
  bool full = false;
  std::size_t cells = 0;  // free cells
  std::size_t rays_traced = 0;
  std::size_t changed_voxels = 0;  // layer voxels whose state or normal changed
  std::size_t normals_computed = 0;
};

class ValidnessMap {
 public:
  explicit ValidnessMap(MapOptions options = {});

  const MapOptions& options() const { return options_; }
  int bins() const { return options_.yaw_bins; }
  double bin_yaw(int bin) const;
  /// Nearest bin to a yaw.
  int bin_of(double yaw) const;
  const GridGeometry& geometry() const { return geom_; }

  /// Recomputes every ray from the current state.
  ValidnessStats rebuild(const ScanState& state);
  /// Brings the map up to date after `change` (all changes since the previous update/rebuild,
  /// merged). Footprint-only changes just add or remove cells.
  ValidnessStats update(const ScanState& state, const MapChange& change);

  bool free(Cell c) const { return geom_.in_bounds(c) && free_[geom_.index(c)] != 0; }
  /// Validness in [0, 1]; 0 off free cells.
  float value(Cell c, int bin) const { return free(c) ? value_[slot(c, bin)] : 0.0f; }
  /// value() by linear cell index, without the bounds and free checks (hot loops).
  float value_unchecked(std::size_t cell, int bin) const { return value_[cell * bins() + bin]; }
  /// Distance (m) at which the ray stopped: entry into the first non-free voxel, or d_inf.
  float hit_distance(Cell c, int bin) const { return free(c) ? hit_[slot(c, bin)] : 0.0f; }
  /// One bin over the grid (0 off free cells), for pictures.
  Grid2D<float> slice(int bin) const;

  // Raw arrays (cells x bins, bin fastest), for equality checks.
  const std::vector<float>& values() const { return value_; }
  const std::vector<float>& hits() const { return hit_; }
  const std::vector<std::uint8_t>& free_mask() const { return free_; }

 private:
  std::size_t slot(Cell c, int bin) const {
    return geom_.index(c) * static_cast<std::size_t>(bins()) + bin;
  }
  void relayout(const GridGeometry& g);
  void compute_normal(const ScanState& state, int i, int j);
  void trace(const ScanState& state, std::size_t cell, int bin);
  void trace_cells(const ScanState& state, const std::vector<std::size_t>& cells, bool all_bins);
  void mark_through(int vi, int vj, int bin, const std::uint8_t* layer);

  MapOptions options_;
  std::vector<double> dx_, dy_;  // bin directions
  GridGeometry geom_{};
  int x0_ = 0, y0_ = 0;  // voxel column of cell (0, 0)
  int layer_ = 0;        // occupancy layer of the scanner height
  std::vector<std::uint8_t> free_;
  std::vector<float> value_, hit_;
  std::vector<std::array<float, 3>> normal_;  // per cell: normal of its layer voxel if occupied
  std::vector<std::uint8_t> has_normal_;
  std::vector<std::uint8_t> dirty_;       // per slot, during update
  std::vector<std::size_t> dirty_cells_;  // free cells with a dirty slot, during update
};

}  // namespace omtscan
