#include "scanner/mapping/validness_map.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "scanner/mapping/traversability.hpp"

namespace omtscan {

namespace {

constexpr auto kFreeState = static_cast<std::uint8_t>(VoxelState::kFree);
constexpr auto kOccState = static_cast<std::uint8_t>(VoxelState::kOccupied);

}  // namespace

double validness_psi(double d, const MapOptions& o) {
  if (d <= 0.0 || d >= o.d_inf) return 0.0;
  if (d < o.d_min) return d / o.d_min;
  if (d <= o.d_max) return 1.0;
  return (o.d_inf - d) / (o.d_inf - o.d_max);
}

double validness_phi(double alpha, double sigma) {
  return std::exp(-(alpha * alpha) / (sigma * sigma));
}

ValidnessMap::ValidnessMap(MapOptions options) : options_((options.validate(), options)) {
  for (int b = 0; b < bins(); ++b) {
    const double yaw = b * kTwoPi / bins();
    dx_.push_back(std::cos(yaw));
    dy_.push_back(std::sin(yaw));
  }
}

double ValidnessMap::bin_yaw(int bin) const {
  return wrap_angle(bin * kTwoPi / bins());
}

int ValidnessMap::bin_of(double yaw) const {
  const long b = std::lround(yaw / (kTwoPi / bins()));
  return static_cast<int>(((b % bins()) + bins()) % bins());
}

Grid2D<float> ValidnessMap::slice(int bin) const {
  Grid2D<float> out(geom_, 0.0f);
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (free_[i]) out[i] = value_[i * bins() + bin];
  }
  return out;
}

void ValidnessMap::relayout(const GridGeometry& g) {
  const int nx0 = static_cast<int>(std::lround(g.origin.x / g.resolution));
  const int ny0 = static_cast<int>(std::lround(g.origin.y / g.resolution));
  if (g == geom_ && nx0 == x0_ && ny0 == y0_ && free_.size() == g.size()) return;
  const std::size_t n = g.size(), nb = static_cast<std::size_t>(bins());
  std::vector<std::uint8_t> free(n, 0), has(n, 0);
  std::vector<float> value(n * nb, 0.0f), hit(n * nb, 0.0f);
  std::vector<std::array<float, 3>> normal(n, {0.0f, 0.0f, 0.0f});
  for (int j = 0; j < g.height; ++j) {
    for (int i = 0; i < g.width; ++i) {
      const Cell old{i + nx0 - x0_, j + ny0 - y0_};
      if (!geom_.in_bounds(old) || free_.size() != geom_.size()) continue;
      const std::size_t a = geom_.index(old), b = g.index(Cell{i, j});
      free[b] = free_[a];
      has[b] = has_normal_[a];
      normal[b] = normal_[a];
      std::copy_n(value_.begin() + static_cast<std::ptrdiff_t>(a * nb), nb,
                  value.begin() + static_cast<std::ptrdiff_t>(b * nb));
      std::copy_n(hit_.begin() + static_cast<std::ptrdiff_t>(a * nb), nb,
                  hit.begin() + static_cast<std::ptrdiff_t>(b * nb));
    }
  }
  geom_ = g;
  x0_ = nx0;
  y0_ = ny0;
  free_ = std::move(free);
  has_normal_ = std::move(has);
  normal_ = std::move(normal);
  value_ = std::move(value);
  hit_ = std::move(hit);
  dirty_.assign(n * nb, 0);
  dirty_cells_.clear();
}

// Normal of the layer voxel of column (i, j) if it is occupied: TSDF gradient at the voxel centre,
// refined once at the nearest zero of the trilinear interpolant inside the voxel; else the sum of
// directions to free 26-neighbours. Reads only the TSDF voxels and occupancy voxels within one
// occupancy voxel of it (the incremental update relies on that reach).
void ValidnessMap::compute_normal(const ScanState& state, int i, int j) {
  const std::size_t c = geom_.index(Cell{i, j});
  has_normal_[c] = 0;
  normal_[c] = {0.0f, 0.0f, 0.0f};
  const VoxelIndex v{x0_ + i, y0_ + j, layer_};
  const OccupancyMap& occ = state.occupancy();
  if (occ.state(v) != VoxelState::kOccupied) return;
  const double res = state.resolution();
  const Vec3 centre = occ.center_of(v);
  Vec3 n{};
  if (auto g = state.tsdf().gradient(centre); g && g->norm() > 1e-6) {
    n = *g;
    if (auto d = state.tsdf().distance(centre)) {
      Vec3 p = centre - *g * (*d / g->squared_norm());
      const Vec3 lo{v.x * res, v.y * res, v.z * res};
      p = {std::clamp(p.x, lo.x, lo.x + res), std::clamp(p.y, lo.y, lo.y + res),
           std::clamp(p.z, lo.z, lo.z + res)};
      if (auto g2 = state.tsdf().gradient(p); g2 && g2->norm() > 1e-6) n = *g2;
    }
  } else {
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx | dy | dz) == 0) continue;
          if (occ.state(v + VoxelIndex{dx, dy, dz}) == VoxelState::kFree)
            n += Vec3{double(dx), double(dy), double(dz)};
        }
  }
  if (n.norm() < 1e-9) return;
  n = n.normalized();
  has_normal_[c] = 1;
  normal_[c] = {static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z)};
}

void ValidnessMap::trace(const ScanState& state, std::size_t cell, int bin) {
  const std::size_t s = cell * static_cast<std::size_t>(bins()) + bin;
  const DenseVoxels<std::uint8_t>& st = state.occupancy().states();
  const bool layer_inside = layer_ >= st.box().lo.z && layer_ < st.box().hi.z;
  const std::uint8_t* layer =
      layer_inside ? &st[st.index({st.box().lo.x, st.box().lo.y, layer_})] : nullptr;
  const int w = geom_.width, h = geom_.height;
  const double res = geom_.resolution;
  const double dx = dx_[bin], dy = dy_[bin];
  int ix = static_cast<int>(cell % static_cast<std::size_t>(w)),
      iy = static_cast<int>(cell / static_cast<std::size_t>(w));
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double adx = std::fabs(dx), ady = std::fabs(dy);
  double tmx = adx > 1e-12 ? 0.5 / adx : kInf, tmy = ady > 1e-12 ? 0.5 / ady : kInf;
  const double tdx = adx > 1e-12 ? 1.0 / adx : kInf, tdy = ady > 1e-12 ? 1.0 / ady : kInf;
  const double max_t = options_.d_inf / res;
  float value = 1.0f, hit = static_cast<float>(options_.d_inf);
  while (true) {
    double t;
    int axis;
    if (tmx < tmy) {
      ix += sx;
      t = tmx;
      tmx += tdx;
      axis = 0;
    } else {
      iy += sy;
      t = tmy;
      tmy += tdy;
      axis = 1;
    }
    if (t > max_t) break;                                    // nothing within d_inf
    if (ix < 0 || iy < 0 || ix >= w || iy >= h || !layer) {  // outside everything observed: unknown
      hit = static_cast<float>(t * res);
      break;
    }
    const std::size_t c = static_cast<std::size_t>(iy) * w + ix;
    const std::uint8_t v = layer[c];
    if (v == kFreeState) continue;
    hit = static_cast<float>(t * res);
    if (v == kOccState) {
      double nx, ny, nz;
      if (has_normal_[c]) {
        nx = normal_[c][0], ny = normal_[c][1], nz = normal_[c][2];
      } else {  // the face the ray entered by
        nx = axis == 0 ? -sx : 0.0, ny = axis == 1 ? -sy : 0.0, nz = 0.0;
      }
      (void)nz;  // the ray is horizontal
      const double cos_a = std::clamp(-(dx * nx + dy * ny), -1.0, 1.0);
      value = static_cast<float>(validness_phi(std::acos(cos_a), options_.validness_sigma) *
                                 validness_psi(t * res, options_));
    }
    break;
  }
  value_[s] = value;
  hit_[s] = hit;
}

void ValidnessMap::trace_cells(const ScanState& state, const std::vector<std::size_t>& cells,
                               bool all_bins) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells.size(), 64),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t k = r.begin(); k != r.end(); ++k) {
                        const std::size_t c = cells[k];
                        for (int b = 0; b < bins(); ++b) {
                          const std::size_t s = c * static_cast<std::size_t>(bins()) + b;
                          if (all_bins || dirty_[s]) trace(state, c, b);
                        }
                      }
                    });
}

ValidnessStats ValidnessMap::rebuild(const ScanState& state) {
  ValidnessStats stats;
  stats.full = true;
  const VoxelBox& box = state.occupancy().states().box();
  relayout(state.floor_geometry());
  (void)box;
  layer_ = floor_layers(state.resolution(), options_).scanner;
  const Grid2D<std::uint8_t> floor = project_floor(state, options_);
  std::vector<std::size_t> cells;
  for (int j = 0; j < geom_.height; ++j) {
    for (int i = 0; i < geom_.width; ++i) {
      compute_normal(state, i, j);
      const std::size_t c = geom_.index(Cell{i, j});
      stats.normals_computed += has_normal_[c];
      free_[c] = floor[c] == static_cast<std::uint8_t>(FloorState::kFree);
      if (free_[c]) {
        cells.push_back(c);
      } else {
        std::fill_n(value_.begin() + static_cast<std::ptrdiff_t>(c * bins()), bins(), 0.0f);
        std::fill_n(hit_.begin() + static_cast<std::ptrdiff_t>(c * bins()), bins(), 0.0f);
      }
    }
  }
  trace_cells(state, cells, true);
  stats.cells = cells.size();
  stats.rays_traced = cells.size() * static_cast<std::size_t>(bins());
  return stats;
}

// Marks every cell whose ray along `b` reaches layer voxel (vi, vj) before or where it stopped.
// The candidate cells lie in a strip behind the voxel; walk it column by column along the bin's
// dominant axis, then confirm with an exact slab test (with a small tolerance: marking too much
// only costs a ray). Writes only the slots of bin b.
//
// The walk stops at the first column (behind the voxel) where every cell the strip overlaps is
// not free in the layer now (or off the grid): a ray from farther back crosses that column inside
// the strip, so its walk stopped there, unless the cell it stopped at changed in this update (it
// was free before), and then that changed voxel's own walk marks the ray.
void ValidnessMap::mark_through(int vi, int vj, int b, const std::uint8_t* layer) {
  const int w = geom_.width, h = geom_.height;
  const double max_t = options_.d_inf / geom_.resolution;
  const double res = geom_.resolution;
  constexpr double kEps = 1e-7;
  {
    const double dx = dx_[b], dy = dy_[b];
    const bool xmain = std::fabs(dx) >= std::fabs(dy);
    const double dm = xmain ? dx : dy, dn = xmain ? dy : dx;
    const int vm = xmain ? vi : vj, vn = xmain ? vj : vi;
    const int sm = dm > 0 ? 1 : -1;
    const double slope = dn / dm;
    const int steps = static_cast<int>(std::ceil(max_t * std::fabs(dm))) + 1;
    for (int k = 0; k <= steps; ++k) {
      const int cm = vm - sm * k;
      const double pm = cm + 0.5;
      const double a0 = sm > 0 ? std::max<double>(vm, pm) : vm;
      const double a1 = sm > 0 ? vm + 1.0 : std::min<double>(vm + 1.0, pm);
      const double e0 = (a0 - pm) * slope, e1 = (a1 - pm) * slope;
      const double lo = vn - std::max(e0, e1) - 1e-6, hi = vn + 1.0 - std::min(e0, e1) + 1e-6;
      for (int cn = static_cast<int>(std::ceil(lo - 0.5)); cn + 0.5 <= hi; ++cn) {
        const int ci = xmain ? cm : cn, cj = xmain ? cn : cm;
        if (ci < 0 || cj < 0 || ci >= w || cj >= h || (ci == vi && cj == vj)) continue;
        const std::size_t c = static_cast<std::size_t>(cj) * w + ci;
        if (!free_[c]) continue;
        const std::size_t s = c * static_cast<std::size_t>(bins()) + b;
        if (dirty_[s]) continue;
        // Slab test of the ray from the cell centre against the voxel square.
        const double px = ci + 0.5, py = cj + 0.5;
        double t_in = -std::numeric_limits<double>::infinity(),
               t_out = std::numeric_limits<double>::infinity();
        auto slab = [&](double p, double d, int lo_edge) {
          if (std::fabs(d) < 1e-12) {
            if (p < lo_edge - kEps || p > lo_edge + 1 + kEps) t_out = -1.0;
            return;
          }
          double ta = (lo_edge - p) / d, tb = (lo_edge + 1 - p) / d;
          if (ta > tb) std::swap(ta, tb);
          t_in = std::max(t_in, ta);
          t_out = std::min(t_out, tb);
        };
        slab(px, dx, vi);
        slab(py, dy, vj);
        if (t_out < 0.0 || t_in > t_out + 1e-6) continue;
        if (t_in * res > hit_[s] + 1e-4) continue;
        dirty_[s] = 1;
      }
      if (k == 0 || !layer) continue;
      // The strip's cells in this column: lines through the voxel square, main coordinate in
      // [cm, cm + 1] (a little wider: a wider cut only stops the walk later).
      const double da = slope * (cm - vm - 1.0), db = slope * (cm + 1.0 - vm);
      const double nlo = vn + std::min(da, db) - 1e-6, nhi = vn + 1.0 + std::max(da, db) + 1e-6;
      bool wall = true;
      for (int cn = static_cast<int>(std::floor(nlo)); wall && cn < nhi; ++cn) {
        const int ci = xmain ? cm : cn, cj = xmain ? cn : cm;
        if (ci < 0 || cj < 0 || ci >= w || cj >= h) continue;  // off the grid stops a ray too
        wall = layer[static_cast<std::size_t>(cj) * w + ci] != kFreeState;
      }
      if (wall) break;
    }
  }
}

ValidnessStats ValidnessMap::update(const ScanState& state, const MapChange& change) {
  ValidnessStats stats;
  relayout(state.floor_geometry());
  const int layer = floor_layers(state.resolution(), options_).scanner;
  if (layer != layer_ && !free_.empty()) return rebuild(state);
  layer_ = layer;
  const Grid2D<std::uint8_t> floor = project_floor(state, options_);
  const int w = geom_.width, h = geom_.height;
  const double res = state.resolution(), inv = 1.0 / res;

  // 1. Layer voxels whose normal may have changed: near updated TSDF blocks or occupancy changes.
  std::vector<std::uint8_t> check(geom_.size(), 0), changed(geom_.size(), 0);
  auto flag_columns = [&](int xa, int xb, int ya, int yb, std::vector<std::uint8_t>& flags) {
    for (int y = std::max(ya - y0_, 0); y <= std::min(yb - y0_, h - 1); ++y)
      for (int x = std::max(xa - x0_, 0); x <= std::min(xb - x0_, w - 1); ++x)
        flags[static_cast<std::size_t>(y) * w + x] = 1;
  };
  const double ts = state.tsdf().voxel_size();
  const double layer_lo = layer_ * res, layer_hi = (layer_ + 1) * res;
  for (const VoxelIndex& b : change.tsdf_blocks) {
    const Vec3 lo{b.x * kTsdfBlock * ts, b.y * kTsdfBlock * ts, b.z * kTsdfBlock * ts};
    const double span = kTsdfBlock * ts;
    if (lo.z + span < layer_lo - 2 * ts || lo.z > layer_hi + 2 * ts) continue;
    flag_columns(voxel_coord(lo.x, inv) - 1, voxel_coord(lo.x + span, inv) + 1,
                 voxel_coord(lo.y, inv) - 1, voxel_coord(lo.y + span, inv) + 1, check);
  }
  for (const VoxelIndex& v : change.occupancy) {
    if (std::abs(v.z - layer_) > 1) continue;
    flag_columns(v.x - 1, v.x + 1, v.y - 1, v.y + 1, check);
    if (v.z == layer_) flag_columns(v.x, v.x, v.y, v.y, changed);
  }
  // Rows on both cores: a column's normal reads the maps and writes only its own slots.
  std::vector<std::size_t> row_normals(static_cast<std::size_t>(h), 0);
  tbb::parallel_for(0, h, [&](int j) {
    for (int i = 0; i < w; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * w + i;
      if (!check[c]) continue;
      const std::uint8_t had = has_normal_[c];
      const std::array<float, 3> before = normal_[c];
      compute_normal(state, i, j);
      ++row_normals[static_cast<std::size_t>(j)];
      if (had != has_normal_[c] || before != normal_[c]) changed[c] = 1;
    }
  });
  for (std::size_t n : row_normals) stats.normals_computed += n;

  // 2. Rays through changed voxels, on cells free before and after.
  std::vector<std::uint8_t> free_now(geom_.size(), 0);
  for (std::size_t c = 0; c < free_now.size(); ++c)
    free_now[c] = floor[c] == static_cast<std::uint8_t>(FloorState::kFree);
  std::vector<std::pair<int, int>> changed_voxels;
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      if (changed[static_cast<std::size_t>(j) * w + i]) changed_voxels.emplace_back(i, j);
    }
  }
  stats.changed_voxels = changed_voxels.size();
  // Bins are independent (each writes only its own slots): mark them on both cores.
  const DenseVoxels<std::uint8_t>& st = state.occupancy().states();
  const std::uint8_t* layer_states = layer_ >= st.box().lo.z && layer_ < st.box().hi.z
                                         ? &st[st.index({st.box().lo.x, st.box().lo.y, layer_})]
                                         : nullptr;
  tbb::parallel_for(0, bins(), [&](int b) {
    for (const auto& [i, j] : changed_voxels) mark_through(i, j, b, layer_states);
  });
  dirty_cells_.clear();
  if (!changed_voxels.empty()) {
    const std::size_t nb = static_cast<std::size_t>(bins());
    for (std::size_t c = 0; c < free_.size(); ++c) {
      if (!free_[c]) continue;
      const auto first = dirty_.begin() + static_cast<std::ptrdiff_t>(c * nb);
      if (std::find(first, first + static_cast<std::ptrdiff_t>(nb), std::uint8_t{1}) !=
          first + static_cast<std::ptrdiff_t>(nb))
        dirty_cells_.push_back(c);
    }
  }
  std::vector<std::size_t> partial, fresh;
  for (std::size_t c : dirty_cells_) {
    if (free_now[c]) partial.push_back(c);
  }
  for (std::size_t c = 0; c < free_now.size(); ++c) {
    if (free_now[c] && !free_[c]) fresh.push_back(c);
    if (!free_now[c] && free_[c]) {
      std::fill_n(value_.begin() + static_cast<std::ptrdiff_t>(c * bins()), bins(), 0.0f);
      std::fill_n(hit_.begin() + static_cast<std::ptrdiff_t>(c * bins()), bins(), 0.0f);
    }
  }
  free_ = std::move(free_now);

  // 3. Trace.
  trace_cells(state, partial, false);
  trace_cells(state, fresh, true);
  for (std::size_t c : partial) {
    for (int b = 0; b < bins(); ++b) {
      const std::size_t s = c * static_cast<std::size_t>(bins()) + b;
      stats.rays_traced += dirty_[s];
      dirty_[s] = 0;
    }
  }
  for (std::size_t c : dirty_cells_) {
    std::fill_n(dirty_.begin() + static_cast<std::ptrdiff_t>(c * bins()), bins(), std::uint8_t{0});
  }
  dirty_cells_.clear();
  stats.rays_traced += fresh.size() * static_cast<std::size_t>(bins());
  stats.cells = static_cast<std::size_t>(std::count(free_.begin(), free_.end(), std::uint8_t{1}));
  return stats;
}

}  // namespace omtscan
