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
#include "robots/sim/scene_plan.hpp"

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
  require(std::isfinite(ceiling_min_height),
          "SurfaceSampleOptions.ceiling_min_height must be finite");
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
      case FloorCeilingRule::kKeep:
        break;
      case FloorCeilingRule::kByLabel:
        out[t] = by_label;
        break;
      case FloorCeilingRule::kByOrientation:
        out[t] = by_orientation();
        break;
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
      if (auto hit = caster.nearest(points[i], max_distance))
        out[i] = std::min(hit->distance, max_distance);
    }
  });
  return out;
}

// ---- ground-truth 2D map -------------------------------------------------------------------

void GroundTruthMapOptions::validate() const {
  require(resolution > 0.0 && std::isfinite(resolution),
          "GroundTruthMapOptions.resolution must be > 0");
  require(band_hi > band_lo, "GroundTruthMapOptions.band_hi must be > band_lo");
  require(margin_m >= 0.0 && std::isfinite(margin_m),
          "GroundTruthMapOptions.margin_m must be >= 0");
}

GroundTruthMap ground_truth_map(const Scene& scene, const GroundTruthMapOptions& o) {
  o.validate();
  if (scene.mesh.vertices.empty()) {
    throw InvalidArgument("ground_truth_map: the scene '" + scene.name + "' has no geometry");
  }
  PlanOptions po;
  po.resolution = o.resolution;
  po.band_low = o.band_lo;
  po.band_high = o.band_hi;
  po.margin_m = o.margin_m;
  const ScenePlan plan = rasterize_plan(scene, po);
  if (plan.floor_inferred) {
    log::warn(
        "scene '{}': too little floor geometry; the ground-truth map takes the inside of the "
        "walls as floor",
        scene.name);
  }
  GroundTruthMap map(plan.occupied.geometry(), static_cast<std::uint8_t>(MapCell::kOutside));
  for (std::size_t i = 0; i < map.size(); ++i) {
    if (plan.occupied[i] != 0) {
      map[i] = static_cast<std::uint8_t>(MapCell::kOccupied);
    } else if (plan.floor[i] != 0) {
      map[i] = static_cast<std::uint8_t>(MapCell::kFree);
    }
  }
  return map;
}

GroundTruthMap ground_truth_map(const Scene& scene, const RayCaster& /*caster*/,
                                const GroundTruthMapOptions& o) {
  return ground_truth_map(scene, o);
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
