#include "scanner/mapping/scan_state.hpp"

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "core/error.hpp"
#include "scanner/mapping/depth_edge_filter.hpp"

namespace omtscan {

void ScanStateOptions::validate() const {
  occupancy.validate();
  tsdf.validate();
  if (!(edge_max_jump >= 0.0) || !std::isfinite(edge_max_jump)) {
    throw InvalidArgument("ScanStateOptions: edge_max_jump must be finite and >= 0");
  }
}

void MapChange::merge(const MapChange& other) {
  occupancy.insert(occupancy.end(), other.occupancy.begin(), other.occupancy.end());
  tsdf_blocks.insert(tsdf_blocks.end(), other.tsdf_blocks.begin(), other.tsdf_blocks.end());
  footprints = footprints || other.footprints;
}

void MapChange::compact() {
  auto dedupe = [](std::vector<VoxelIndex>& v) {
    auto key = [](const VoxelIndex& a) { return std::tuple{a.x, a.y, a.z}; };
    std::sort(v.begin(), v.end(),
              [&](const VoxelIndex& a, const VoxelIndex& b) { return key(a) < key(b); });
    v.erase(std::unique(v.begin(), v.end(),
                        [&](const VoxelIndex& a, const VoxelIndex& b) { return key(a) == key(b); }),
            v.end());
  };
  dedupe(occupancy);
  dedupe(tsdf_blocks);
}

ScanState::ScanState(ScanStateOptions options)
    : options_((options.validate(), options)),
      occupancy_(options_.occupancy),
      tsdf_(options_.tsdf) {}

MapChange ScanState::integrate(const DepthFrame& raw) {
  MapChange change;
  DepthFrame filtered;
  if (options_.edge_max_jump > 0.0) {
    filtered = raw;
    drop_edge_pixels(filtered.depth, filtered.width(), filtered.height(), options_.edge_max_jump);
  }
  const DepthFrame& frame = options_.edge_max_jump > 0.0 ? filtered : raw;
  // Occupancy and TSDF share nothing: fused side by side.
  OccupancyUpdate occ;
  TsdfUpdate ts;
  tbb::parallel_invoke([&] { occ = occupancy_.insert(frame); },
                       [&] { ts = tsdf_.integrate(frame); });
  refresh_weights(ts.blocks);
  change.occupancy = std::move(occ.changed);
  change.tsdf_blocks = std::move(ts.blocks);
  ++frames_;
  last_stamp_ = std::max(last_stamp_, frame.stamp_s);
  last_views_[frame.robot] = Pose2{frame.origin.x, frame.origin.y, frame.yaw};
  return change;
}

MapChange ScanState::mark_footprint(Point2 centre, double radius) {
  if (!(radius >= 0.0) || !std::isfinite(centre.x) || !std::isfinite(centre.y)) {
    throw InvalidArgument("ScanState::mark_footprint: need a finite centre and radius >= 0");
  }
  const double res = resolution(), inv = occupancy_.inv_resolution();
  const int x0 = voxel_coord(centre.x - radius, inv), x1 = voxel_coord(centre.x + radius, inv);
  const int y0 = voxel_coord(centre.y - radius, inv), y1 = voxel_coord(centre.y + radius, inv);
  const VoxelBox& box = occupancy_.states().box();
  const int z0 = box.empty() ? 0 : box.lo.z, z1 = box.empty() ? 1 : box.hi.z;
  // The box's own z range needs no margin (padding it grew the mirror by 2 m in z at every
  // footprint that widened the floor: about 70 m tall on a 1000 m^2 floor).
  occupancy_.ensure_covers({{x0, y0, z0}, {x1 + 1, y1 + 1, z1}}, box.empty());
  footprints_.insert(pack(voxel_coord(centre.x, inv), voxel_coord(centre.y, inv)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double cx = (x + 0.5) * res, cy = (y + 0.5) * res;
      if (std::hypot(cx - centre.x, cy - centre.y) <= radius) footprints_.insert(pack(x, y));
    }
  }
  MapChange change;
  change.footprints = true;
  return change;
}

MapChange ScanState::mark_path(std::span<const Point2> path, double radius) {
  MapChange change;
  if (path.empty()) return change;
  const double step = 0.5 * resolution();
  change.merge(mark_footprint(path[0], radius));
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double len = distance(path[i - 1], path[i]);
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 1; k <= n; ++k) {
      change.merge(mark_footprint(
          path[i - 1] + (path[i] - path[i - 1]) * (static_cast<double>(k) / n), radius));
    }
  }
  return change;
}

GridGeometry ScanState::floor_geometry() const {
  const VoxelBox& box = occupancy_.states().box();
  GridGeometry g;
  g.resolution = resolution();
  if (box.empty()) return g;
  g.origin = {box.lo.x * g.resolution, box.lo.y * g.resolution};
  g.width = box.nx();
  g.height = box.ny();
  return g;
}

namespace {
std::vector<std::pair<int, int>> unpack_cells(const std::unordered_set<std::uint64_t>& cells) {
  std::vector<std::pair<int, int>> out;
  out.reserve(cells.size());
  for (std::uint64_t k : cells) {
    out.emplace_back(static_cast<int>(static_cast<std::uint32_t>(k >> 32)),
                     static_cast<int>(static_cast<std::uint32_t>(k & 0xffffffffu)));
  }
  return out;
}
}  // namespace

std::vector<std::pair<int, int>> ScanState::footprint_cells() const {
  return unpack_cells(footprints_);
}

std::vector<std::pair<int, int>> ScanState::contact_cells() const {
  return unpack_cells(contacts_);
}

std::vector<std::pair<int, int>> ScanState::obstacle_cells() const {
  return unpack_cells(obstacles_);
}

std::pair<int, int> ScanState::cover_column(Point2 at, const char* who) {
  if (!std::isfinite(at.x) || !std::isfinite(at.y)) {
    throw InvalidArgument(std::string("ScanState::") + who + ": need a finite point");
  }
  const double inv = occupancy_.inv_resolution();
  const int x = voxel_coord(at.x, inv), y = voxel_coord(at.y, inv);
  const VoxelBox& box = occupancy_.states().box();
  const int z0 = box.empty() ? 0 : box.lo.z, z1 = box.empty() ? 1 : box.hi.z;
  occupancy_.ensure_covers({{x, y, z0}, {x + 1, y + 1, z1}}, box.empty());  // as mark_footprint
  return {x, y};
}

MapChange ScanState::mark_contact(Point2 at) {
  const auto [x, y] = cover_column(at, "mark_contact");
  contacts_.insert(pack(x, y));
  MapChange change;
  change.footprints = true;
  return change;
}

MapChange ScanState::mark_obstacle(Point2 at, bool* fresh) {
  const auto [x, y] = cover_column(at, "mark_obstacle");
  const bool inserted = obstacles_.insert(pack(x, y)).second;
  if (fresh) *fresh = inserted;
  MapChange change;
  change.footprints = inserted;
  return change;
}

float ScanState::weight_from_tsdf(const VoxelIndex& v) const {
  const double res = resolution();
  const Vec3 lo{v.x * res, v.y * res, v.z * res};
  return tsdf_.max_weight_in(lo, lo + Vec3{res, res, res});
}

float ScanState::surface_weight(const VoxelIndex& v) const {
  return weights_.contains(v) ? weights_.get(v) : weight_from_tsdf(v);
}

void ScanState::refresh_weights(const std::vector<VoxelIndex>& blocks) {
  weights_.ensure(occupancy_.states().box());
  const double inv = occupancy_.inv_resolution();
  const double span = kTsdfBlock * tsdf_.voxel_size();
  // The new values read only the TSDF: computed per block on both cores, written after (the
  // boxes of neighbouring blocks share a layer of voxels).
  std::vector<std::vector<std::pair<VoxelIndex, float>>> fresh(blocks.size());
  tbb::parallel_for(std::size_t{0}, blocks.size(), [&](std::size_t k) {
    const VoxelIndex& b = blocks[k];
    const Vec3 lo{b.x * span, b.y * span, b.z * span};
    const VoxelIndex a = voxel_of(lo, inv), c = voxel_of(lo + Vec3{span, span, span}, inv);
    const std::vector<float> w = tsdf_.max_weights_of_cells(a, c, resolution());
    std::size_t i = 0;
    for (int z = a.z; z <= c.z; ++z)
      for (int y = a.y; y <= c.y; ++y)
        for (int x = a.x; x <= c.x; ++x, ++i) {
          const VoxelIndex v{x, y, z};
          if (weights_.contains(v)) fresh[k].emplace_back(v, w[i]);
        }
  });
  for (const auto& part : fresh)
    for (const auto& [v, w] : part) weights_.set(v, w);
}

}  // namespace omtscan
