#include "scanner/mapping/occupancy_map.hpp"

#include <octomap/OcTree.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.hpp"

namespace omtscan {

namespace {

constexpr int kKeyOffset = 32768;  // octomap's tree_max_val at depth 16

octomap::OcTreeKey to_key(const VoxelIndex& v) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(v.x + kKeyOffset),
                            static_cast<octomap::key_type>(v.y + kKeyOffset),
                            static_cast<octomap::key_type>(v.z + kKeyOffset));
}
void require(bool ok, const char* what) {
  if (!ok) throw InvalidArgument(std::string("OccupancyOptions: ") + what);
}

}  // namespace

void OccupancyOptions::validate() const {
  require(resolution > 0.0 && std::isfinite(resolution), "resolution must be > 0");
  require(min_range >= 0.0 && max_range > min_range, "need 0 <= min_range < max_range");
  require(prob_hit > 0.5 && prob_hit < 1.0, "prob_hit must be in (0.5, 1)");
  require(prob_miss > 0.0 && prob_miss < 0.5, "prob_miss must be in (0, 0.5)");
  require(clamp_min > 0.0 && clamp_min < occupancy_threshold && occupancy_threshold < clamp_max &&
              clamp_max < 1.0,
          "need 0 < clamp_min < occupancy_threshold < clamp_max < 1");
  require(grow_margin >= 0.0, "grow_margin must be >= 0");
}

struct OccupancyMap::Impl {
  explicit Impl(const OccupancyOptions& o) : tree(o.resolution) {
    tree.setProbHit(o.prob_hit);
    tree.setProbMiss(o.prob_miss);
    tree.setClampingThresMin(o.clamp_min);
    tree.setClampingThresMax(o.clamp_max);
    tree.setOccupancyThres(o.occupancy_threshold);
  }
  octomap::OcTree tree;
  std::vector<VoxelIndex> occupied, free;
  std::vector<std::vector<std::size_t>> chunk_free;
  std::vector<Vec3> ends;
};

OccupancyMap::OccupancyMap(OccupancyOptions options)
    : options_((options.validate(), options)),
      inv_res_(1.0 / options.resolution),
      states_(static_cast<std::uint8_t>(VoxelState::kUnknown)),
      stamps_(0),
      impl_(std::make_unique<Impl>(options_)) {}

OccupancyMap::~OccupancyMap() = default;
OccupancyMap::OccupancyMap(OccupancyMap&&) noexcept = default;
OccupancyMap& OccupancyMap::operator=(OccupancyMap&&) noexcept = default;

bool OccupancyMap::ensure_covers(const VoxelBox& box, bool pad_z) {
  if (states_.box().contains(box)) return false;
  const int m = static_cast<int>(std::ceil(options_.grow_margin * inv_res_));
  const int mz = pad_z ? m : 0;
  const VoxelBox padded{{box.lo.x - m, box.lo.y - m, box.lo.z - mz},
                        {box.hi.x + m, box.hi.y + m, box.hi.z + mz}};
  states_.ensure(padded);
  stamps_.ensure(padded);
  return true;
}

OccupancyUpdate OccupancyMap::insert(const DepthFrame& frame) {
  frame.camera.validate();
  const int w = frame.width(), h = frame.height();
  if (frame.depth.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h)) {
    throw InvalidArgument("OccupancyMap::insert: depth image has " +
                          std::to_string(frame.depth.size()) + " pixels, camera model says " +
                          std::to_string(w) + " x " + std::to_string(h));
  }
  std::vector<Vec3> hits, clears;
  hits.reserve(frame.depth.size());
  const double c = std::cos(frame.yaw), s = std::sin(frame.yaw);
  const double fx = frame.camera.sim_fx(), fy = frame.camera.sim_fy();
  const double cx = frame.camera.sim_cx(), cy = frame.camera.sim_cy();
  for (int v = 0; v < h; ++v) {
    const double yc = (v + 0.5 - cy) / fy;
    for (int u = 0; u < w; ++u) {
      const double xc = (u + 0.5 - cx) / fx;
      const Vec3 r{c + xc * s, s - xc * c, -yc};  // same as DepthFrame::ray, trig hoisted
      const double d = frame.depth[static_cast<std::size_t>(v) * w + u];
      if (d < 0.0) continue;  // dropped (kDroppedDepth): no evidence either way
      if (d >= options_.min_range && d <= options_.max_range) {
        hits.push_back(frame.origin + r * d);
      } else if (d <= 0.0 || d > options_.max_range || !std::isfinite(d)) {
        clears.push_back(frame.origin + r * options_.max_range);
      }
    }
  }
  return insert_rays(frame.origin, hits, clears);
}

OccupancyUpdate OccupancyMap::insert_rays(const Vec3& origin, std::span<const Vec3> hits,
                                          std::span<const Vec3> clears) {
  OccupancyUpdate out;
  out.rays = hits.size() + clears.size();
  if (out.rays == 0) return out;
  // Grow the mirror so every voxel this insertion can touch is inside it.
  VoxelBox need{index_of(origin), index_of(origin) + VoxelIndex{1, 1, 1}};
  auto extend = [&](const Vec3& p) {
    const VoxelIndex v = index_of(p);
    need = VoxelBox::merge(need, {v + VoxelIndex{-1, -1, -1}, v + VoxelIndex{2, 2, 2}});
  };
  for (const Vec3& p : hits) extend(p);
  for (const Vec3& p : clears) extend(p);
  ensure_covers(need);

  // Per-insertion stamps deduplicate the touched voxels: epoch e has "occupied" = base and "free,
  // claimed by ray chunk c" = base + 1 + c. Hits win over free space, as in octomap's
  // insertPointCloud. Stamps are bytes (cache-friendly); every kEpochs insertions they are reset.
  constexpr int kChunks = 8;
  constexpr int kPerEpoch = kChunks + 2;  // occupied, free by chunk 0..7, end of a clearing ray
  constexpr int kEpochs = 255 / kPerEpoch;
  if (epoch_ == kEpochs) {
    stamps_.fill_all(0);
    epoch_ = 0;
  }
  ++epoch_;
  const auto occ_stamp = static_cast<std::uint8_t>((epoch_ - 1) * kPerEpoch + 1);
  auto free_stamp = [&](int chunk) { return static_cast<std::uint8_t>(occ_stamp + 1 + chunk); };
  const auto clear_end_stamp = static_cast<std::uint8_t>(occ_stamp + 1 + kChunks);
  impl_->occupied.clear();
  impl_->free.clear();
  for (const Vec3& p : hits) {
    const VoxelIndex v = index_of(p);
    const std::size_t i = stamps_.index(v);
    if (stamps_[i] == occ_stamp) continue;
    stamps_[i] = occ_stamp;
    impl_->occupied.push_back(v);
  }
  // Ray end points. Discretized (octomap's insertPointCloud(..., discretize = true)): one ray to
  // the centre of each distinct end voxel, so the many pixels that end in the same voxel cost
  // one traversal. Otherwise one ray per pixel.
  std::vector<Vec3>& ends = impl_->ends;
  ends.clear();
  if (options_.discretize) {
    for (const VoxelIndex& v : impl_->occupied) ends.push_back(center_of(v));
    for (const Vec3& p : clears) {
      const VoxelIndex v = index_of(p);
      std::uint8_t& st = stamps_[stamps_.index(v)];
      if (st == occ_stamp || st == clear_end_stamp) continue;
      st = clear_end_stamp;
      ends.push_back(center_of(v));
    }
  } else {
    ends.insert(ends.end(), hits.begin(), hits.end());
    ends.insert(ends.end(), clears.begin(), clears.end());
  }
  // The voxels from the origin's up to (excluding) the end point's: the traversal of
  // octomap::OcTreeBaseImpl::computeRayKeys (Amanatides & Woo), run on the dense mirror in double
  // precision with linear indices. Rays are traced in kChunks contiguous chunks in parallel; a
  // voxel belongs to the lowest chunk that crosses it (compare-and-swap on its stamp), so the
  // resulting list and order do not depend on scheduling.
  const VoxelIndex vo = index_of(origin);
  const std::ptrdiff_t stride[3] = {1, stamps_.stride_y(), stamps_.stride_z()};
  const std::size_t io = stamps_.index(vo);
  const double res = options_.resolution;
  const std::size_t n_rays = ends.size();
  auto& lists = impl_->chunk_free;
  lists.resize(kChunks);
  auto trace_chunk = [&](int chunk) {
    std::vector<std::size_t>& list = lists[static_cast<std::size_t>(chunk)];
    list.clear();
    const std::uint8_t mine = free_stamp(chunk);
    auto visit = [&](std::size_t i) {
      std::atomic_ref<std::uint8_t> st(stamps_[i]);
      std::uint8_t s = st.load(std::memory_order_relaxed);
      while (true) {
        if (s >= occ_stamp && s <= mine) return;  // occupied, or free for this or a lower chunk
        if (st.compare_exchange_weak(s, mine, std::memory_order_relaxed)) {
          list.push_back(i);
          return;
        }
      }
    };
    const std::size_t r0 = n_rays * chunk / kChunks, r1 = n_rays * (chunk + 1) / kChunks;
    for (std::size_t r = r0; r < r1; ++r) {
      const Vec3& end = ends[r];
      const VoxelIndex ve = index_of(end);
      if (ve == vo) continue;
      const Vec3 d = end - origin;
      const double len = d.norm();
      const double dir[3] = {d.x / len, d.y / len, d.z / len};
      const double o[3] = {origin.x, origin.y, origin.z};
      const int idx[3] = {vo.x, vo.y, vo.z};
      std::ptrdiff_t step[3];
      double t_max[3], t_delta[3];
      for (int a = 0; a < 3; ++a) {
        if (dir[a] > 0.0) {
          step[a] = stride[a];
          t_max[a] = ((idx[a] + 1) * res - o[a]) / dir[a];
          t_delta[a] = res / dir[a];
        } else if (dir[a] < 0.0) {
          step[a] = -stride[a];
          t_max[a] = (idx[a] * res - o[a]) / dir[a];
          t_delta[a] = -res / dir[a];
        } else {
          step[a] = 0;
          t_max[a] = t_delta[a] = std::numeric_limits<double>::infinity();
        }
      }
      const std::size_t iend = stamps_.index(ve);
      std::size_t i = io;
      visit(i);
      // Scalar form (no indexed arrays in the loop: they stall on store forwarding).
      double tx = t_max[0], ty = t_max[1], tz = t_max[2];
      const double dtx = t_delta[0], dty = t_delta[1], dtz = t_delta[2];
      const std::ptrdiff_t sx = step[0], sy = step[1], sz = step[2];
      while (true) {
        double t;
        std::ptrdiff_t di;
        if (tx < ty && tx < tz) {
          t = tx;
          tx += dtx;
          di = sx;
        } else if (ty < tz) {
          t = ty;
          ty += dty;
          di = sy;
        } else {
          t = tz;
          tz += dtz;
          di = sz;
        }
        if (t > len) break;  // the end point lies in the current voxel (rounding)
        i = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) + di);
        if (i == iend) break;
        visit(i);
      }
    }
  };
  tbb::parallel_for(0, kChunks, trace_chunk);
  for (int c = 0; c < kChunks; ++c) {
    for (std::size_t i : lists[static_cast<std::size_t>(c)]) {
      if (stamps_[i] == free_stamp(c)) impl_->free.push_back(stamps_.voxel_of_index(i));
    }
  }

  // Lazy updates: inner nodes are not needed (queries use the mirror; .bt export writes leaves).
  auto apply = [&](const std::vector<VoxelIndex>& voxels, bool occupied) {
    for (const VoxelIndex& v : voxels) {
      const octomap::OcTreeNode* node = impl_->tree.updateNode(to_key(v), occupied, true);
      const auto now = static_cast<std::uint8_t>(
          impl_->tree.isNodeOccupied(node) ? VoxelState::kOccupied : VoxelState::kFree);
      const std::size_t i = states_.index(v);
      if (states_[i] != now) {
        states_[i] = now;
        out.changed.push_back(v);
      }
    }
  };
  apply(impl_->free, false);
  apply(impl_->occupied, true);
  out.voxels_updated = impl_->free.size() + impl_->occupied.size();
  out.rays_traced = ends.size();
  return out;
}

double OccupancyMap::probability(const VoxelIndex& v) const {
  const octomap::OcTreeNode* node = impl_->tree.search(to_key(v));
  return node ? node->getOccupancy() : -1.0;
}

std::size_t OccupancyMap::count(VoxelState s) const {
  const auto target = static_cast<std::uint8_t>(s);
  return static_cast<std::size_t>(std::count(states_.data().begin(), states_.data().end(), target));
}

std::size_t OccupancyMap::tree_leaf_count() const {
  return impl_->tree.getNumLeafNodes();
}

std::string OccupancyMap::to_bt() const {
  std::ostringstream os(std::ios::out | std::ios::binary);
  if (!impl_->tree.writeBinaryConst(os))
    throw Error("OccupancyMap: octomap failed to serialise the tree");
  return std::move(os).str();
}

}  // namespace omtscan
