#include "robots/sim/scene_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "formulations/grid/distance_field.hpp"
#include "robots/sim/mesh_builder.hpp"

namespace omtscan {

namespace {

constexpr double kFloorTolerance = 0.05;   // metres: floor triangles within this of floor_z
constexpr double kMaxPlanCells = 10e6;     // 316 m x 316 m at 0.1 m
constexpr double kMinFloorCoverage = 0.3;  // floor geometry under less of the inside: infer
constexpr double kGapClose = 0.75;         // metres: wall gaps up to 1.5 m are closed

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

// Clips a convex polygon to z >= lo (sign = +1) or z <= hi (sign = -1) (Sutherland-Hodgman).
int clip_z(const Vec3* in, int n, Vec3* out, double bound, double sign) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const Vec3& a = in[i];
    const Vec3& b = in[(i + 1) % n];
    const double da = sign * (a.z - bound), db = sign * (b.z - bound);
    if (da >= 0) out[m++] = a;
    if ((da >= 0) != (db >= 0)) {
      const double t = da / (da - db);
      out[m++] = a + (b - a) * t;
    }
  }
  return m;
}

struct Interval {
  double lo, hi;
};

Interval project(const Point2* p, int n, Point2 axis) {
  Interval r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (int i = 0; i < n; ++i) {
    const double v = p[i].dot(axis);
    r.lo = std::min(r.lo, v);
    r.hi = std::max(r.hi, v);
  }
  return r;
}

// Does the convex polygon overlap the cell [x0, x1) x [y0, y1)? Separating axes: x, y and the
// polygon's edge normals. The cell is half-open so that a wall face on a cell boundary lands in
// exactly one cell.
bool overlaps_cell(const Point2* p, int n, double x0, double y0, double x1, double y1) {
  const Interval ix = project(p, n, {1, 0});
  if (ix.hi < x0 || ix.lo >= x1) return false;
  const Interval iy = project(p, n, {0, 1});
  if (iy.hi < y0 || iy.lo >= y1) return false;
  const Point2 corners[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  for (int i = 0; i < n; ++i) {
    const Point2 e = p[(i + 1) % n] - p[i];
    if (e.squared_norm() < 1e-18) continue;
    const Point2 axis{-e.y, e.x};
    const Interval a = project(p, n, axis);
    const Interval b = project(corners, 4, axis);
    const double eps = 1e-12 * std::sqrt(axis.squared_norm());
    if (a.hi < b.lo - eps || b.hi < a.lo - eps) return false;
  }
  return true;
}

GridGeometry plan_geometry(const Bounds3& b, const PlanOptions& o) {
  const double r = o.resolution;
  const double x0 = std::floor((b.lo.x - o.margin_m) / r) * r;
  const double y0 = std::floor((b.lo.y - o.margin_m) / r) * r;
  const double w = std::ceil((b.hi.x + o.margin_m - x0) / r);
  const double h = std::ceil((b.hi.y + o.margin_m - y0) / r);
  if (!(w * h <= kMaxPlanCells) || !std::isfinite(w * h)) {
    throw InvalidArgument(
        fmt::format("scene plan: extent {:g} x {:g} m is too large for a {:g} m plan",
                    b.hi.x - b.lo.x, b.hi.y - b.lo.y, r));
  }
  return GridGeometry{
      {x0, y0}, r, std::max(1, static_cast<int>(w)), std::max(1, static_cast<int>(h))};
}

void rasterize_band(const TriangleMesh& mesh, double floor_z, ScenePlan& plan) {
  const GridGeometry& g = plan.occupied.geometry();
  const double zlo = floor_z + plan.options.band_low, zhi = floor_z + plan.options.band_high;
  const auto wall = static_cast<std::uint8_t>(1 + static_cast<int>(SurfaceLabel::kWall));
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    Vec3 a[8] = {mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]};
    Vec3 b[8];
    const int n1 = clip_z(a, 3, b, zlo, 1.0);
    if (n1 < 1) continue;
    const int n2 = clip_z(b, n1, a, zhi, -1.0);
    if (n2 < 1) continue;
    Point2 poly[8];
    double minx = 1e300, miny = 1e300, maxx = -1e300, maxy = -1e300;
    for (int i = 0; i < n2; ++i) {
      poly[i] = {a[i].x, a[i].y};
      minx = std::min(minx, poly[i].x);
      maxx = std::max(maxx, poly[i].x);
      miny = std::min(miny, poly[i].y);
      maxy = std::max(maxy, poly[i].y);
    }
    const Cell c0 = g.world_to_cell({minx, miny}), c1 = g.world_to_cell({maxx, maxy});
    const auto label = static_cast<std::uint8_t>(
        1 + static_cast<int>(t < mesh.labels.size() ? mesh.labels[t] : SurfaceLabel::kUnknown));
    // One cell of slack each side: the overlap test, not the rounding of world_to_cell, decides.
    for (int iy = std::max(0, c0.iy - 1); iy <= std::min(g.height - 1, c1.iy + 1); ++iy)
      for (int ix = std::max(0, c0.ix - 1); ix <= std::min(g.width - 1, c1.ix + 1); ++ix) {
        const double x0 = g.origin.x + ix * g.resolution, y0 = g.origin.y + iy * g.resolution;
        if (!overlaps_cell(poly, n2, x0, y0, x0 + g.resolution, y0 + g.resolution)) continue;
        std::uint8_t& v = plan.occupied[Cell{ix, iy}];
        if (v != wall) v = label;
      }
  }
}

// Marks cells whose centre lies under an up-facing triangle at floor height.
bool rasterize_floor(const Scene& scene, ScenePlan& plan) {
  const TriangleMesh& mesh = scene.mesh;
  const GridGeometry& g = plan.floor.geometry();
  bool any = false;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]], &c = mesh.vertices[tri[2]];
    if (std::abs(a.z - scene.floor_z) > kFloorTolerance ||
        std::abs(b.z - scene.floor_z) > kFloorTolerance ||
        std::abs(c.z - scene.floor_z) > kFloorTolerance) {
      continue;
    }
    if (triangle_normal(mesh, t).z < 0.9) continue;
    const Point2 p0{a.x, a.y}, p1{b.x, b.y}, p2{c.x, c.y};
    const double area2 = (p1 - p0).cross(p2 - p0);
    if (!(std::abs(area2) > 1e-12)) continue;
    const Cell lo = g.world_to_cell({std::min({p0.x, p1.x, p2.x}), std::min({p0.y, p1.y, p2.y})});
    const Cell hi = g.world_to_cell({std::max({p0.x, p1.x, p2.x}), std::max({p0.y, p1.y, p2.y})});
    for (int iy = std::max(0, lo.iy); iy <= std::min(g.height - 1, hi.iy); ++iy)
      for (int ix = std::max(0, lo.ix); ix <= std::min(g.width - 1, hi.ix); ++ix) {
        const Point2 q = g.cell_center({ix, iy});
        const double w0 = (p1 - q).cross(p2 - q) / area2;
        const double w1 = (p2 - q).cross(p0 - q) / area2;
        const double w2 = 1.0 - w0 - w1;
        constexpr double e = -1e-9;
        if (w0 >= e && w1 >= e && w2 >= e) {
          plan.floor[Cell{ix, iy}] = 1;
          any = true;
        }
      }
  }
  return any;
}

// The inside of the walls: cells not reached from the grid border by a disc of radius kGapClose
// (so doorways and windows up to twice that wide do not let the outside in), then the reached
// region grown back by the same radius (a morphological closing of the walls).
bool infer_enclosed_floor(ScenePlan& plan) {
  const GridGeometry& g = plan.occupied.geometry();
  Grid2D<std::uint8_t> occupied(g, 0);
  for (std::size_t i = 0; i < g.size(); ++i) occupied[i] = plan.occupied[i] ? 1 : 0;
  const Grid2D<double> clearance = euclidean_distance_transform(occupied);
  Grid2D<std::uint8_t> core(g, 0);
  std::deque<Cell> queue;
  auto push = [&](Cell c) {
    if (!g.in_bounds(c) || core[c] || clearance[c] <= kGapClose) return;
    core[c] = 1;
    queue.push_back(c);
  };
  for (int x = 0; x < g.width; ++x) {
    push({x, 0});
    push({x, g.height - 1});
  }
  for (int y = 0; y < g.height; ++y) {
    push({0, y});
    push({g.width - 1, y});
  }
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    for (int k = 0; k < 4; ++k) push({c.ix + kDx[k], c.iy + kDy[k]});
  }
  const Grid2D<double> to_outside = euclidean_distance_transform(core);
  bool any_free = false;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const bool outside = core[i] || to_outside[i] <= kGapClose + g.resolution;
    plan.floor[i] = outside ? 0 : 1;
    any_free = any_free || (plan.floor[i] && !plan.occupied[i]);
  }
  return any_free;
}

bool open(const TraversableGrid& g, Cell c) {
  return g.in_bounds(c) && g[c] != 0;
}

bool step_allowed(const TraversableGrid& g, Cell c, int k) {
  if (k < 4) return true;
  return open(g, {c.ix + kDx[k], c.iy}) && open(g, {c.ix, c.iy + kDy[k]});
}

// Labels 8-connected components of free cells (no corner cutting); -1 on blocked cells.
int label_components(const TraversableGrid& free, Grid2D<std::int32_t>& labels) {
  const GridGeometry& g = free.geometry();
  labels = Grid2D<std::int32_t>(g, -1);
  int count = 0;
  std::deque<Cell> queue;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (!free[i] || labels[i] >= 0) continue;
    labels[i] = count;
    queue.push_back(g.cell_of_index(i));
    while (!queue.empty()) {
      const Cell c = queue.front();
      queue.pop_front();
      for (int k = 0; k < 8; ++k) {
        const Cell n{c.ix + kDx[k], c.iy + kDy[k]};
        if (!open(free, n) || !step_allowed(free, c, k) || labels[n] >= 0) continue;
        labels[n] = count;
        queue.push_back(n);
      }
    }
    ++count;
  }
  return count;
}

Grid2D<double> clearance_field(const ScenePlan& plan) {
  Grid2D<std::uint8_t> blocked(plan.occupied.geometry(), 0);
  for (std::size_t i = 0; i < blocked.size(); ++i)
    blocked[i] = (plan.occupied[i] == 0 && plan.floor[i] != 0) ? 0 : 1;
  return euclidean_distance_transform(blocked);
}

}  // namespace

ScenePlan rasterize_plan(const Scene& scene, const PlanOptions& options) {
  if (!(options.resolution > 0) || !(options.band_high > options.band_low)) {
    throw InvalidArgument("scene plan: resolution must be > 0 and band_high > band_low");
  }
  ScenePlan plan;
  plan.options = options;
  const GridGeometry g = plan_geometry(mesh_bounds(scene.mesh), options);
  plan.occupied = Grid2D<std::uint8_t>(g, 0);
  plan.floor = Grid2D<std::uint8_t>(g, 0);
  rasterize_band(scene.mesh, scene.floor_z, plan);
  const bool have_floor = rasterize_floor(scene, plan);
  // Too little floor geometry (a Gazebo world whose ground plane is remote, a few floor-level
  // surfaces): the inside of the walls, or failing that the mesh's bounds, is floor too.
  std::size_t geometry_cells = 0;
  for (std::size_t i = 0; i < plan.floor.size(); ++i) geometry_cells += plan.floor[i];
  Grid2D<std::uint8_t> geometry_floor = plan.floor;
  if (!infer_enclosed_floor(plan)) {
    const Bounds3 b = mesh_bounds(scene.mesh);
    for (int iy = 0; iy < g.height; ++iy)
      for (int ix = 0; ix < g.width; ++ix) {
        const Point2 c = g.cell_center({ix, iy});
        plan.floor[Cell{ix, iy}] =
            (c.x >= b.lo.x && c.x <= b.hi.x && c.y >= b.lo.y && c.y <= b.hi.y) ? 1 : 0;
      }
  }
  std::size_t inferred_cells = 0;
  for (std::size_t i = 0; i < plan.floor.size(); ++i) inferred_cells += plan.floor[i];
  if (have_floor && static_cast<double>(geometry_cells) >=
                        kMinFloorCoverage * static_cast<double>(inferred_cells)) {
    plan.floor = std::move(geometry_floor);
  } else {
    plan.floor_inferred = true;
    for (std::size_t i = 0; i < plan.floor.size(); ++i)
      plan.floor[i] = plan.floor[i] | geometry_floor[i];
  }
  return plan;
}

void add_to_plan(ScenePlan& plan, const TriangleMesh& mesh, double floor_z) {
  rasterize_band(mesh, floor_z, plan);
}

int count_components(const TraversableGrid& free) {
  Grid2D<std::int32_t> labels;
  return label_components(free, labels);
}

Grid2D<double> floor_clearance(const ScenePlan& plan) {
  return clearance_field(plan);
}

TraversableGrid robot_free_space(const Grid2D<double>& clearance, double robot_radius) {
  const double need = robot_radius + 0.5 * clearance.resolution();
  TraversableGrid free(clearance.geometry(), 0);
  for (std::size_t i = 0; i < free.size(); ++i) free[i] = clearance[i] >= need - 1e-9 ? 1 : 0;
  return free;
}

TraversableGrid robot_free_space(const ScenePlan& plan, double robot_radius) {
  return robot_free_space(clearance_field(plan), robot_radius);
}

Grid2D<std::uint8_t> reachable_cells(const TraversableGrid& free, std::span<const Point2> starts) {
  const GridGeometry& g = free.geometry();
  Grid2D<std::uint8_t> seen(g, 0);
  std::deque<Cell> queue;
  for (const Point2& p : starts) {
    const auto c = nearest_free_cell(free, p, 0.5);
    if (!c || seen[*c]) continue;
    seen[*c] = 1;
    queue.push_back(*c);
  }
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    for (int k = 0; k < 8; ++k) {
      const Cell n{c.ix + kDx[k], c.iy + kDy[k]};
      if (!open(free, n) || !step_allowed(free, c, k) || seen[n]) continue;
      seen[n] = 1;
      queue.push_back(n);
    }
  }
  return seen;
}

FloorArea measure_floor_area(const Scene& scene, const ScenePlan& plan) {
  FloorArea out;
  const double cell = plan.occupied.resolution() * plan.occupied.resolution();
  for (std::size_t i = 0; i < plan.floor.size(); ++i) {
    if (!plan.floor[i]) continue;
    out.floor_m2 += cell;
    if (!plan.occupied[i]) out.free_m2 += cell;
  }
  const TraversableGrid free = robot_free_space(plan, plan.options.robot_radius);
  Grid2D<std::int32_t> labels;
  out.components = label_components(free, labels);
  const Grid2D<std::uint8_t> reach = reachable_cells(free, scene.start_points);
  bool any = false;
  for (std::size_t i = 0; i < reach.size(); ++i)
    if (reach[i]) {
      out.center_m2 += cell;
      any = true;
    }
  if (any) {
    // The disc sweeps every free floor cell within the radius of a reachable centre.
    const Grid2D<double> to_reach = euclidean_distance_transform(reach);
    const double r = plan.options.robot_radius + 0.5 * plan.occupied.resolution();
    for (std::size_t i = 0; i < reach.size(); ++i)
      if (plan.floor[i] && !plan.occupied[i] && to_reach[i] <= r + 1e-9) out.reachable_m2 += cell;
  }
  return out;
}

std::vector<Point2> choose_start_points(const ScenePlan& plan) {
  const TraversableGrid free = robot_free_space(plan, plan.options.robot_radius);
  Grid2D<std::int32_t> labels;
  const int n = label_components(free, labels);
  if (n == 0) return {};
  std::vector<std::size_t> size(static_cast<std::size_t>(n), 0);
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] >= 0) ++size[static_cast<std::size_t>(labels[i])];
  const auto best =
      static_cast<std::int32_t>(std::max_element(size.begin(), size.end()) - size.begin());
  const Grid2D<double> clearance = clearance_field(plan);
  std::size_t arg = 0;
  double top = -1;
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] == best && clearance[i] > top + 1e-9) {
      top = clearance[i];
      arg = i;
    }
  return {plan.occupied.geometry().cell_center(plan.occupied.geometry().cell_of_index(arg))};
}

}  // namespace omtscan
