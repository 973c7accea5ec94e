#include "robots/sim/ground_truth.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/log.hpp"
#include "formulations/grid/distance_field.hpp"
#include "formulations/grid/geodesic.hpp"

namespace omtscan::sim {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw InvalidArgument(what);
}

Vec3 face_normal(const TriangleMesh& m, std::size_t t) {
  const auto& tri = m.triangles[t];
  const Vec3 a = m.vertices[tri[0]], b = m.vertices[tri[1]], c = m.vertices[tri[2]];
  return (b - a).cross(c - a).normalized();
}

void check_mesh(const TriangleMesh& m) {
  const auto nv = m.vertices.size();
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    for (auto i : m.triangles[t]) {
      require(i < nv, "mesh.triangles[" + std::to_string(t) + "] refers to a missing vertex");
    }
  }
  require(m.labels.empty() || m.labels.size() == m.triangles.size(),
          "mesh.labels must have one entry per triangle");
}

}  // namespace

// ---- surface samples -----------------------------------------------------------------------

void SurfaceSampleOptions::validate() const {
  require(density > 0.0 && std::isfinite(density), "SurfaceSampleOptions.density must be > 0");
  require(horizontal_degrees >= 0.0 && horizontal_degrees < 90.0,
          "SurfaceSampleOptions.horizontal_degrees must be in [0, 90)");
  require(floor_band >= 0.0, "SurfaceSampleOptions.floor_band must be >= 0");
  require(std::isfinite(ceiling_min_height), "SurfaceSampleOptions.ceiling_min_height must be finite");
}

double triangle_area(const TriangleMesh& m, std::size_t t) {
  const auto& tri = m.triangles[t];
  const Vec3 a = m.vertices[tri[0]], b = m.vertices[tri[1]], c = m.vertices[tri[2]];
  return 0.5 * (b - a).cross(c - a).norm();
}

std::vector<bool> floor_ceiling_faces(const Scene& scene, const SurfaceSampleOptions& o) {
  o.validate();
  const TriangleMesh& m = scene.mesh;
  check_mesh(m);
  const double cos_h = std::cos(o.horizontal_degrees * kPi / 180.0);
  std::vector<bool> out(m.triangles.size(), false);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const SurfaceLabel label = m.labels.empty() ? SurfaceLabel::kUnknown : m.labels[t];
    const bool by_label = label == SurfaceLabel::kFloor || label == SurfaceLabel::kCeiling;
    auto by_orientation = [&] {
      const Vec3 n = face_normal(m, t);
      if (std::abs(n.z) < cos_h) return false;
      const auto& tri = m.triangles[t];
      const double z = (m.vertices[tri[0]].z + m.vertices[tri[1]].z + m.vertices[tri[2]].z) / 3.0;
      return std::abs(z - scene.floor_z) <= o.floor_band ||
             z >= scene.floor_z + o.ceiling_min_height;
    };
    switch (o.floor_ceiling) {
      case FloorCeilingRule::kKeep: break;
      case FloorCeilingRule::kByLabel: out[t] = by_label; break;
      case FloorCeilingRule::kByOrientation: out[t] = by_orientation(); break;
      case FloorCeilingRule::kAuto:
        out[t] = by_label || (label == SurfaceLabel::kUnknown && by_orientation());
        break;
    }
  }
  return out;
}

SurfaceSamples sample_surface(const Scene& scene, const SurfaceSampleOptions& o, Rng& rng) {
  const TriangleMesh& m = scene.mesh;
  const std::vector<bool> excluded = floor_ceiling_faces(scene, o);
  std::vector<double> cumulative(m.triangles.size(), 0.0);
  double total = 0.0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    if (!excluded[t]) total += triangle_area(m, t);
    cumulative[t] = total;
  }
  SurfaceSamples out;
  out.total_area = total;
  if (!(total > 0.0)) return out;
  const auto count = static_cast<std::size_t>(std::max(1.0, std::ceil(total * o.density)));
  const double step = total / static_cast<double>(count);
  const double offset = rng.uniform(0.0, 1.0);
  out.samples.reserve(count);
  std::size_t t = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double target = (static_cast<double>(k) + offset) * step;
    while (t + 1 < cumulative.size() && (cumulative[t] <= target || excluded[t])) ++t;
    while (excluded[t] && t > 0) --t;  // rounding past the last kept face
    const auto& tri = m.triangles[t];
    const Vec3 a = m.vertices[tri[0]], b = m.vertices[tri[1]], c = m.vertices[tri[2]];
    // Uniform point in the triangle (square-root parametrisation).
    const double r1 = std::sqrt(rng.uniform()), r2 = rng.uniform();
    const Vec3 p = a * (1.0 - r1) + b * (r1 * (1.0 - r2)) + c * (r1 * r2);
    out.samples.push_back({p, face_normal(m, t), step, static_cast<std::uint32_t>(t)});
  }
  return out;
}

std::vector<double> surface_distances(const RayCaster& caster, std::span<const Vec3> points,
                                      double max_distance) {
  std::vector<double> out(points.size(), max_distance);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 256), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      if (auto hit = caster.nearest(points[i], max_distance)) out[i] = std::min(hit->distance, max_distance);
    }
  });
  return out;
}

// ---- ground-truth 2D map -------------------------------------------------------------------

void GroundTruthMapOptions::validate() const {
  require(resolution > 0.0 && std::isfinite(resolution), "GroundTruthMapOptions.resolution must be > 0");
  require(band_hi > band_lo, "GroundTruthMapOptions.band_hi must be > band_lo");
  require(floor_tolerance >= 0.0, "GroundTruthMapOptions.floor_tolerance must be >= 0");
  require(margin_cells >= 0, "GroundTruthMapOptions.margin_cells must be >= 0");
}

namespace {

struct Poly2 {
  std::array<Point2, 6> v{};
  int n = 0;
};

// Sutherland-Hodgman against one horizontal plane, keeping z >= h (above) or z <= h.
int clip(const std::array<Vec3, 6>& in, int n, double h, bool above, std::array<Vec3, 6>& out) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const Vec3& a = in[i];
    const Vec3& b = in[(i + 1) % n];
    const double da = above ? a.z - h : h - a.z, db = above ? b.z - h : h - b.z;
    if (da >= 0.0) out[m++] = a;
    if ((da >= 0.0) != (db >= 0.0)) out[m++] = a + (b - a) * (da / (da - db));
  }
  return m;
}

// Separating-axis test of a convex (possibly degenerate) polygon against a closed square.
bool overlaps(const Poly2& p, double x0, double y0, double x1, double y1) {
  constexpr double kEps = 1e-9;
  for (int i = 0; i < p.n; ++i) {
    const Point2 e = p.v[(i + 1) % p.n] - p.v[i];
    const Point2 axis{-e.y, e.x};
    if (axis.squared_norm() < 1e-24) continue;
    double plo = std::numeric_limits<double>::infinity(), phi = -plo;
    for (int k = 0; k < p.n; ++k) {
      const double d = axis.dot(p.v[k]);
      plo = std::min(plo, d);
      phi = std::max(phi, d);
    }
    const std::array<Point2, 4> box{{{x0, y0}, {x1, y0}, {x0, y1}, {x1, y1}}};
    double blo = std::numeric_limits<double>::infinity(), bhi = -blo;
    for (const Point2& c : box) {
      const double d = axis.dot(c);
      blo = std::min(blo, d);
      bhi = std::max(bhi, d);
    }
    const double tol = kEps * std::sqrt(axis.squared_norm());
    if (phi < blo - tol || bhi < plo - tol) return false;
  }
  return true;
}

}  // namespace

GroundTruthMap ground_truth_map(const Scene& scene, const RayCaster& caster,
                                const GroundTruthMapOptions& o) {
  o.validate();
  const TriangleMesh& m = caster.mesh();
  const double res = o.resolution;
  if (m.vertices.empty()) {
    throw InvalidArgument("ground_truth_map: the scene '" + scene.name + "' has no geometry");
  }
  double xlo = m.vertices[0].x, xhi = xlo, ylo = m.vertices[0].y, yhi = ylo;
  for (const Vec3& v : m.vertices) {
    xlo = std::min(xlo, v.x), xhi = std::max(xhi, v.x);
    ylo = std::min(ylo, v.y), yhi = std::max(yhi, v.y);
  }
  GridGeometry g;
  g.resolution = res;
  g.origin = {(std::floor(xlo / res) - o.margin_cells) * res,
              (std::floor(ylo / res) - o.margin_cells) * res};
  g.width = static_cast<int>(std::ceil((xhi - g.origin.x) / res)) + o.margin_cells;
  g.height = static_cast<int>(std::ceil((yhi - g.origin.y) / res)) + o.margin_cells;
  GroundTruthMap map(g, static_cast<std::uint8_t>(MapCell::kOutside));

  const double z_lo = scene.floor_z + o.band_lo, z_hi = scene.floor_z + o.band_hi;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    std::array<Vec3, 6> a{}, b{};
    for (int k = 0; k < 3; ++k) a[k] = m.vertices[m.triangles[t][k]];
    int n = clip(a, 3, z_lo, true, b);
    if (n == 0) continue;
    n = clip(b, n, z_hi, false, a);
    if (n == 0) continue;
    Poly2 p;
    p.n = n;
    double px0 = a[0].x, px1 = px0, py0 = a[0].y, py1 = py0;
    for (int k = 0; k < n; ++k) {
      p.v[k] = {a[k].x, a[k].y};
      px0 = std::min(px0, a[k].x), px1 = std::max(px1, a[k].x);
      py0 = std::min(py0, a[k].y), py1 = std::max(py1, a[k].y);
    }
    // Cells whose closed square meets the bounding box (a face on a cell border marks both).
    const int ix0 = std::max(0, static_cast<int>(std::floor((px0 - g.origin.x) / res - 1e-9)));
    const int ix1 = std::min(g.width - 1, static_cast<int>(std::floor((px1 - g.origin.x) / res + 1e-9)));
    const int iy0 = std::max(0, static_cast<int>(std::floor((py0 - g.origin.y) / res - 1e-9)));
    const int iy1 = std::min(g.height - 1, static_cast<int>(std::floor((py1 - g.origin.y) / res + 1e-9)));
    for (int iy = iy0; iy <= iy1; ++iy) {
      for (int ix = ix0; ix <= ix1; ++ix) {
        const double x0 = g.origin.x + ix * res, y0 = g.origin.y + iy * res;
        if (overlaps(p, x0, y0, x0 + res, y0 + res)) {
          map[Cell{ix, iy}] = static_cast<std::uint8_t>(MapCell::kOccupied);
        }
      }
    }
  }

  // Floor under each remaining cell centre: a face within floor_tolerance of floor_z below the
  // bottom of the band.
  const double down = o.band_lo + o.floor_tolerance;
  std::size_t floor_cells = 0;
  Grid2D<std::uint8_t> has_floor(g, 0);
  tbb::parallel_for(0, g.height, [&](int iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const Cell c{ix, iy};
      if (map[c] == static_cast<std::uint8_t>(MapCell::kOccupied)) continue;
      const Point2 p = g.cell_center(c);
      const RayHit hit = caster.cast({p.x, p.y, z_lo}, {0.0, 0.0, -1.0}, down);
      if (hit.hit()) has_floor[c] = 1;
    }
  });
  for (std::size_t i = 0; i < map.size(); ++i) floor_cells += has_floor[i];
  const bool no_floor = floor_cells == 0;
  if (no_floor) {
    log::warn("scene '{}': no floor under any cell of the ground-truth map; treating every "
              "unoccupied cell as free floor", scene.name);
  }
  for (std::size_t i = 0; i < map.size(); ++i) {
    if (map[i] != static_cast<std::uint8_t>(MapCell::kOccupied) && (no_floor || has_floor[i])) {
      map[i] = static_cast<std::uint8_t>(MapCell::kFree);
    }
  }
  return map;
}

ReachableArea reachable_free_area(const GroundTruthMap& map, Point2 start, double robot_radius,
                                  double snap_radius) {
  require(robot_radius >= 0.0 && std::isfinite(robot_radius),
          "reachable_free_area: robot_radius must be finite and >= 0");
  const GridGeometry& g = map.geometry();
  const auto kFree = static_cast<std::uint8_t>(MapCell::kFree);
  const double reach = robot_radius + 0.5 * g.resolution;  // centre-to-cell-centre rule
  TraversableGrid traversable(g, 0);
  Grid2D<double> clearance;
  if (robot_radius > 0.0) {
    Grid2D<std::uint8_t> blocked(g, 0);
    for (std::size_t i = 0; i < map.size(); ++i) blocked[i] = map[i] != kFree;
    clearance = euclidean_distance_transform(blocked);
  }
  for (std::size_t i = 0; i < map.size(); ++i) {
    traversable[i] = map[i] == kFree && (robot_radius == 0.0 || clearance[i] >= reach);
  }
  ReachableArea out;
  out.covered = Grid2D<std::uint8_t>(g, 0);
  out.centres = Grid2D<std::uint8_t>(g, 0);
  const auto source = nearest_free_cell(traversable, start, snap_radius);
  if (!source) return out;
  out.start_found = true;
  const Cell sources[] = {*source};
  const GeodesicField field = geodesic_field(traversable, sources);
  for (std::size_t i = 0; i < map.size(); ++i) out.centres[i] = std::isfinite(field.distance[i]);
  if (robot_radius > 0.0) {
    const Grid2D<double> to_centre = euclidean_distance_transform(out.centres);
    for (std::size_t i = 0; i < map.size(); ++i) {
      out.covered[i] = map[i] == kFree && to_centre[i] <= reach;
    }
  } else {
    out.covered = out.centres;
  }
  for (std::size_t i = 0; i < map.size(); ++i) out.cells += out.covered[i];
  out.area_m2 = static_cast<double>(out.cells) * g.resolution * g.resolution;
  return out;
}

// ---- collisions ----------------------------------------------------------------------------

MeshDiscCollider::MeshDiscCollider(std::shared_ptr<const RayCaster> caster, double floor_z,
                                   double band_lo, double band_hi)
    : caster_(std::move(caster)), z_lo_(floor_z + band_lo), z_hi_(floor_z + band_hi) {
  require(caster_ != nullptr, "MeshDiscCollider: no ray caster");
  require(band_hi > band_lo, "MeshDiscCollider: band_hi must be > band_lo");
}

double MeshDiscCollider::clearance(Point2 centre, double max_distance) const {
  return caster_->horizontal_clearance(centre, z_lo_, z_hi_, max_distance);
}

bool MeshDiscCollider::collides(Point2 centre, double radius) const {
  return clearance(centre, radius * (1.0 + 1e-6) + 1e-6) < radius;
}

}  // namespace omtscan::sim
