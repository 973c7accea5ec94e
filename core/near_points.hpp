// Which query points have a point of a cloud near them: a uniform grid with cells 2 * `distance`
// wide over the cloud, so that a neighbour within `distance` lies in the at most 8 cells that the
// cube of side 2 * distance around a query overlaps.
// The cells are a flat sorted array with an open-addressing table from cell key to its points (no
// per-cell allocation). Used by the completeness metric (run/metrics.hpp) and by the oracle's
// ground-truth re-scoring.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/vec3.hpp"

namespace omtscan {

/// The key of cell (x, y, z) of a uniform hash grid (21 bits per axis, wrapping).
std::uint64_t spatial_cell_key(long x, long y, long z);

/// The cloud, indexed once, answers "is some point within `distance` of q" for any q; queries are
/// const and may run concurrently.
class NearPointIndex {
 public:
  NearPointIndex(std::span<const Vec3> cloud, double distance);

  bool any_within(const Vec3& q) const;
  std::size_t size() const { return points_.size(); }

 private:
  // Index into starts_ of the cell with this key, or -1.
  std::int64_t find(std::uint64_t key) const;
  long cell(double v) const;

  double inv_ = 1.0, d_ = 0.0, d2_ = 0.0;
  std::vector<Vec3> points_;           // sorted by cell
  std::vector<std::uint32_t> starts_;  // per cell, its first point; one past the end last
  std::vector<std::uint64_t> table_keys_;
  std::vector<std::uint32_t> table_cells_;  // ~0u = empty slot
  std::uint64_t mask_ = 0;
};

/// Per query: 1 when some point of `cloud` lies within `distance` of it, else 0.
std::vector<char> has_point_within(std::span<const Vec3> queries, std::span<const Vec3> cloud,
                                   double distance);

}  // namespace omtscan
