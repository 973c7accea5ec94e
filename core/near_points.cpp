#include "core/near_points.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace omtscan {

namespace {

constexpr std::uint32_t kEmpty = ~0u;

std::uint64_t mix(std::uint64_t k) {  // splitmix64's finaliser: neighbouring keys spread out
  k ^= k >> 30;
  k *= 0xbf58476d1ce4e5b9ULL;
  k ^= k >> 27;
  k *= 0x94d049bb133111ebULL;
  return k ^ (k >> 31);
}

}  // namespace

std::uint64_t spatial_cell_key(long x, long y, long z) {
  auto u = [](long v) {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(static_cast<std::int32_t>(v))) &
           0x1FFFFF;
  };
  return (u(x) << 42) | (u(y) << 21) | u(z);
}

long NearPointIndex::cell(double v) const {
  return static_cast<long>(std::floor(v * inv_));
}

// Cells are twice the distance wide: the cube of side 2 * distance around a query then overlaps
// at most 2 x 2 x 2 cells (8 lookups rather than 27 with cells one distance wide).
NearPointIndex::NearPointIndex(std::span<const Vec3> cloud, double distance)
    : inv_(0.5 / distance), d_(distance), d2_(distance * distance) {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(cloud.size());
  for (std::uint32_t i = 0; i < cloud.size(); ++i)
    keyed[i] = {spatial_cell_key(cell(cloud[i].x), cell(cloud[i].y), cell(cloud[i].z)), i};
  std::sort(keyed.begin(), keyed.end());
  points_.reserve(cloud.size());
  std::vector<std::uint64_t> keys;
  for (std::size_t k = 0; k < keyed.size(); ++k) {
    if (k == 0 || keyed[k].first != keyed[k - 1].first) {
      keys.push_back(keyed[k].first);
      starts_.push_back(static_cast<std::uint32_t>(points_.size()));
    }
    points_.push_back(cloud[keyed[k].second]);
  }
  starts_.push_back(static_cast<std::uint32_t>(points_.size()));
  std::size_t cap = 16;
  while (cap < 2 * keys.size()) cap *= 2;
  mask_ = cap - 1;
  table_keys_.assign(cap, 0);
  table_cells_.assign(cap, kEmpty);
  for (std::uint32_t c = 0; c < keys.size(); ++c) {
    std::uint64_t slot = mix(keys[c]) & mask_;
    while (table_cells_[slot] != kEmpty) slot = (slot + 1) & mask_;
    table_keys_[slot] = keys[c];
    table_cells_[slot] = c;
  }
}

std::int64_t NearPointIndex::find(std::uint64_t key) const {
  for (std::uint64_t slot = mix(key) & mask_;; slot = (slot + 1) & mask_) {
    const std::uint32_t c = table_cells_[slot];
    if (c == kEmpty) return -1;
    if (table_keys_[slot] == key) return c;
  }
}

bool NearPointIndex::any_within(const Vec3& q) const {
  if (points_.empty()) return false;
  // A point within d has each coordinate within d of the query's, so its cell lies between the
  // cells of q - d and q + d on every axis (floor is monotonic): at most two per axis.
  const long x0 = cell(q.x - d_), x1 = cell(q.x + d_), y0 = cell(q.y - d_), y1 = cell(q.y + d_),
             z0 = cell(q.z - d_), z1 = cell(q.z + d_);
  for (long x = x0; x <= x1; ++x)
    for (long y = y0; y <= y1; ++y)
      for (long z = z0; z <= z1; ++z) {
        const std::int64_t k = find(spatial_cell_key(x, y, z));
        if (k < 0) continue;
        for (std::uint32_t i = starts_[k]; i < starts_[k + 1]; ++i) {
          if ((points_[i] - q).squared_norm() <= d2_) return true;
        }
      }
  return false;
}

std::vector<char> has_point_within(std::span<const Vec3> queries, std::span<const Vec3> cloud,
                                   double distance) {
  std::vector<char> out(queries.size(), 0);
  if (queries.empty() || cloud.empty()) return out;
  const NearPointIndex index(cloud, distance);
  for (std::size_t q = 0; q < queries.size(); ++q) out[q] = index.any_within(queries[q]) ? 1 : 0;
  return out;
}

}  // namespace omtscan
