#include "core/near_points.hpp"

#include <cmath>
#include <unordered_map>

namespace omtscan {

std::uint64_t spatial_cell_key(long x, long y, long z) {
  auto u = [](long v) {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(static_cast<std::int32_t>(v))) &
           0x1FFFFF;
  };
  return (u(x) << 42) | (u(y) << 21) | u(z);
}

std::vector<char> has_point_within(std::span<const Vec3> queries, std::span<const Vec3> cloud,
                                   double distance) {
  std::vector<char> out(queries.size(), 0);
  if (queries.empty() || cloud.empty()) return out;
  const double inv = 1.0 / distance;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> grid;
  grid.reserve(cloud.size());
  auto cell = [&](double v) { return static_cast<long>(std::floor(v * inv)); };
  for (std::uint32_t i = 0; i < cloud.size(); ++i)
    grid[spatial_cell_key(cell(cloud[i].x), cell(cloud[i].y), cell(cloud[i].z))].push_back(i);
  const double d2 = distance * distance;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    const Vec3& s = queries[q];
    const long cx = cell(s.x), cy = cell(s.y), cz = cell(s.z);
    bool hit = false;
    for (long dx = -1; dx <= 1 && !hit; ++dx)
      for (long dy = -1; dy <= 1 && !hit; ++dy)
        for (long dz = -1; dz <= 1 && !hit; ++dz) {
          auto it = grid.find(spatial_cell_key(cx + dx, cy + dy, cz + dz));
          if (it == grid.end()) continue;
          for (std::uint32_t i : it->second) {
            if ((cloud[i] - s).squared_norm() <= d2) {
              hit = true;
              break;
            }
          }
        }
    out[q] = hit ? 1 : 0;
  }
  return out;
}

}  // namespace omtscan
