// 3D DDA (Amanatides & Woo 1987) over voxel indices, and the visibility test built on it.
#pragma once

#include <cmath>
#include <limits>

#include "core/vec3.hpp"
#include "scanner/mapping/occupancy_map.hpp"
#include "scanner/mapping/voxel_grid.hpp"

namespace omtscan {

/// Visits the voxels (size res) pierced by origin + t * dir, t in [0, max_t], dir a unit vector,
/// in order: visit(voxel, t_enter) returns false to stop. The first voxel is the one containing
/// the origin, with t_enter = 0.
template <class Visit>
void walk_voxels(const Vec3& origin, const Vec3& dir, double max_t, double res, Visit&& visit) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double inv = 1.0 / res;
  VoxelIndex v = voxel_of(origin, inv);
  const double o[3] = {origin.x, origin.y, origin.z}, d[3] = {dir.x, dir.y, dir.z};
  const int idx[3] = {v.x, v.y, v.z};
  int step[3];
  double t_max[3], t_delta[3];
  for (int a = 0; a < 3; ++a) {
    if (std::fabs(d[a]) < 1e-12) {
      step[a] = 0;
      t_max[a] = t_delta[a] = kInf;
      continue;
    }
    step[a] = d[a] > 0 ? 1 : -1;
    const double border = (idx[a] + (step[a] > 0 ? 1 : 0)) * res;
    t_max[a] = (border - o[a]) / d[a];
    t_delta[a] = res / std::fabs(d[a]);
  }
  if (!visit(v, 0.0)) return;
  // Scalar form (indexed arrays in the loop stall on store forwarding).
  double tx = t_max[0], ty = t_max[1], tz = t_max[2];
  while (true) {
    double t;
    if (tx < ty && tx < tz) {
      t = tx;
      tx += t_delta[0];
      if (t > max_t) return;
      v.x += step[0];
    } else if (ty < tz) {
      t = ty;
      ty += t_delta[1];
      if (t > max_t) return;
      v.y += step[1];
    } else {
      t = tz;
      tz += t_delta[2];
      if (t > max_t) return;
      v.z += step[2];
    }
    if (!visit(v, t)) return;
  }
}

/// True when every voxel strictly between the voxel of `from` and `target` is known free (the
/// target itself may be anything).
inline bool voxel_visible(const OccupancyMap& map, const Vec3& from, const VoxelIndex& target) {
  const Vec3 to = map.center_of(target);
  const Vec3 delta = to - from;
  const double len = delta.norm();
  if (len < 1e-9) return true;
  const VoxelIndex start = map.index_of(from);
  bool visible = false;
  walk_voxels(from, delta / len, len + map.resolution(), map.resolution(),
              [&](const VoxelIndex& v, double) {
                if (v == target) {
                  visible = true;
                  return false;
                }
                if (v == start) return true;
                return map.state(v) == VoxelState::kFree;
              });
  return visible;
}

}  // namespace omtscan
