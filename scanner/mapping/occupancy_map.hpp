// Occupancy of the scanned world: an octomap::OcTree (0.1 m by default) updated by ray insertion
// from each depth frame's camera origin, mirrored into a dense array of voxel states for fast
// queries. OctoMap types stay in occupancy_map.cpp (installed consumers do not get octomap).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "scanner/mapping/depth_frame.hpp"
#include "scanner/mapping/voxel_grid.hpp"

namespace omtscan {

enum class VoxelState : std::uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

struct OccupancyOptions {
  double resolution = 0.1;  // voxel edge, m
  double min_range = 0.2;   // depth kept for fusion from (closer returns are ignored), m
  double max_range = 3.0;   // ... up to; no-return / farther pixels clear space to this depth, m
  double prob_hit = 0.7;    // OctoMap sensor model (its defaults)
  double prob_miss = 0.4;
  double clamp_min = 0.1192;
  double clamp_max = 0.971;
  double occupancy_threshold = 0.5;
  double grow_margin = 1.0;  // the dense mirror grows by at least this beyond what is needed, m
  /// One ray per distinct end voxel (to its centre) instead of one per pixel, as octomap's
  /// insertPointCloud(..., discretize = true): several times faster at 160 x 120, the same map
  /// up to voxels that only grazing rays cross.
  bool discretize = true;
  /// Throws InvalidArgument naming the broken field.
  void validate() const;
};

/// What one insertion did.
struct OccupancyUpdate {
  std::vector<VoxelIndex> changed;  // voxels whose state (unknown / free / occupied) changed
  std::size_t rays = 0;             // pixel rays given (hits + no-return clears)
  std::size_t rays_traced = 0;      // rays traversed (fewer when discretized)
  std::size_t voxels_updated = 0;   // distinct voxels whose log-odds were updated
};

class OccupancyMap {
 public:
  explicit OccupancyMap(OccupancyOptions options = {});
  ~OccupancyMap();
  OccupancyMap(OccupancyMap&&) noexcept;
  OccupancyMap& operator=(OccupancyMap&&) noexcept;
  OccupancyMap(const OccupancyMap&) = delete;
  OccupancyMap& operator=(const OccupancyMap&) = delete;

  const OccupancyOptions& options() const { return options_; }
  double resolution() const { return options_.resolution; }
  double inv_resolution() const { return inv_res_; }

  /// Inserts one frame: pixels with a return in [min_range, max_range] mark their end voxel
  /// occupied and the voxels on the way free; pixels without a return (0) or beyond max_range
  /// clear space up to depth max_range; returns closer than min_range are ignored. Throws
  /// InvalidArgument when the image size does not match the camera model.
  OccupancyUpdate insert(const DepthFrame& frame);
  /// The same from explicit rays: every point in `hits` is a return seen from `origin`, every
  /// point in `clears` the end of a ray that saw nothing (cleared up to, not including, it).
  OccupancyUpdate insert_rays(const Vec3& origin, std::span<const Vec3> hits,
                              std::span<const Vec3> clears);

  VoxelState state(const VoxelIndex& v) const { return static_cast<VoxelState>(states_.get(v)); }
  VoxelState state_at(const Vec3& p) const { return state(index_of(p)); }
  VoxelIndex index_of(const Vec3& p) const { return voxel_of(p, inv_res_); }
  Vec3 center_of(const VoxelIndex& v) const { return voxel_center(v, options_.resolution); }
  /// Occupancy probability from the octree; negative for voxels never observed.
  double probability(const VoxelIndex& v) const;

  /// Dense states (values of VoxelState) over the box that every observation so far falls in;
  /// voxels outside read unknown.
  const DenseVoxels<std::uint8_t>& states() const { return states_; }
  /// Grows the dense box to contain `box` (plus the grow margin; in z only when `pad_z`: a
  /// column over the box's own z range must not add a margin above and below each time).
  /// Returns true when it grew.
  bool ensure_covers(const VoxelBox& box, bool pad_z = true);

  std::size_t count(VoxelState s) const;
  std::size_t tree_leaf_count() const;
  /// The octree as an OctoMap binary file (.bt, maximum-likelihood occupancy), ready to write.
  std::string to_bt() const;

 private:
  struct Impl;
  OccupancyOptions options_;
  double inv_res_;
  DenseVoxels<std::uint8_t> states_;
  DenseVoxels<std::uint8_t> stamps_;  // per-insertion deduplication of touched voxels
  int epoch_ = 0;
  std::unique_ptr<Impl> impl_;
};

}  // namespace omtscan
