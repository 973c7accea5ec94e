#include "formulations/grid/distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace omtscan {

namespace {

// 1D squared distance transform of f (Felzenszwalb & Huttenlocher 2012), in cell units.
void dt1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
          std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    if (!std::isfinite(f[q])) continue;
    if (!std::isfinite(f[v[k]])) {  // first finite entry replaces an infinite parabola
      v[k] = q;
      continue;
    }
    double s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0 * q - 2.0 * v[k]);
    while (k > 0 && s <= z[k]) {
      --k;
      s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0 * q - 2.0 * v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = std::isfinite(f[v[k]]) ? dq * dq + f[v[k]] : kInf;
  }
}

}  // namespace

Grid2D<double> euclidean_distance_transform(const Grid2D<std::uint8_t>& occupied,
                                            double empty_value) {
  const GridGeometry& geo = occupied.geometry();
  const int w = geo.width, h = geo.height;
  Grid2D<double> out(geo, 0.0);
  if (w == 0 || h == 0) return out;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  bool any = false;
  for (std::size_t i = 0; i < occupied.size(); ++i) {
    out[i] = occupied[i] ? 0.0 : kInf;
    any = any || occupied[i];
  }
  if (!any) {
    out.fill(empty_value);
    return out;
  }
  const int n = std::max(w, h);
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  for (int x = 0; x < w; ++x) {  // columns
    f.resize(h);
    d.resize(h);
    for (int y = 0; y < h; ++y) f[y] = out[Cell{x, y}];
    dt1d(f, d, v, z);
    for (int y = 0; y < h; ++y) out[Cell{x, y}] = d[y];
  }
  for (int y = 0; y < h; ++y) {  // rows
    f.resize(w);
    d.resize(w);
    for (int x = 0; x < w; ++x) f[x] = out[Cell{x, y}];
    dt1d(f, d, v, z);
    for (int x = 0; x < w; ++x) out[Cell{x, y}] = std::sqrt(d[x]) * geo.resolution;
  }
  return out;
}

FieldSample DistanceField::sample(Point2 p) const {
  FieldSample s;
  const GridGeometry& geo = values_.geometry();
  if (geo.width == 0 || geo.height == 0) return s;
  // Continuous coordinates with cell centres at integers.
  const Point2 g = geo.world_to_grid(p) - Point2{0.5, 0.5};
  const double gx = std::clamp(g.x, 0.0, static_cast<double>(geo.width - 1));
  const double gy = std::clamp(g.y, 0.0, static_cast<double>(geo.height - 1));
  const bool clamped_x = gx != g.x, clamped_y = gy != g.y;
  const int x0 = std::min(static_cast<int>(std::floor(gx)), std::max(geo.width - 2, 0));
  const int y0 = std::min(static_cast<int>(std::floor(gy)), std::max(geo.height - 2, 0));
  const int x1 = std::min(x0 + 1, geo.width - 1), y1 = std::min(y0 + 1, geo.height - 1);
  const double tx = gx - x0, ty = gy - y0;
  const double v00 = values_[Cell{x0, y0}], v10 = values_[Cell{x1, y0}];
  const double v01 = values_[Cell{x0, y1}], v11 = values_[Cell{x1, y1}];
  s.value = (1 - tx) * (1 - ty) * v00 + tx * (1 - ty) * v10 + (1 - tx) * ty * v01 + tx * ty * v11;
  const double inv = 1.0 / geo.resolution;
  s.gradient.x = clamped_x || x1 == x0 ? 0.0 : ((1 - ty) * (v10 - v00) + ty * (v11 - v01)) * inv;
  s.gradient.y = clamped_y || y1 == y0 ? 0.0 : ((1 - tx) * (v01 - v00) + tx * (v11 - v10)) * inv;
  s.d2_dxdy =
      clamped_x || clamped_y || x1 == x0 || y1 == y0 ? 0.0 : (v11 - v10 - v01 + v00) * inv * inv;
  return s;
}

}  // namespace omtscan
