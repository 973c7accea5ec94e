// Truncated signed distance volume (Curless & Levoy 1996) in sparse hashed blocks of 8^3 voxels:
// 0.05 m voxels and 0.15 m truncation by default. Each frame updates, projectively, every voxel of
// the blocks near its returns: the signed distance along the ray (positive in front of the
// surface), clamped to the truncation, enters a running weighted average.
//
// Weight: every observation of a voxel counts 1 (constant weight), so a voxel's weight W is the
// number of frames that saw it, capped at max_weight. The uncertainty map reads W as "how often
// this surface was scanned"; view quality (angle, range) is scored by the validness map instead.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/key_set.hpp"
#include "core/vec3.hpp"
#include "scanner/mapping/depth_frame.hpp"
#include "scanner/mapping/voxel_grid.hpp"

namespace omtscan {

struct TsdfOptions {
  double voxel_size = 0.05;  // m
  double truncation = 0.15;  // m
  double min_range = 0.2;    // depth kept for fusion, m
  double max_range = 3.0;
  float max_weight = 1e4f;  // running-average weight cap
  int allocation_stride =
      2;  // pixel stride when allocating blocks along the rays (all pixels update)
  void validate() const;
};

struct TsdfVoxel {
  float distance = 0.0f;  // signed distance, m, in [-truncation, truncation]
  float weight = 0.0f;    // 0 = never observed
};

/// Index of a block of kTsdfBlock^3 voxels.
inline constexpr int kTsdfBlock = 8;

struct TsdfUpdate {
  std::vector<VoxelIndex> blocks;  // blocks whose voxels were updated by this frame
  std::size_t voxels_updated = 0;
};

struct SurfacePoint {
  Vec3 position{};
  Vec3 normal{};  // unit, pointing to the observed (free) side
  float weight = 0.0f;
};

/// A triangle mesh of the reconstructed surface (marching cubes), vertices shared along edges.
struct SurfaceMesh {
  std::vector<Vec3> vertices;
  std::vector<Vec3> normals;  // per vertex, unit, towards the observed side
  std::vector<std::array<std::uint32_t, 3>>
      triangles;  // counter-clockwise seen from the observed side
};

class TsdfVolume {
 public:
  explicit TsdfVolume(TsdfOptions options = {});
  ~TsdfVolume();
  TsdfVolume(TsdfVolume&&) noexcept;
  TsdfVolume& operator=(TsdfVolume&&) noexcept;

  const TsdfOptions& options() const { return options_; }
  double voxel_size() const { return options_.voxel_size; }

  /// Fuses one frame. Throws InvalidArgument when the image size does not match the camera.
  TsdfUpdate integrate(const DepthFrame& frame);

  /// The voxel at a TSDF voxel index, if its block exists (weight 0 = never observed).
  TsdfVoxel voxel(const VoxelIndex& v) const;
  VoxelIndex index_of(const Vec3& p) const { return voxel_of(p, inv_voxel_); }
  Vec3 center_of(const VoxelIndex& v) const { return voxel_center(v, options_.voxel_size); }

  /// Trilinear signed distance at p; nullopt unless all 8 surrounding voxels were observed.
  std::optional<double> distance(const Vec3& p) const;
  /// Gradient of the trilinear interpolant at p (points to the free side); nullopt as above.
  std::optional<Vec3> gradient(const Vec3& p) const;

  /// Largest weight among the voxels whose centres lie in the axis-aligned box [lo, hi).
  float max_weight_in(const Vec3& lo, const Vec3& hi) const;
  /// max_weight_in(lo, lo + (cell, cell, cell)) with lo = v * cell, for every cell v of the box
  /// [a, c] (inclusive), x fastest: the same values, the index ranges worked out once per row.
  std::vector<float> max_weights_of_cells(const VoxelIndex& a, const VoxelIndex& c,
                                          double cell) const;

  /// Zero crossings between observed neighbours (x, y, z edges), interpolated linearly; crossings
  /// between voxels both at the truncation limit (depth discontinuities) are skipped.
  std::vector<SurfacePoint> surface_points(float min_weight = 0.0f) const;
  /// The positions of surface_points(), in the same order, without the normals (cheaper).
  std::vector<Vec3> surface_positions(float min_weight = 0.0f) const;
  /// Marching cubes over cubes of 8 observed voxels.
  SurfaceMesh mesh(float min_weight = 0.0f) const;

  std::size_t block_count() const;
  /// Block indices in a deterministic (sorted) order.
  std::vector<VoxelIndex> blocks() const;

 private:
  struct Block;
  Block* find_block(const VoxelIndex& b) const;
  // The last block a run of lookups found, so that the next voxel in it needs no lookup.
  struct BlockCursor {
    const Block* block = nullptr;
    VoxelIndex index{1 << 30, 0, 0};
  };
  // Largest weight over the voxels [a, b] (inclusive).
  float max_weight_over(const VoxelIndex& a, const VoxelIndex& b, BlockCursor& at) const;
  Block& get_block(const VoxelIndex& b);
  bool genuine_crossing(float a, float b) const;
  template <class Emit>
  void for_each_crossing(const Block& block, float wmin, Emit&& emit) const;
  template <class T, class PerBlock>
  std::vector<T> collect_over_blocks(PerBlock&& per_block) const;
  Vec3 voxel_gradient(const VoxelIndex& v) const;  // finite differences over observed neighbours
  Vec3 surface_normal(const Vec3& p, const VoxelIndex& a, const VoxelIndex& b,
                      const Vec3& fallback) const;

  TsdfOptions options_;
  double inv_voxel_;
  std::unordered_map<std::uint64_t, std::unique_ptr<Block>> blocks_;
  KeySet frame_blocks_;  // the blocks of the frame being fused
};

/// Block containing a TSDF voxel index.
inline VoxelIndex tsdf_block_of(const VoxelIndex& v) {
  auto fl = [](int a) { return a >= 0 ? a / kTsdfBlock : -((-a + kTsdfBlock - 1) / kTsdfBlock); };
  return {fl(v.x), fl(v.y), fl(v.z)};
}

}  // namespace omtscan
