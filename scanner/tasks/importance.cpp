#include "scanner/tasks/importance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/key_set.hpp"
#include "scanner/mapping/voxel_raycast.hpp"

namespace omtscan {

namespace {

constexpr double kSqrt3 = 1.7320508075688772;

std::uint64_t pack_key(const VoxelIndex& v) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(v.x) & 0x1fffff) << 42) |
         (static_cast<std::uint64_t>(static_cast<std::uint32_t>(v.y) & 0x1fffff) << 21) |
         static_cast<std::uint64_t>(static_cast<std::uint32_t>(v.z) & 0x1fffff);
}

}  // namespace

ImportanceResult view_importance(const ScanState& state, const MapOptions& maps, const Pose2& view,
                                 const ImportanceOptions& options) {
  ImportanceResult out;
  const OccupancyMap& occ = state.occupancy();
  const DenseVoxels<std::uint8_t>& grid = occ.states();
  const VoxelBox& box = grid.box();
  const double res = occ.resolution(), inv = occ.inv_resolution();
  const int z_lo = voxel_coord(options.count_z_min + 1e-9, inv),
            z_hi = voxel_coord(options.count_z_max - 1e-9, inv);
  const CameraModel& cam = maps.camera;
  const int w = cam.sim_width(), h = cam.sim_height(), stride = std::max(1, options.stride_px);
  const double c = std::cos(view.theta), s = std::sin(view.theta);
  const Vec3 origin{view.x, view.y, maps.scanner_height};
  const VoxelIndex start = occ.index_of(origin);
  constexpr auto kFree = static_cast<std::uint8_t>(VoxelState::kFree);
  constexpr auto kOcc = static_cast<std::uint8_t>(VoxelState::kOccupied);
  const std::ptrdiff_t strides[3] = {1, grid.stride_y(), grid.stride_z()};
  const int lo[3] = {box.lo.x, box.lo.y, box.lo.z}, hi[3] = {box.hi.x, box.hi.y, box.hi.z};
  // Distinct voxels: a per-thread stamp per mirror voxel (one counter value per call), a hash set
  // for the few voxels outside the mirror. One byte per voxel (a 1000 m^2 floor's mirror has
  // ~25 M voxels per thread), cleared every 255 calls.
  thread_local KeySet seen_outside;
  thread_local std::vector<std::uint8_t> stamps;
  thread_local std::uint8_t call = 0;
  seen_outside.clear();
  if (stamps.size() < grid.data().size()) stamps.resize(grid.data().size(), 0);
  if (++call == 0) {
    std::fill(stamps.begin(), stamps.end(), std::uint8_t{0});
    call = 1;
  }
  auto first_time = [&](bool inside, std::size_t li, const VoxelIndex& vx) {
    if (!inside) return seen_outside.insert(pack_key(vx));
    if (stamps[li] == call) return false;
    stamps[li] = call;
    return true;
  };
  // Voxels outside the scan region count for nothing; a ray that stays inside needs no check.
  const bool has_region = maps.region.has_value();
  int rx0 = 0, ry0 = 0, rx1 = -1, ry1 = -1;
  if (has_region) {
    rx0 = voxel_coord((*maps.region)[0], inv), ry0 = voxel_coord((*maps.region)[1], inv);
    rx1 = voxel_coord((*maps.region)[2], inv), ry1 = voxel_coord((*maps.region)[3], inv);
  }
  auto in_region = [&](int x, int y) {
    return !has_region || (x >= rx0 && x <= rx1 && y >= ry0 && y <= ry1);
  };
  std::vector<VoxelIndex> surfaces;
  double sum = 0.0;
  for (int v = stride / 2; v < h; v += stride) {
    const double yc = (v + 0.5 - cam.sim_cy()) / cam.sim_fy();
    for (int u = stride / 2; u < w; u += stride) {
      const double xc = (u + 0.5 - cam.sim_cx()) / cam.sim_fx();
      const Vec3 r{c + xc * s, s - xc * c, -yc};
      const double rn = r.norm();
      const double min_t = maps.min_range * rn, max_t = maps.max_range * rn;
      // The fusion clears a no-return ray up to, not into, the voxel of its end point (octomap's
      // computeRayKeys), along one ray per end voxel to its centre (discretised insertion): the
      // voxels a pixel ray enters within a voxel diagonal of its end may stay unknown however
      // often the view is taken. Counting them kept a view into open space above the threshold
      // for ever (a robot standing on it was sent back every interval); they do not count.
      const double unknown_t = max_t - kSqrt3 * res;
      const double d[3] = {r.x / rn, r.y / rn, r.z / rn}, o[3] = {origin.x, origin.y, origin.z};
      ++out.rays;
      // 3D DDA (as walk_voxels) with integer coordinates and the linear index side by side.
      int idx[3] = {start.x, start.y, start.z}, step[3];
      double t_max[3], t_delta[3];
      for (int a = 0; a < 3; ++a) {
        if (d[a] > 1e-12) {
          step[a] = 1;
          t_max[a] = ((idx[a] + 1) * res - o[a]) / d[a];
          t_delta[a] = res / d[a];
        } else if (d[a] < -1e-12) {
          step[a] = -1;
          t_max[a] = (idx[a] * res - o[a]) / d[a];
          t_delta[a] = -res / d[a];
        } else {
          step[a] = 0;
          t_max[a] = t_delta[a] = std::numeric_limits<double>::infinity();
        }
      }
      bool inside = box.contains(start);
      std::size_t li = inside ? grid.index(start) : 0;
      // Fast path: both ends in the mirror box (it is convex), so every voxel on the way is too.
      const VoxelIndex end_voxel = voxel_of(origin + Vec3{d[0], d[1], d[2]} * max_t, inv);
      if (inside && box.contains(end_voxel) && in_region(start.x, start.y) &&
          in_region(end_voxel.x, end_voxel.y)) {
        // Scalar form of the same traversal (no indexed arrays in the loop).
        double tx = t_max[0], ty = t_max[1], tz = t_max[2];
        const double dtx = t_delta[0], dty = t_delta[1], dtz = t_delta[2];
        const std::ptrdiff_t lx = step[0] * strides[0], ly = step[1] * strides[1],
                             lz = step[2] * strides[2];
        const int sz = step[2];
        int iz = idx[2];
        while (true) {
          double t;
          if (tx < ty && tx < tz) {
            t = tx;
            tx += dtx;
            li = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(li) + lx);
          } else if (ty < tz) {
            t = ty;
            ty += dty;
            li = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(li) + ly);
          } else {
            t = tz;
            tz += dtz;
            li = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(li) + lz);
            iz += sz;
            if ((iz > z_hi && sz >= 0) || (iz < z_lo && sz <= 0)) break;  // left the band for good
          }
          if (t > max_t) break;
          const std::uint8_t st = grid[li];
          if (st == kFree) continue;
          const bool counted = t >= min_t && iz >= z_lo && iz <= z_hi;
          if (st != kOcc) {
            if (t > unknown_t) break;  // near the end of a no-return ray: see unknown_t
            if (counted && stamps[li] != call) {
              stamps[li] = call;
              sum += 1.0;
              ++out.unknown_voxels;
            }
            continue;
          }
          if (counted && stamps[li] != call) {
            stamps[li] = call;
            surfaces.push_back(grid.voxel_of_index(li));
          }
          break;
        }
        continue;
      }
      while (true) {
        const int a01 = t_max[1] < t_max[0] ? 1 : 0;
        const int a = t_max[2] < t_max[a01] ? 2 : a01;
        const double t = t_max[a];
        if (t > max_t) break;
        idx[a] += step[a];
        t_max[a] += t_delta[a];
        // Above or below the band and moving away from it: nothing more can count.
        if ((idx[2] > z_hi && step[2] >= 0) || (idx[2] < z_lo && step[2] <= 0)) break;
        const bool was_inside = inside;
        inside = idx[0] >= lo[0] && idx[1] >= lo[1] && idx[2] >= lo[2] && idx[0] < hi[0] &&
                 idx[1] < hi[1] && idx[2] < hi[2];
        if (inside) {
          li =
              was_inside
                  ? static_cast<std::size_t>(static_cast<std::ptrdiff_t>(li) + step[a] * strides[a])
                  : grid.index({idx[0], idx[1], idx[2]});
        }
        const std::uint8_t st = inside ? grid[li] : std::uint8_t{0};
        if (st == kFree) continue;
        const bool counted =
            t >= min_t && idx[2] >= z_lo && idx[2] <= z_hi && in_region(idx[0], idx[1]);
        const VoxelIndex vx{idx[0], idx[1], idx[2]};
        if (st != kOcc) {            // unknown (or outside every observation)
          if (t > unknown_t) break;  // near the end of a no-return ray: see unknown_t
          if (counted && first_time(inside, li, vx)) {
            sum += 1.0;
            ++out.unknown_voxels;
          }
          continue;
        }
        if (counted && first_time(inside, li, vx)) surfaces.push_back(vx);
        break;  // occupied: the ray ends here
      }
    }
  }
  const double wobs = options.observation_weight;
  for (const VoxelIndex& vx : surfaces) {
    const double W = state.surface_weight(vx);
    const double gain = 1.0 / (1.0 + W) - 1.0 / (1.0 + W + wobs);
    if (gain > 0.0) ++out.surface_voxels;
    sum += gain;
  }
  out.importance = sum * res * res;
  return out;
}

void keep_views_worth_it(const std::vector<TaskView>& views, const ScanState& state,
                         const MapOptions& maps, double threshold, const ImportanceOptions& options,
                         TaskSet& out) {
  for (TaskView tv : views) {
    ++out.heads_examined;
    tv.importance = view_importance(state, maps, tv.view, options).importance;
    if (!(tv.importance > threshold)) {
      ++out.dropped_low_importance;
      continue;
    }
    out.tasks.push_back(tv);
  }
}

}  // namespace omtscan
