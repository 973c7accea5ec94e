#include "scanner/tasks/view_search.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <optional>
#include <tuple>
#include <unordered_set>

#include "formulations/grid/geodesic.hpp"
#include "scanner/mapping/voxel_raycast.hpp"

namespace omtscan {

namespace {

constexpr auto kFree = static_cast<std::uint8_t>(VoxelState::kFree);
constexpr auto kUnknown = static_cast<std::uint8_t>(VoxelState::kUnknown);
constexpr auto kOcc = static_cast<std::uint8_t>(VoxelState::kOccupied);

struct Candidate {
  // The search's preference as one 128-bit key, higher first: validness, then the distance to
  // the preferred one (nearer first), then the cell index (lower first). Non-negative floats and
  // doubles order as their bit patterns, so the key orders exactly as those three would.
  std::uint64_t hi, lo;
  float validness;
  std::size_t cell;
  int offset;  // into the head-to-cell offsets: the bin is found for the returned candidate only
};

Candidate candidate(float validness, double penalty, std::size_t cell, int offset) {
  const float v = validness + 0.0f;  // -0 as +0
  const double p = penalty + 0.0;
  std::uint32_t vb;
  std::uint64_t pb;
  std::memcpy(&vb, &v, sizeof vb);
  std::memcpy(&pb, &p, sizeof pb);
  const std::uint64_t np = ~pb;
  const auto nc = static_cast<std::uint64_t>(0xffffffffu - static_cast<std::uint32_t>(cell));
  return {(static_cast<std::uint64_t>(vb) << 32) | (np >> 32), (np << 32) | nc, validness, cell,
          offset};
}

// Heap order: the lower key is the worse candidate.
bool worse(const Candidate& a, const Candidate& b) {
  return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo);
}

}  // namespace

std::vector<SeedVoxel> uncertain_seeds(const ScanState& state, double z_min, double z_max,
                                       double poor_weight) {
  std::vector<SeedVoxel> out;
  const DenseVoxels<std::uint8_t>& s = state.occupancy().states();
  const VoxelBox& box = s.box();
  if (box.empty()) return out;
  const double inv = state.occupancy().inv_resolution(), res = state.resolution();
  // Voxels whose centre lies in [z_min, z_max].
  const int z0 = std::max(box.lo.z, voxel_coord(z_min - 0.5 * res + 1e-9, inv));
  const int z1 = std::min(box.hi.z - 1, voxel_coord(z_max - 0.5 * res + 1e-9, inv));
  const std::ptrdiff_t sy = s.stride_y(), sz = s.stride_z();
  for (int z = z0; z <= z1; ++z) {
    for (int y = box.lo.y; y < box.hi.y; ++y) {
      for (int x = box.lo.x; x < box.hi.x; ++x) {
        const std::size_t i = s.index({x, y, z});
        const std::uint8_t v = s[i];
        if (v == kFree) {
          const bool interior = x > box.lo.x && y > box.lo.y && z > box.lo.z && x + 1 < box.hi.x &&
                                y + 1 < box.hi.y && z + 1 < box.hi.z;
          bool frontier;
          if (interior) {
            frontier = s[i - 1] == kUnknown || s[i + 1] == kUnknown || s[i - sy] == kUnknown ||
                       s[i + sy] == kUnknown || s[i - sz] == kUnknown || s[i + sz] == kUnknown;
          } else {
            frontier = true;  // the box edge borders the unobserved outside
          }
          if (frontier) out.push_back({{x, y, z}, 1.0f});
        } else if (v == kOcc && poor_weight > 0.0) {
          const float W = state.surface_weight({x, y, z});
          if (W < poor_weight) out.push_back({{x, y, z}, 1.0f / (1.0f + W)});
        }
      }
    }
  }
  return out;
}

std::vector<SeedVoxel> surface_seeds(const ScanState& state, double z_min, double z_max) {
  std::vector<SeedVoxel> out;
  const DenseVoxels<std::uint8_t>& s = state.occupancy().states();
  const VoxelBox& box = s.box();
  if (box.empty()) return out;
  const double inv = state.occupancy().inv_resolution(), res = state.resolution();
  const int z0 = std::max(box.lo.z, voxel_coord(z_min - 0.5 * res + 1e-9, inv));
  const int z1 = std::min(box.hi.z - 1, voxel_coord(z_max - 0.5 * res + 1e-9, inv));
  for (int z = z0; z <= z1; ++z)
    for (int y = box.lo.y; y < box.hi.y; ++y)
      for (int x = box.lo.x; x < box.hi.x; ++x)
        if (s.get({x, y, z}) == kOcc) out.push_back({{x, y, z}, 1.0f});
  return out;
}

Grid2D<std::uint8_t> reachable_cells(const Traversability2D& floor, std::span<const Pose2> robots,
                                     double snap_radius) {
  Grid2D<std::uint8_t> out(floor.geometry(), 0);
  const TraversableGrid free = floor.traversable_around(robots);
  std::vector<Cell> sources;
  for (const Pose2& r : robots) {
    if (auto c = nearest_free_cell(free, r.position(), snap_radius)) sources.push_back(*c);
  }
  if (sources.empty()) return out;
  const GeodesicField field = geodesic_field(free, sources);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::isfinite(field.distance[i]) ? 1 : 0;
  return out;
}

bool in_frustum(const Pose2& view, const MapOptions& maps, const Vec3& p, double max_range) {
  const Vec3 q = p - Vec3{view.x, view.y, maps.scanner_height};
  if (q.squared_norm() > max_range * max_range) return false;
  const double c = std::cos(view.theta), s = std::sin(view.theta);
  const double fwd = q.x * c + q.y * s;
  if (fwd <= 1e-9) return false;
  const double lateral = q.x * s - q.y * c;  // to the right
  const double tan_h = 0.5 * maps.camera.width / maps.camera.fx,
               tan_v = 0.5 * maps.camera.height / maps.camera.fy;
  return std::fabs(lateral) <= tan_h * fwd && std::fabs(q.z) <= tan_v * fwd;
}

ViewSearchResult search_views(const PlanningMaps& maps, std::vector<SeedVoxel> seeds,
                              const ScanState& importance_state,
                              const Grid2D<std::uint8_t>* reachable,
                              const ViewSearchOptions& options) {
  ViewSearchResult out;
  const ScanState& state = *maps.state;
  const ValidnessMap& val = *maps.validness;
  const MapOptions& mo = maps.options;
  const OccupancyMap& occ = state.occupancy();
  const Traversability2D& floor = maps.floor;
  const GridGeometry& geo = floor.geometry();
  const double res = state.resolution();
  const double hs = mo.scanner_height;
  const int scanner_layer = voxel_coord(hs, occ.inv_resolution());

  std::stable_sort(seeds.begin(), seeds.end(), [&](const SeedVoxel& a, const SeedVoxel& b) {
    const int da = std::abs(a.voxel.z - scanner_layer), db = std::abs(b.voxel.z - scanner_layer);
    return std::tie(b.priority, da) < std::tie(a.priority, db);
  });

  const double min_clear = options.clearance_factor * mo.robot_radius;
  const double half_h = options.fov_margin * 0.5 * mo.camera.hfov();
  const double half_v = options.fov_margin * 0.5 * mo.camera.vfov();
  const double bin_width = kTwoPi / val.bins();
  const int bin_reach = static_cast<int>(std::floor(half_h / bin_width)) + 1;
  const int nbins = val.bins();
  // Offsets from a head's column to a view cell, within d_max: squared distance (m^2), the
  // nearest bin of the bearing from the cell to the head, and the bin steps from it whose yaw
  // keeps the head inside the margin of the field of view, in the order the search prefers them
  // (nearest the bearing first, then the lower step).
  struct Offset {
    double dh2;
    int bin;
    int steps_begin, steps_end;  // into `steps`
    int window_begin = 0;        // the steps span [window_begin, window_begin + width) mod bins
    int width = 0;
  };
  const int reach = static_cast<int>(std::ceil(mo.d_max / geo.resolution));
  std::vector<Offset> offsets(static_cast<std::size_t>((2 * reach + 1) * (2 * reach + 1)));
  std::vector<int> steps;
  std::vector<std::pair<double, int>> order;
  for (int dj = -reach; dj <= reach; ++dj)
    for (int di = -reach; di <= reach; ++di) {
      const double ddx = -di * geo.resolution, ddy = -dj * geo.resolution;  // cell -> head
      const double bearing = std::atan2(ddy, ddx);
      const int b = val.bin_of(bearing);
      const double off0 = angle_diff(b * bin_width, bearing);  // |off0| <= half a bin
      order.clear();
      for (int k = -bin_reach; k <= bin_reach; ++k) {
        const double off = std::fabs(off0 + k * bin_width);
        if (off <= half_h) order.emplace_back(off, k);
      }
      std::sort(order.begin(), order.end());
      const int begin = static_cast<int>(steps.size());
      int kmin = bin_reach + 1, kmax = -bin_reach - 1;
      for (const auto& [off, k] : order) {
        steps.push_back(k);
        kmin = std::min(kmin, k);
        kmax = std::max(kmax, k);
      }
      Offset& of = offsets[static_cast<std::size_t>((dj + reach) * (2 * reach + 1) + (di + reach))];
      of = {ddx * ddx + ddy * ddy, b, begin, static_cast<int>(steps.size())};
      if (!order.empty()) {  // |off0 + k w| <= half_h holds on an interval of k: no gaps
        of.window_begin = ((b + kmin) % nbins + nbins) % nbins;
        of.width = std::min(kmax - kmin + 1, nbins);
      }
    }
  // The most a bin holds within a window of bins is the value of the view the search prefers
  // there (the bin is needed for the returned view only): a window of w >= span bins is the max
  // of the span-wide maxima at its first bin and at its last span bins, each a table lookup
  // (sparse table; max is idempotent, so overlap does not matter).
  int min_width = nbins;
  for (const Offset& of : offsets)
    if (of.width > 0) min_width = std::min(min_width, of.width);
  int span = 1;
  while (span * 2 <= min_width) span *= 2;
  const VoxelBox& vbox = occ.states().box();
  const int x0 = vbox.lo.x, y0 = vbox.lo.y;  // voxel column of floor cell (0, 0)
  // Admissible view cells, once, each with its span-wide bin maxima (circular).
  std::vector<std::int32_t> slot_of(geo.size(), -1);
  std::int32_t slots = 0;
  for (std::size_t i = 0; i < geo.size(); ++i) {
    const Cell c = geo.cell_of_index(i);
    if (floor.clear(c, min_clear) && val.free(c) && (!reachable || (*reachable)[i]))
      slot_of[i] = slots++;
  }
  const auto nb = static_cast<std::size_t>(nbins);
  std::vector<std::size_t> cell_of_slot(static_cast<std::size_t>(slots));
  for (std::size_t i = 0; i < geo.size(); ++i)
    if (slot_of[i] >= 0) cell_of_slot[static_cast<std::size_t>(slot_of[i])] = i;
  std::vector<float> span_max(static_cast<std::size_t>(slots) * nb);
  tbb::parallel_for(std::size_t{0}, cell_of_slot.size(), [&](std::size_t k) {
    const std::size_t ci = cell_of_slot[k];
    thread_local std::vector<float> ext;  // the bins twice over
    ext.resize(2 * nb);
    for (std::size_t b = 0; b < nb; ++b)
      ext[b] = ext[b + nb] = val.value_unchecked(ci, static_cast<int>(b));
    for (std::size_t len = 1; len < static_cast<std::size_t>(span); len *= 2)
      for (std::size_t b = 0; b + len < 2 * nb; ++b) ext[b] = std::max(ext[b], ext[b + len]);
    std::copy(ext.begin(), ext.begin() + static_cast<std::ptrdiff_t>(nb),
              span_max.begin() + static_cast<std::ptrdiff_t>(k * nb));
  });

  std::vector<Pose2> tried;  // every view chosen so far, kept or dropped: its frustum removes seeds
  // The search never depends on importance: each view is scored in the background as soon as it
  // is found, while the search goes on. A batch closes when it could fill max_views; it waits for
  // its scores, and views at or below the threshold are dropped.
  std::deque<TaskView> pending;  // stable references for the scoring tasks
  tbb::task_group scoring;
  struct WaitOnExit {  // no scoring task outlives `pending`, also when the search throws
    tbb::task_group& group;
    ~WaitOnExit() {
      try {
        group.wait();
      } catch (...) {
      }
    }
  } wait_on_exit{scoring};
  auto found = [&](const TaskView& tv) {
    pending.push_back(tv);
    if (!options.score) return;
    scoring.run([&, slot = &pending.back()] {
      slot->importance =
          view_importance(importance_state, mo, slot->view, options.importance).importance;
    });
  };
  auto score_pending = [&] {
    scoring.wait();
    for (const TaskView& tv : pending) {
      if (options.score && !(tv.importance > options.threshold)) {
        ++out.dropped;
      } else {
        out.views.push_back(tv);
      }
    }
    pending.clear();
  };
  // Heads without a view suppress the seeds next to them (their neighbours almost always fail
  // the same way, and each failure costs a full candidate search).
  std::unordered_set<std::uint64_t> failed;
  auto key = [](const VoxelIndex& v) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(v.x) & 0x1fffff) << 42) |
           (static_cast<std::uint64_t>(static_cast<std::uint32_t>(v.y) & 0x1fffff) << 21) |
           static_cast<std::uint64_t>(static_cast<std::uint32_t>(v.z) & 0x1fffff);
  };
  auto fail = [&](const VoxelIndex& v) {
    ++out.no_view;
    for (int dz = -options.failure_radius; dz <= options.failure_radius; ++dz)
      for (int dy = -options.failure_radius; dy <= options.failure_radius; ++dy)
        for (int dx = -options.failure_radius; dx <= options.failure_radius; ++dx)
          failed.insert(key(v + VoxelIndex{dx, dy, dz}));
  };
  // The view of a head (or none) depends on the maps only, not on the search's state: heads are
  // looked at in small batches on both cores, then taken in seed order as the serial search would.
  auto find_view = [&](const SeedVoxel& seed) -> std::optional<Candidate> {
    const Vec3 hc = occ.center_of(seed.voxel);
    // Ring of horizontal distances from which the head is in range and inside the vertical FOV.
    const double dz = hc.z - hs;
    if (std::fabs(dz) >= mo.d_max) return std::nullopt;
    const double dh_max = std::sqrt(mo.d_max * mo.d_max - dz * dz);
    const double dh_min = std::max(std::sqrt(std::max(0.0, mo.d_min * mo.d_min - dz * dz)),
                                   std::fabs(dz) / std::tan(half_v));
    if (dh_min > dh_max) return std::nullopt;
    // The best max_candidates candidates, as a heap whose front is the worst kept: only these are
    // ever tried, in the order of their keys (a total order), so they are all the search needs.
    thread_local std::vector<Candidate> cands;  // kept across heads: no allocation per head
    cands.clear();
    const auto cap = static_cast<std::size_t>(std::max(0, options.max_candidates));
    const auto better = [](const Candidate& a, const Candidate& b) { return worse(b, a); };
    // Head and view cells share the grid, so bearings depend on the integer offset only.
    const Cell hcell{seed.voxel.x - x0, seed.voxel.y - y0};
    const int r = std::min(reach, static_cast<int>(std::ceil(dh_max / geo.resolution)));
    const Cell lo{hcell.ix - r, hcell.iy - r}, hi{hcell.ix + r, hcell.iy + r};
    for (int j = std::max(lo.iy, 0); j <= std::min(hi.iy, geo.height - 1); ++j) {
      // The cells of this row inside the ring, with a cell to spare on each side (the exact test
      // is below): |di| in [inner, outer].
      const double ddy = (j - hcell.iy) * geo.resolution, ddy2 = ddy * ddy;
      if (ddy2 > dh_max * dh_max + geo.resolution) continue;
      const int outer = std::min(
          r,
          static_cast<int>(std::sqrt(std::max(0.0, dh_max * dh_max - ddy2)) / geo.resolution) + 1);
      const int inner = std::max(
          0,
          static_cast<int>(std::sqrt(std::max(0.0, dh_min * dh_min - ddy2)) / geo.resolution) - 1);
      for (int side = 0; side < 2; ++side) {
        // side 0: di in [-outer, -inner]; side 1: di in [max(inner, 1 if inner == 0), outer]
        const int from = side == 0 ? -outer : (inner == 0 ? 1 : inner);
        const int to = side == 0 ? -inner : outer;
        for (int i = std::max(hcell.ix + from, 0); i <= std::min(hcell.ix + to, geo.width - 1);
             ++i) {
          const std::size_t ci = static_cast<std::size_t>(j) * geo.width + i;
          const std::int32_t sl = slot_of[ci];
          if (sl < 0) continue;
          const int oi = (j - hcell.iy + reach) * (2 * reach + 1) + (i - hcell.ix + reach);
          const Offset& of = offsets[static_cast<std::size_t>(oi)];
          const double dh2 = of.dh2;
          if (dh2 < dh_min * dh_min || dh2 > dh_max * dh_max) continue;
          if (of.width == 0) continue;
          const float* m = span_max.data() + static_cast<std::size_t>(sl) * nb;
          float best = m[of.window_begin];
          for (int a = span; a < of.width; a += span) {
            const int last = std::min(a, of.width - span) + of.window_begin;
            best = std::max(best, m[last >= nbins ? last - nbins : last]);
          }
          if (best < 0.0f) continue;
          if (cands.size() == cap && (cap == 0 || best < cands.front().validness)) continue;
          const Candidate c = candidate(
              best, std::fabs(std::sqrt(dh2 + dz * dz) - options.preferred_distance), ci, oi);
          if (cands.size() < cap) {
            cands.push_back(c);
            std::push_heap(cands.begin(), cands.end(), better);
          } else if (worse(cands.front(), c)) {
            std::pop_heap(cands.begin(), cands.end(), better);
            cands.back() = c;
            std::push_heap(cands.begin(), cands.end(), better);
          }
        }
      }
    }
    // A visible head is entered from a known free face neighbour (or from the camera's own
    // voxel): the one on the side the ray comes from, along the axis of its last step. Heads no
    // view sees (most of the late search) are mostly settled by these six lookups, not by walks.
    bool free_face[6];
    static constexpr int kFace[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                        {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    for (int f = 0; f < 6; ++f)
      free_face[f] = occ.state(seed.voxel + VoxelIndex{kFace[f][0], kFace[f][1], kFace[f][2]}) ==
                     VoxelState::kFree;
    auto entry_blocked = [&](const Vec3& from) {
      const VoxelIndex start = occ.index_of(from);
      const VoxelIndex& t = seed.voxel;
      if (std::abs(start.x - t.x) + std::abs(start.y - t.y) + std::abs(start.z - t.z) <= 1)
        return false;            // the walk skips the camera's voxel, whatever it holds
      const Vec3 d = hc - from;  // a ray heading -x enters through the +x face, and so on
      if (std::fabs(d.x) >= 1e-12 && free_face[d.x < 0 ? 0 : 1]) return false;
      if (std::fabs(d.y) >= 1e-12 && free_face[d.y < 0 ? 2 : 3]) return false;
      if (std::fabs(d.z) >= 1e-12 && free_face[d.z < 0 ? 4 : 5]) return false;
      return true;
    };
    std::sort(cands.begin(), cands.end(), better);  // the best first
    for (const Candidate& c : cands) {
      const Point2 p = geo.cell_center(geo.cell_of_index(c.cell));
      const Vec3 from{p.x, p.y, hs};
      if (!entry_blocked(from) && voxel_visible(occ, from, seed.voxel)) return c;
    }
    return std::nullopt;
  };
  // The bin of a view: the most valid in the window, the nearest the bearing among equals (the
  // first of the preferred order that no later one beats; 1 is the most a bin can hold).
  auto view_bin = [&](const Candidate& c) {
    const Offset& of = offsets[static_cast<std::size_t>(c.offset)];
    float best = -1.0f;
    int best_bin = of.bin;
    for (int q = of.steps_begin; q < of.steps_end; ++q) {
      const int bk = of.bin + steps[static_cast<std::size_t>(q)];
      const int b = bk < 0 ? bk + nbins : (bk >= nbins ? bk - nbins : bk);
      const float v = val.value_unchecked(c.cell, b);
      if (v > best) {
        best = v;
        best_bin = b;
        if (v >= 1.0f) break;
      }
    }
    return best_bin;
  };
  // Whether a view chosen so far, from tried[from] on, already sees the head.
  auto covered_by_tried = [&](const SeedVoxel& seed, std::size_t from) {
    const Vec3 hc = occ.center_of(seed.voxel);
    for (std::size_t k = from; k < tried.size(); ++k) {
      const Pose2& t = tried[k];
      if (in_frustum(t, mo, hc, mo.d_max) &&
          (!options.occlusion_aware || voxel_visible(occ, {t.x, t.y, hs}, seed.voxel)))
        return true;
    }
    return false;
  };
  constexpr std::size_t kLook = 2;  // measured best of 1, 2, 4, 8 (the rest is wasted work)
  struct Ahead {
    std::size_t seed;
    std::size_t tried_checked;  // tried[0, this) did not cover it when it was looked ahead
    std::optional<Candidate> view;
  };
  std::vector<Ahead> batch;
  std::size_t next = 0;
  bool stop = false;
  while (!stop && next < seeds.size()) {
    // Look ahead: the next kLook heads that pass the filters as the search stands (and the seeds
    // that do not, in between) get their views found on both cores.
    batch.clear();
    std::vector<char> look;
    std::size_t looking = 0;
    for (; next < seeds.size() && looking < kLook; ++next) {
      const SeedVoxel& seed = seeds[next];
      const bool passes = !failed.count(key(seed.voxel)) && !covered_by_tried(seed, 0);
      batch.push_back({next, tried.size(), std::nullopt});
      look.push_back(passes ? 1 : 0);
      looking += passes;
    }
    tbb::parallel_for(std::size_t{0}, batch.size(), [&](std::size_t k) {
      if (look[k]) batch[k].view = find_view(seeds[batch[k].seed]);
    });
    // Take them in seed order, re-checked against what the heads before them changed.
    for (std::size_t k = 0; k < batch.size(); ++k) {
      const SeedVoxel& seed = seeds[batch[k].seed];
      if ((options.max_views && out.views.size() >= options.max_views) ||
          (options.max_heads && static_cast<std::size_t>(out.heads) >= options.max_heads)) {
        stop = true;
        break;
      }
      if (failed.count(key(seed.voxel))) {
        ++out.suppressed;
        continue;
      }
      if (!look[k] || covered_by_tried(seed, batch[k].tried_checked)) {
        ++out.covered;
        continue;
      }
      ++out.heads;
      if (!batch[k].view) {
        fail(seed.voxel);
        continue;
      }
      const Candidate pick = *batch[k].view;
      const Point2 p = geo.cell_center(geo.cell_of_index(pick.cell));
      TaskView tv;
      tv.view = Pose2{p.x, p.y, val.bin_yaw(view_bin(pick))};
      tv.validness = pick.validness;
      tv.target = occ.center_of(seed.voxel);
      tried.push_back(tv.view);
      found(tv);
      if (!options.max_views || out.views.size() + pending.size() >= options.max_views)
        score_pending();
    }
  }
  score_pending();
  (void)res;
  return out;
}

std::vector<ParamSpec> view_search_params() {
  using P = ParamSpec;
  const ViewSearchOptions d;  // the one source of these defaults
  return {P::real("clearance_factor", d.clearance_factor, 1.0, 10.0,
                  "view positions need clearance > factor * robot radius"),
          P::real("preferred_distance", d.preferred_distance, 0.0, 10.0,
                  "tie-break among equally valid views: distance to the target, m"),
          P::real("fov_margin", d.fov_margin, 0.1, 1.0,
                  "targets must lie within this share of the half fields of view"),
          P::integer("max_candidates", d.max_candidates, 1, 1000000,
                     "visibility checks per target before giving it up")};
}

void read_view_search_params(const ParamSet& p, ViewSearchOptions& o) {
  o.clearance_factor = p.get_double("clearance_factor");
  o.preferred_distance = p.get_double("preferred_distance");
  o.fov_margin = p.get_double("fov_margin");
  o.max_candidates = static_cast<int>(p.get_int("max_candidates"));
}

ParamSpec importance_stride_param() {
  return ParamSpec::integer("importance_stride", ImportanceOptions{}.stride_px, 1, 64,
                            "pixel stride of the importance rays at the simulated resolution");
}

}  // namespace omtscan
