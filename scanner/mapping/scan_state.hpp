// The fused knowledge of all robots: occupancy (OctoMap, 0.1 m), the TSDF (0.05 m, weights), the
// floor cells robots have stood on or driven over (known free: the camera cannot see the floor
// beside the robot), and bookkeeping of the frames fused so far.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <unordered_set>
#include <vector>

#include "core/geometry.hpp"
#include "core/grid2d.hpp"
#include "scanner/mapping/depth_frame.hpp"
#include "scanner/mapping/occupancy_map.hpp"
#include "scanner/mapping/tsdf.hpp"

namespace omtscan {

struct ScanStateOptions {
  OccupancyOptions occupancy{};
  TsdfOptions tsdf{};
  /// Pixels with a neighbour this much nearer and another this much farther (fractions of the
  /// nearer depth) are mixed pixels at a depth edge and are not fused (depth_edge_filter.hpp);
  /// 0: fuse every pixel.
  double edge_max_jump = 0.1;
  /// Throws InvalidArgument naming the broken field.
  void validate() const;
};

/// What changed in the maps; consumed by incremental updates (validness map).
struct MapChange {
  std::vector<VoxelIndex> occupancy;    // occupancy voxels whose state changed
  std::vector<VoxelIndex> tsdf_blocks;  // TSDF blocks with updated voxels
  bool footprints = false;              // floor cells were marked known free
  void merge(const MapChange& other);
  /// Sorts and deduplicates both lists (what they mean is unchanged).
  void compact();
  bool empty() const { return occupancy.empty() && tsdf_blocks.empty() && !footprints; }
};

class ScanState {
 public:
  explicit ScanState(ScanStateOptions options = {});

  const ScanStateOptions& options() const { return options_; }
  const OccupancyMap& occupancy() const { return occupancy_; }
  const TsdfVolume& tsdf() const { return tsdf_; }
  double resolution() const { return occupancy_.resolution(); }

  /// Fuses one depth frame into occupancy and TSDF, without its edge pixels (edge_max_jump).
  MapChange integrate(const DepthFrame& frame);
  /// Marks the floor cells whose centres lie within `radius` of `centre` (and the cell containing
  /// it) as known free.
  MapChange mark_footprint(Point2 centre, double radius);
  /// Footprints every half cell along a driven polyline.
  MapChange mark_path(std::span<const Point2> path, double radius);
  /// Marks the floor cell containing `at` as occupied whatever the camera saw: a bumper contact
  /// (low obstacles right beside a robot are below the camera's field of view).
  MapChange mark_contact(Point2 at);
  /// Marks the floor cell containing `at` as occupied: a range-sensor hit near the floor (the
  /// camera at h_s misses low furniture close by). Footprints stay free over such cells (a robot
  /// stood there), bumper contacts stay occupied. `fresh` (if given) is set to whether the cell
  /// was not marked before.
  MapChange mark_obstacle(Point2 at, bool* fresh = nullptr);

  /// The floor grid: the occupancy mirror's xy extent at the occupancy resolution; cell (i, j)
  /// is the column of voxels (box.lo.x + i, box.lo.y + j, *).
  GridGeometry floor_geometry() const;
  /// Whether a floor cell (world voxel column x, y) was marked by a footprint.
  bool footprint(int x, int y) const { return footprints_.count(pack(x, y)) != 0; }
  /// Every footprint column (x, y), in no particular order.
  std::vector<std::pair<int, int>> footprint_cells() const;
  /// Every contact column (x, y), in no particular order.
  std::vector<std::pair<int, int>> contact_cells() const;
  /// Every range-sensor obstacle column (x, y), in no particular order.
  std::vector<std::pair<int, int>> obstacle_cells() const;

  /// W of an occupancy voxel: the largest TSDF weight among the TSDF voxels inside it (kept per
  /// occupancy voxel, refreshed for the TSDF blocks each frame updates).
  float surface_weight(const VoxelIndex& v) const;

  int frame_count() const { return frames_; }
  double last_stamp() const { return last_stamp_; }
  /// Last camera pose per robot id that delivered a frame.
  const std::map<int, Pose2>& last_views() const { return last_views_; }

 private:
  static std::uint64_t pack(int x, int y) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) |
           static_cast<std::uint32_t>(y);
  }
  ScanStateOptions options_;
  OccupancyMap occupancy_;
  TsdfVolume tsdf_;
  float weight_from_tsdf(const VoxelIndex& v) const;
  void refresh_weights(const std::vector<VoxelIndex>& blocks);
  std::unordered_set<std::uint64_t> footprints_;
  std::unordered_set<std::uint64_t> contacts_;
  std::unordered_set<std::uint64_t> obstacles_;
  /// Grows the occupancy mirror over the column containing `at`; returns its (x, y).
  std::pair<int, int> cover_column(Point2 at, const char* who);
  DenseVoxels<float> weights_{0.0f};  // W per occupancy voxel, over the occupancy mirror's box
  int frames_ = 0;
  double last_stamp_ = 0.0;
  std::map<int, Pose2> last_views_;
};

}  // namespace omtscan
