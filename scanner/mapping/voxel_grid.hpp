// Integer voxel indices (floor(coordinate / resolution), the same rounding OctoMap's keys use) and
// a dense, growable box of per-voxel values. The scanner mirrors OctoMap's occupancy states into
// one of these so that the hot loops (validness rays, importance rays, frontier scans) read a flat
// array instead of descending the octree.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace omtscan {

struct VoxelIndex {
  int x = 0;
  int y = 0;
  int z = 0;
  constexpr VoxelIndex operator+(const VoxelIndex& o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr bool operator==(const VoxelIndex&) const = default;
};

/// The voxel containing coordinate c for cells of size res: floor(c * (1 / res)), exactly as
/// octomap::OcTreeBaseImpl::coordToKey rounds (minus its 32768 offset).
inline int voxel_coord(double c, double inv_res) {
  return static_cast<int>(std::floor(inv_res * c));
}
inline VoxelIndex voxel_of(const Vec3& p, double inv_res) {
  return {voxel_coord(p.x, inv_res), voxel_coord(p.y, inv_res), voxel_coord(p.z, inv_res)};
}
inline Vec3 voxel_center(const VoxelIndex& v, double res) {
  return {(v.x + 0.5) * res, (v.y + 0.5) * res, (v.z + 0.5) * res};
}

/// Half-open box of voxel indices [lo, hi).
struct VoxelBox {
  VoxelIndex lo{};
  VoxelIndex hi{};

  int nx() const { return hi.x - lo.x; }
  int ny() const { return hi.y - lo.y; }
  int nz() const { return hi.z - lo.z; }
  bool empty() const { return nx() <= 0 || ny() <= 0 || nz() <= 0; }
  std::size_t size() const {
    return empty() ? 0 : static_cast<std::size_t>(nx()) * ny() * static_cast<std::size_t>(nz());
  }
  bool contains(const VoxelIndex& v) const {
    return v.x >= lo.x && v.y >= lo.y && v.z >= lo.z && v.x < hi.x && v.y < hi.y && v.z < hi.z;
  }
  bool contains(const VoxelBox& b) const {
    return b.empty() || (!empty() && b.lo.x >= lo.x && b.lo.y >= lo.y && b.lo.z >= lo.z &&
                         b.hi.x <= hi.x && b.hi.y <= hi.y && b.hi.z <= hi.z);
  }
  static VoxelBox merge(const VoxelBox& a, const VoxelBox& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    return {{std::min(a.lo.x, b.lo.x), std::min(a.lo.y, b.lo.y), std::min(a.lo.z, b.lo.z)},
            {std::max(a.hi.x, b.hi.x), std::max(a.hi.y, b.hi.y), std::max(a.hi.z, b.hi.z)}};
  }
  bool operator==(const VoxelBox&) const = default;
};

/// A dense array of T over a VoxelBox; everything outside reads as `outside`. Growing keeps the
/// values of the voxels already covered.
template <class T>
class DenseVoxels {
 public:
  explicit DenseVoxels(T outside = T{}) : outside_(outside) {}

  const VoxelBox& box() const { return box_; }
  T outside() const { return outside_; }
  bool contains(const VoxelIndex& v) const { return box_.contains(v); }

  /// Linear index of a voxel inside the box (unchecked): x fastest, then y, then z.
  std::size_t index(const VoxelIndex& v) const {
    return (static_cast<std::size_t>(v.z - box_.lo.z) * box_.ny() + (v.y - box_.lo.y)) * box_.nx() +
           (v.x - box_.lo.x);
  }
  VoxelIndex voxel_of_index(std::size_t i) const {
    const std::size_t nx = box_.nx(), ny = box_.ny();
    return {box_.lo.x + static_cast<int>(i % nx), box_.lo.y + static_cast<int>((i / nx) % ny),
            box_.lo.z + static_cast<int>(i / (nx * ny))};
  }
  std::ptrdiff_t stride_y() const { return box_.nx(); }
  std::ptrdiff_t stride_z() const { return static_cast<std::ptrdiff_t>(box_.nx()) * box_.ny(); }

  T get(const VoxelIndex& v) const { return box_.contains(v) ? data_[index(v)] : outside_; }
  /// Unchecked write (the voxel must be inside the box).
  void set(const VoxelIndex& v, T value) { data_[index(v)] = value; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  const std::vector<T>& data() const { return data_; }
  /// Sets every voxel inside the box.
  void fill_all(T value) { std::fill(data_.begin(), data_.end(), value); }

  /// Grows the box (never shrinks) to contain `needed`; new voxels read `outside`.
  /// Returns true when the box changed.
  bool ensure(const VoxelBox& needed) {
    if (box_.contains(needed)) return false;
    const VoxelBox grown = VoxelBox::merge(box_, needed);
    std::vector<T> data(grown.size(), outside_);
    if (!box_.empty()) {
      const std::size_t gnx = grown.nx(), gny = grown.ny();
      for (int z = box_.lo.z; z < box_.hi.z; ++z) {
        for (int y = box_.lo.y; y < box_.hi.y; ++y) {
          const std::size_t src = index({box_.lo.x, y, z});
          const std::size_t dst =
              (static_cast<std::size_t>(z - grown.lo.z) * gny + (y - grown.lo.y)) * gnx +
              (box_.lo.x - grown.lo.x);
          std::copy_n(data_.begin() + static_cast<std::ptrdiff_t>(src), box_.nx(),
                      data.begin() + static_cast<std::ptrdiff_t>(dst));
        }
      }
    }
    box_ = grown;
    data_ = std::move(data);
    return true;
  }

 private:
  VoxelBox box_{};
  std::vector<T> data_;
  T outside_;
};

}  // namespace omtscan
