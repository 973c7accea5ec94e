#include "scanner/mapping/tsdf.hpp"

// octomap ships Paul Bourke's marching-cubes tables (BSD); MCTables.h needs point3d declared.
// clang-format off
#include <octomap/octomap_types.h>
#include <octomap/MCTables.h>
// clang-format on

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace omtscan {

namespace {

constexpr int kBlockVoxels = kTsdfBlock * kTsdfBlock * kTsdfBlock;
constexpr float kMaxCrossingJumpVoxels =
    3.0f;                                 // larger jumps between neighbours are discontinuities
constexpr double kSmoothDepthJump = 0.1;  // m; 2 x 2 pixel blocks spanning more are edges

std::uint64_t pack(const VoxelIndex& b) {
  constexpr std::int64_t kOff = 1 << 20;
  return (static_cast<std::uint64_t>(b.x + kOff) << 42) |
         (static_cast<std::uint64_t>(b.y + kOff) << 21) | static_cast<std::uint64_t>(b.z + kOff);
}

int local_index(const VoxelIndex& v, const VoxelIndex& block) {
  return ((v.z - block.z * kTsdfBlock) * kTsdfBlock + (v.y - block.y * kTsdfBlock)) * kTsdfBlock +
         (v.x - block.x * kTsdfBlock);
}

bool vec_less(const VoxelIndex& a, const VoxelIndex& b) {
  if (a.z != b.z) return a.z < b.z;
  if (a.y != b.y) return a.y < b.y;
  return a.x < b.x;
}

}  // namespace

void TsdfOptions::validate() const {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw InvalidArgument(std::string("TsdfOptions: ") + what);
  };
  require(voxel_size > 0.0 && std::isfinite(voxel_size), "voxel_size must be > 0");
  require(truncation >= voxel_size, "truncation must be >= voxel_size");
  require(min_range >= 0.0 && max_range > min_range, "need 0 <= min_range < max_range");
  require(max_weight >= 1.0f, "max_weight must be >= 1");
  require(allocation_stride >= 1, "allocation_stride must be >= 1");
}

struct TsdfVolume::Block {
  VoxelIndex index{};
  std::array<TsdfVoxel, kBlockVoxels> voxels{};
};

TsdfVolume::TsdfVolume(TsdfOptions options)
    : options_((options.validate(), options)), inv_voxel_(1.0 / options.voxel_size) {}
TsdfVolume::~TsdfVolume() = default;
TsdfVolume::TsdfVolume(TsdfVolume&&) noexcept = default;
TsdfVolume& TsdfVolume::operator=(TsdfVolume&&) noexcept = default;

TsdfVolume::Block* TsdfVolume::find_block(const VoxelIndex& b) const {
  const auto it = blocks_.find(pack(b));
  return it == blocks_.end() ? nullptr : it->second.get();
}

TsdfVolume::Block& TsdfVolume::get_block(const VoxelIndex& b) {
  auto& slot = blocks_[pack(b)];
  if (!slot) {
    slot = std::make_unique<Block>();
    slot->index = b;
  }
  return *slot;
}

std::size_t TsdfVolume::block_count() const {
  return blocks_.size();
}

std::vector<VoxelIndex> TsdfVolume::blocks() const {
  std::vector<VoxelIndex> out;
  out.reserve(blocks_.size());
  for (const auto& [key, block] : blocks_) out.push_back(block->index);
  std::sort(out.begin(), out.end(), vec_less);
  return out;
}

TsdfVoxel TsdfVolume::voxel(const VoxelIndex& v) const {
  const VoxelIndex b = tsdf_block_of(v);
  const Block* block = find_block(b);
  return block ? block->voxels[local_index(v, b)] : TsdfVoxel{};
}

TsdfUpdate TsdfVolume::integrate(const DepthFrame& frame) {
  frame.camera.validate();
  const int w = frame.width(), h = frame.height();
  if (frame.depth.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h)) {
    throw InvalidArgument("TsdfVolume::integrate: depth image has " +
                          std::to_string(frame.depth.size()) + " pixels, camera model says " +
                          std::to_string(w) + " x " + std::to_string(h));
  }
  TsdfUpdate out;
  const double c = std::cos(frame.yaw), s = std::sin(frame.yaw);
  const double fx = frame.camera.sim_fx(), fy = frame.camera.sim_fy();
  const double cx = frame.camera.sim_cx(), cy = frame.camera.sim_cy();
  const double trunc = options_.truncation, vs = options_.voxel_size;
  const Vec3 o = frame.origin;
  auto in_range = [&](double d) { return d >= options_.min_range && d <= options_.max_range; };

  // 1. Allocate the blocks along [d - trunc, d + trunc] of (a subsample of) the returns. A frame
  // meets a few hundred blocks ~10^4 times: a set of this frame's block keys answers the repeats
  // without a lookup in the block map.
  std::vector<Block*> touched;
  const int stride = options_.allocation_stride;
  frame_blocks_.clear();
  // The walks along the returns are most of this step: row by row on both cores, each row's
  // block keys in walk order (a pixel's repeats dropped); then taken in row order as one walk
  // over the image would, so the blocks are allocated in the same order.
  const int rows = (h + stride - 1) / stride;
  std::vector<std::vector<VoxelIndex>> row_blocks(static_cast<std::size_t>(rows));
  tbb::parallel_for(0, rows, [&](int row) {
    const int v = row * stride;
    std::vector<VoxelIndex>& keys = row_blocks[static_cast<std::size_t>(row)];
    const double yc = (v + 0.5 - cy) / fy;
    for (int u = 0; u < w; u += stride) {
      const double d = frame.depth[static_cast<std::size_t>(v) * w + u];
      if (!in_range(d)) continue;
      const double xc = (u + 0.5 - cx) / fx;
      const Vec3 r{c + xc * s, s - xc * c, -yc};
      const double rn = r.norm();
      const double t0 = d - trunc / rn, t1 = d + trunc / rn, step = 0.5 * vs / rn;
      VoxelIndex last{1 << 30, 0, 0};
      for (double t = t0; t <= t1 + 1e-12; t += step) {
        const VoxelIndex b = tsdf_block_of(index_of(o + r * t));
        if (b == last) continue;
        last = b;
        keys.push_back(b);
      }
    }
  });
  for (const std::vector<VoxelIndex>& keys : row_blocks)
    for (const VoxelIndex& b : keys)
      if (frame_blocks_.insert(pack(b))) touched.push_back(&get_block(b));

  // 2. Project every voxel of those blocks into the image; nearest pixel, distance along the ray.
  const Vec3 fwd{c, s, 0.0}, right{s, -c, 0.0}, down{0.0, 0.0, -1.0};
  const float max_w = options_.max_weight;
  for (Block* block : touched) out.blocks.push_back(block->index);
  // Blocks are independent: update them in parallel.
  std::atomic<std::size_t> updated{0};
  tbb::parallel_for(std::size_t{0}, touched.size(), [&](std::size_t bi) {
    Block* block = touched[bi];
    std::size_t n_updated = 0;
    const VoxelIndex base{block->index.x * kTsdfBlock, block->index.y * kTsdfBlock,
                          block->index.z * kTsdfBlock};
    int li = 0;
    for (int k = 0; k < kTsdfBlock; ++k) {
      for (int j = 0; j < kTsdfBlock; ++j) {
        for (int i = 0; i < kTsdfBlock; ++i, ++li) {
          const Vec3 p = center_of({base.x + i, base.y + j, base.z + k});
          const Vec3 q = p - o;
          const double z = q.dot(fwd);
          if (z <= 1e-6) continue;
          const double uf = fx * q.dot(right) / z + cx, vf = fy * q.dot(down) / z + cy;
          if (!(uf >= 0.0 && vf >= 0.0 && uf < w && vf < h)) continue;
          const int iu = static_cast<int>(uf), iv = static_cast<int>(vf);
          double d = frame.depth[static_cast<std::size_t>(iv) * w + iu];
          if (!in_range(d)) continue;
          // Bilinear between the four nearest pixel centres when they see one smooth surface (the
          // nearest pixel alone makes a sawtooth of slanted surfaces and spoils the gradients).
          const double gu = uf - 0.5, gv = vf - 0.5;
          const int u0 = static_cast<int>(std::floor(gu)), v0 = static_cast<int>(std::floor(gv));
          if (u0 >= 0 && v0 >= 0 && u0 + 1 < w && v0 + 1 < h) {
            const std::size_t i00 = static_cast<std::size_t>(v0) * w + u0;
            const double d00 = frame.depth[i00], d10 = frame.depth[i00 + 1];
            const double d01 = frame.depth[i00 + w], d11 = frame.depth[i00 + w + 1];
            const double lo = std::min({d00, d10, d01, d11}), hi = std::max({d00, d10, d01, d11});
            // Far behind any depth the voxel can take (the nearest pixel is one of the four, a
            // blend lies between lo and hi): sdf = (d - z) |q| / z <= d - z < -trunc, as |q| >= z,
            // so the voxel is skipped before the blend and the norm. The margin covers rounding.
            if (hi - z < -trunc * (1.0 + 1e-9) - 1e-12) continue;
            if (in_range(lo) && in_range(hi) && hi - lo < kSmoothDepthJump) {
              const double fu = gu - u0, fv = gv - v0;
              d = (1 - fv) * ((1 - fu) * d00 + fu * d10) + fv * ((1 - fu) * d01 + fu * d11);
            }
          }
          double sdf = (d - z) * (q.norm() / z);
          if (sdf < -trunc) continue;
          sdf = std::min(sdf, trunc);
          TsdfVoxel& vox = block->voxels[li];
          const float wn = vox.weight + 1.0f;
          vox.distance = static_cast<float>((vox.weight * vox.distance + sdf) / wn);
          vox.weight = std::min(wn, max_w);
          ++n_updated;
        }
      }
    }
    updated += n_updated;
  });
  out.voxels_updated = updated;
  return out;
}

namespace {

// The 8 voxels around p for trilinear interpolation: base corner and fractions.
struct Trilinear {
  VoxelIndex base{};
  double fx = 0, fy = 0, fz = 0;
  std::array<float, 8> d{};  // corner (i, j, k) at index i + 2 j + 4 k
};

}  // namespace

static bool gather(const TsdfVolume& vol, const Vec3& p, Trilinear& t) {
  const double inv = 1.0 / vol.voxel_size();
  const double gx = p.x * inv - 0.5, gy = p.y * inv - 0.5, gz = p.z * inv - 0.5;
  t.base = {static_cast<int>(std::floor(gx)), static_cast<int>(std::floor(gy)),
            static_cast<int>(std::floor(gz))};
  t.fx = gx - t.base.x;
  t.fy = gy - t.base.y;
  t.fz = gz - t.base.z;
  for (int n = 0; n < 8; ++n) {
    const TsdfVoxel v =
        vol.voxel({t.base.x + (n & 1), t.base.y + ((n >> 1) & 1), t.base.z + ((n >> 2) & 1)});
    if (v.weight <= 0.0f) return false;
    t.d[n] = v.distance;
  }
  return true;
}

std::optional<double> TsdfVolume::distance(const Vec3& p) const {
  Trilinear t;
  if (!gather(*this, p, t)) return std::nullopt;
  double acc = 0.0;
  for (int n = 0; n < 8; ++n) {
    const double wx = (n & 1) ? t.fx : 1.0 - t.fx;
    const double wy = ((n >> 1) & 1) ? t.fy : 1.0 - t.fy;
    const double wz = ((n >> 2) & 1) ? t.fz : 1.0 - t.fz;
    acc += wx * wy * wz * t.d[n];
  }
  return acc;
}

std::optional<Vec3> TsdfVolume::gradient(const Vec3& p) const {
  Trilinear t;
  if (!gather(*this, p, t)) return std::nullopt;
  Vec3 g{};
  for (int n = 0; n < 8; ++n) {
    const int i = n & 1, j = (n >> 1) & 1, k = (n >> 2) & 1;
    const double wx = i ? t.fx : 1.0 - t.fx, wy = j ? t.fy : 1.0 - t.fy, wz = k ? t.fz : 1.0 - t.fz;
    const double sx = i ? 1.0 : -1.0, sy = j ? 1.0 : -1.0, sz = k ? 1.0 : -1.0;
    g.x += sx * wy * wz * t.d[n];
    g.y += wx * sy * wz * t.d[n];
    g.z += wx * wy * sz * t.d[n];
  }
  return g * inv_voxel_;
}

float TsdfVolume::max_weight_in(const Vec3& lo, const Vec3& hi) const {
  auto first = [&](double a) { return static_cast<int>(std::ceil(a * inv_voxel_ - 0.5 - 1e-9)); };
  BlockCursor at;
  return max_weight_over({first(lo.x), first(lo.y), first(lo.z)},
                         {first(hi.x) - 1, first(hi.y) - 1, first(hi.z) - 1}, at);
}

float TsdfVolume::max_weight_over(const VoxelIndex& a, const VoxelIndex& b, BlockCursor& at) const {
  float best = 0.0f;
  for (int z = a.z; z <= b.z; ++z) {
    for (int y = a.y; y <= b.y; ++y) {
      for (int x = a.x; x <= b.x; ++x) {
        const VoxelIndex v{x, y, z};
        const VoxelIndex bi = tsdf_block_of(v);
        if (!(bi == at.index)) {
          at.block = find_block(bi);
          at.index = bi;
        }
        if (at.block) best = std::max(best, at.block->voxels[local_index(v, bi)].weight);
      }
    }
  }
  return best;
}

std::vector<float> TsdfVolume::max_weights_of_cells(const VoxelIndex& a, const VoxelIndex& c,
                                                    double cell) const {
  auto first = [&](double x) { return static_cast<int>(std::ceil(x * inv_voxel_ - 0.5 - 1e-9)); };
  // Per axis, the voxel range of each cell, as max_weight_in computes it from lo and lo + cell.
  auto ranges = [&](int from, int to) {
    std::vector<std::pair<int, int>> r;
    for (int v = from; v <= to; ++v) {
      const double lo = v * cell;
      r.emplace_back(first(lo), first(lo + cell) - 1);
    }
    return r;
  };
  const auto rx = ranges(a.x, c.x), ry = ranges(a.y, c.y), rz = ranges(a.z, c.z);
  std::vector<float> out;
  out.reserve(rx.size() * ry.size() * rz.size());
  BlockCursor at;  // neighbouring cells mostly share a block
  for (const auto& [z0, z1] : rz)
    for (const auto& [y0, y1] : ry)
      for (const auto& [x0, x1] : rx)
        out.push_back(max_weight_over({x0, y0, z0}, {x1, y1, z1}, at));
  return out;
}

bool TsdfVolume::genuine_crossing(float a, float b) const {
  if ((a >= 0.0f) == (b >= 0.0f)) return false;
  return std::fabs(a - b) <= kMaxCrossingJumpVoxels * static_cast<float>(options_.voxel_size);
}

Vec3 TsdfVolume::voxel_gradient(const VoxelIndex& v) const {
  const TsdfVoxel c = voxel(v);
  if (c.weight <= 0.0f) return {};
  double g[3];
  const VoxelIndex e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 0; a < 3; ++a) {
    const TsdfVoxel p = voxel(v + e[a]), m = voxel({v.x - e[a].x, v.y - e[a].y, v.z - e[a].z});
    if (p.weight > 0.0f && m.weight > 0.0f)
      g[a] = 0.5 * (p.distance - m.distance);
    else if (p.weight > 0.0f)
      g[a] = p.distance - c.distance;
    else if (m.weight > 0.0f)
      g[a] = c.distance - m.distance;
    else
      g[a] = 0.0;
  }
  return Vec3{g[0], g[1], g[2]} * inv_voxel_;
}

Vec3 TsdfVolume::surface_normal(const Vec3& p, const VoxelIndex& a, const VoxelIndex& b,
                                const Vec3& fallback) const {
  if (const auto g = gradient(p); g && g->norm() > 1e-9) return g->normalized();
  const Vec3 g = voxel_gradient(a) + voxel_gradient(b);
  return g.norm() > 1e-9 ? g.normalized() : fallback;
}

// Calls emit(v, n, axis, a, b) for every genuine zero crossing between voxel v of `block` and its
// +axis neighbour n (both observed with weight >= wmin), in the block's voxel order.
template <class Emit>
void TsdfVolume::for_each_crossing(const Block& block, float wmin, Emit&& emit) const {
  const VoxelIndex& bi = block.index;
  const VoxelIndex base{bi.x * kTsdfBlock, bi.y * kTsdfBlock, bi.z * kTsdfBlock};
  constexpr int kStride[3] = {1, kTsdfBlock, kTsdfBlock * kTsdfBlock};
  for (int li = 0; li < kBlockVoxels; ++li) {
    const TsdfVoxel& a = block.voxels[li];
    if (a.weight < wmin) continue;
    const int local[3] = {li % kTsdfBlock, (li / kTsdfBlock) % kTsdfBlock,
                          li / (kTsdfBlock * kTsdfBlock)};
    const VoxelIndex v{base.x + local[0], base.y + local[1], base.z + local[2]};
    for (int axis = 0; axis < 3; ++axis) {
      const VoxelIndex n{v.x + (axis == 0), v.y + (axis == 1), v.z + (axis == 2)};
      // Inside the block the neighbour is one stride on; only the last layer needs a lookup.
      const TsdfVoxel b =
          local[axis] + 1 < kTsdfBlock ? block.voxels[li + kStride[axis]] : voxel(n);
      if (b.weight < wmin || !genuine_crossing(a.distance, b.distance)) continue;
      emit(v, n, axis, a, b);
    }
  }
}

// Runs per_block(block, out) over every block in sorted order, two threads at a time, and
// concatenates the blocks' outputs in that order (the result does not depend on the threads).
template <class T, class PerBlock>
std::vector<T> TsdfVolume::collect_over_blocks(PerBlock&& per_block) const {
  const std::vector<VoxelIndex> order = blocks();
  std::vector<std::vector<T>> parts(order.size());
  tbb::parallel_for(std::size_t{0}, order.size(),
                    [&](std::size_t k) { per_block(*find_block(order[k]), parts[k]); });
  std::size_t n = 0;
  for (const auto& p : parts) n += p.size();
  std::vector<T> out;
  out.reserve(n);
  for (auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

std::vector<SurfacePoint> TsdfVolume::surface_points(float min_weight) const {
  const float wmin = std::max(min_weight, 1e-6f);
  return collect_over_blocks<SurfacePoint>([&](const Block& block, std::vector<SurfacePoint>& out) {
    for_each_crossing(block, wmin,
                      [&](const VoxelIndex& v, const VoxelIndex& n, int axis, const TsdfVoxel& a,
                          const TsdfVoxel& b) {
                        const double f = a.distance / (a.distance - b.distance);
                        const Vec3 pa = center_of(v), pb = center_of(n);
                        SurfacePoint sp;
                        sp.position = pa + (pb - pa) * f;
                        sp.weight = std::min(a.weight, b.weight);
                        Vec3 dir{double(axis == 0), double(axis == 1), double(axis == 2)};
                        if (a.distance >= 0.0f)
                          dir = dir * -1.0;  // towards the positive (free) neighbour
                        sp.normal = surface_normal(sp.position, v, n, dir);
                        out.push_back(sp);
                      });
  });
}

std::vector<Vec3> TsdfVolume::surface_positions(float min_weight) const {
  const float wmin = std::max(min_weight, 1e-6f);
  return collect_over_blocks<Vec3>([&](const Block& block, std::vector<Vec3>& out) {
    for_each_crossing(
        block, wmin,
        [&](const VoxelIndex& v, const VoxelIndex& n, int, const TsdfVoxel& a, const TsdfVoxel& b) {
          const double f = a.distance / (a.distance - b.distance);
          const Vec3 pa = center_of(v), pb = center_of(n);
          out.push_back(pa + (pb - pa) * f);
        });
  });
}

SurfaceMesh TsdfVolume::mesh(float min_weight) const {
  SurfaceMesh out;
  const float wmin = std::max(min_weight, 1e-6f);
  static constexpr int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                        {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  static constexpr int kEdge[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                       {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  std::unordered_map<std::uint64_t, std::uint32_t> edge_vertex;
  auto edge_key = [](const VoxelIndex& lo, int axis) {
    constexpr std::int64_t kOff = 1 << 19;
    return (static_cast<std::uint64_t>(lo.x + kOff) << 42) |
           (static_cast<std::uint64_t>(lo.y + kOff) << 22) |
           (static_cast<std::uint64_t>(lo.z + kOff) << 2) | static_cast<std::uint64_t>(axis);
  };
  for (const VoxelIndex& bi : blocks()) {
    const Block& block = *find_block(bi);
    const VoxelIndex base{bi.x * kTsdfBlock, bi.y * kTsdfBlock, bi.z * kTsdfBlock};
    for (int li = 0; li < kBlockVoxels; ++li) {
      if (block.voxels[li].weight < wmin) continue;
      const VoxelIndex v{base.x + li % kTsdfBlock, base.y + (li / kTsdfBlock) % kTsdfBlock,
                         base.z + li / (kTsdfBlock * kTsdfBlock)};
      float d[8];
      bool ok = true;
      int cube = 0;
      for (int n = 0; n < 8 && ok; ++n) {
        const TsdfVoxel c = voxel({v.x + kCorner[n][0], v.y + kCorner[n][1], v.z + kCorner[n][2]});
        ok = c.weight >= wmin;
        d[n] = c.distance;
        if (d[n] < 0.0f) cube |= 1 << n;
      }
      if (!ok || octomap::edgeTable[cube] == 0) continue;
      std::uint32_t ev[12];
      for (int e = 0; e < 12 && ok; ++e) {
        if (!(octomap::edgeTable[cube] & (1 << e))) continue;
        const int a = kEdge[e][0], b = kEdge[e][1];
        if (!genuine_crossing(d[a], d[b])) {
          ok = false;
          break;
        }
        const VoxelIndex va{v.x + kCorner[a][0], v.y + kCorner[a][1], v.z + kCorner[a][2]};
        const VoxelIndex vb{v.x + kCorner[b][0], v.y + kCorner[b][1], v.z + kCorner[b][2]};
        const int axis = va.x != vb.x ? 0 : va.y != vb.y ? 1 : 2;
        const VoxelIndex lo{std::min(va.x, vb.x), std::min(va.y, vb.y), std::min(va.z, vb.z)};
        const auto [it, inserted] = edge_vertex.try_emplace(edge_key(lo, axis), 0u);
        if (inserted) {
          const double f = d[a] / (d[a] - d[b]);
          const Vec3 pa = center_of(va), pb = center_of(vb);
          const Vec3 p = pa + (pb - pa) * f;
          const Vec3 n = (pb - pa) * (d[a] > 0.0f ? -1.0 : 1.0);  // towards the positive (free) end
          it->second = static_cast<std::uint32_t>(out.vertices.size());
          out.vertices.push_back(p);
          out.normals.push_back(surface_normal(p, va, vb, n.normalized()));
        }
        ev[e] = it->second;
      }
      if (!ok) continue;
      for (int t = 0; octomap::triTable[cube][t] != -1; t += 3) {
        std::array<std::uint32_t, 3> tri{ev[octomap::triTable[cube][t]],
                                         ev[octomap::triTable[cube][t + 1]],
                                         ev[octomap::triTable[cube][t + 2]]};
        const Vec3 &p0 = out.vertices[tri[0]], &p1 = out.vertices[tri[1]],
                   &p2 = out.vertices[tri[2]];
        const Vec3 nrm = out.normals[tri[0]] + out.normals[tri[1]] + out.normals[tri[2]];
        if ((p1 - p0).cross(p2 - p0).dot(nrm) < 0.0)
          std::swap(tri[1], tri[2]);  // face the free side
        out.triangles.push_back(tri);
      }
    }
  }
  return out;
}

}  // namespace omtscan
