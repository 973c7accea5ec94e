#include "scanner/occupancy_map.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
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
VoxelIndex from_key(const octomap::OcTreeKey& k) {
  return {static_cast<int>(k[0]) - kKeyOffset, static_cast<int>(k[1]) - kKeyOffset,
          static_cast<int>(k[2]) - kKeyOffset};
}
octomap::point3d to_point(const Vec3& p) {
  return octomap::point3d(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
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
  octomap::KeyRay ray;
  std::vector<VoxelIndex> occupied, free;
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

bool OccupancyMap::ensure_covers(const VoxelBox& box) {
  if (states_.box().contains(box)) return false;
  const int m = static_cast<int>(std::ceil(options_.grow_margin * inv_res_));
  const VoxelBox padded{{box.lo.x - m, box.lo.y - m, box.lo.z - m}, {box.hi.x + m, box.hi.y + m, box.hi.z + m}};
  states_.ensure(padded);
  stamps_.ensure(padded);
  return true;
}

OccupancyUpdate OccupancyMap::insert(const DepthFrame& frame) {
  frame.camera.validate();
  const int w = frame.width(), h = frame.height();
  if (frame.depth.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h)) {
    throw InvalidArgument("OccupancyMap::insert: depth image has " + std::to_string(frame.depth.size()) +
                          " pixels, camera model says " + std::to_string(w) + " x " + std::to_string(h));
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

  // Stamps: 2n + 1 marks "occupied in insertion n", 2n "free in insertion n". Hits win over
  // free space, as in octomap's insertPointCloud.
  ++insertion_;
  const std::uint32_t occ_stamp = 2 * insertion_ + 1, free_stamp = 2 * insertion_;
  impl_->occupied.clear();
  impl_->free.clear();
  for (const Vec3& p : hits) {
    const VoxelIndex v = index_of(p);
    const std::size_t i = stamps_.index(v);
    if (stamps_[i] == occ_stamp) continue;
    stamps_[i] = occ_stamp;
    impl_->occupied.push_back(v);
  }
  auto trace = [&](const Vec3& end) {
    if (!impl_->tree.computeRayKeys(to_point(origin), to_point(end), impl_->ray)) return;
    for (const octomap::OcTreeKey& k : impl_->ray) {
      const VoxelIndex v = from_key(k);
      if (!stamps_.contains(v)) continue;  // float rounding at the box edge; cannot happen inside
      const std::size_t i = stamps_.index(v);
      if (stamps_[i] == occ_stamp || stamps_[i] == free_stamp) continue;
      stamps_[i] = free_stamp;
      impl_->free.push_back(v);
    }
  };
  for (const Vec3& p : hits) trace(p);
  for (const Vec3& p : clears) trace(p);

  // Lazy updates: inner nodes are not needed (queries use the mirror; .bt export writes leaves).
  auto apply = [&](const std::vector<VoxelIndex>& voxels, bool occupied) {
    for (const VoxelIndex& v : voxels) {
      const octomap::OcTreeNode* node = impl_->tree.updateNode(to_key(v), occupied, true);
      const auto now = static_cast<std::uint8_t>(impl_->tree.isNodeOccupied(node) ? VoxelState::kOccupied
                                                                                 : VoxelState::kFree);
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

std::size_t OccupancyMap::tree_leaf_count() const { return impl_->tree.getNumLeafNodes(); }

std::string OccupancyMap::to_bt() const {
  std::ostringstream os(std::ios::out | std::ios::binary);
  if (!impl_->tree.writeBinaryConst(os)) throw Error("OccupancyMap: octomap failed to serialise the tree");
  return std::move(os).str();
}

}  // namespace omtscan
