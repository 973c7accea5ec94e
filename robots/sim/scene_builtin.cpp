#include "robots/sim/scene_builtin.hpp"

#include <algorithm>
#include <cstring>
#include <string_view>

#include "core/error.hpp"
#include "core/param.hpp"
#include "core/rng.hpp"
#include "robots/sim/mesh_builder.hpp"
#include "robots/sim/scene_procedural.hpp"

namespace omtscan {

namespace {

constexpr double kWallT = 0.1;
constexpr double kWallH = 2.6;

// Walls outside the edges of a counter-clockwise axis-aligned polygon. A wall box is extended by
// the thickness at convex corners so corners close; at concave corners the two boxes meet outside.
void walls_around(TriangleMesh& mesh, const std::vector<Point2>& poly) {
  const std::size_t n = poly.size();
  auto convex = [&](std::size_t i) {  // corner at poly[i]
    const Point2 a = poly[(i + n - 1) % n], b = poly[i], c = poly[(i + 1) % n];
    return (b - a).cross(c - b) > 0;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 p = poly[i], q = poly[(i + 1) % n];
    const Point2 dir = (q - p) / distance(p, q);
    const Point2 out{dir.y, -dir.x};
    const Point2 p2 = convex(i) ? p - dir * kWallT : p;
    const Point2 q2 = convex((i + 1) % n) ? q + dir * kWallT : q;
    const Point2 r = p2 + out * kWallT, s = q2 + out * kWallT;
    const Vec3 lo{std::min({p2.x, q2.x, r.x, s.x}), std::min({p2.y, q2.y, r.y, s.y}), 0.0};
    const Vec3 hi{std::max({p2.x, q2.x, r.x, s.x}), std::max({p2.y, q2.y, r.y, s.y}), kWallH};
    append_box(mesh, lo, hi, SurfaceLabel::kWall, Affine3::identity(),
               BoxOptions{static_cast<std::uint8_t>(kAllFaces & ~(kFaceMinZ | kFaceMaxZ)), 0.0});
  }
}

void floor_and_ceiling(TriangleMesh& mesh, double x0, double y0, double x1, double y1) {
  append_horizontal_rect(mesh, x0, y0, x1, y1, 0.0, true, SurfaceLabel::kFloor);
  append_horizontal_rect(mesh, x0, y0, x1, y1, kWallH, false, SurfaceLabel::kCeiling);
}

}  // namespace

std::vector<std::string> builtin_scene_names() {
  return {"narrow_cross", "empty_square", "suncg1_like", "mp3d1_like", "table_pass"};
}

Scene narrow_cross_scene() {
  constexpr double a = 0.75, l = 6.0, e = a + l;
  Scene s;
  s.name = "builtin:narrow_cross";
  walls_around(s.mesh, {{a, -a},
                        {e, -a},
                        {e, a},
                        {a, a},
                        {a, e},
                        {-a, e},
                        {-a, a},
                        {-e, a},
                        {-e, -a},
                        {-a, -a},
                        {-a, -e},
                        {a, -e}});
  floor_and_ceiling(s.mesh, -a, -a, a, a);
  floor_and_ceiling(s.mesh, a, -a, e, a);
  floor_and_ceiling(s.mesh, -e, -a, -a, a);
  floor_and_ceiling(s.mesh, -a, a, a, e);
  floor_and_ceiling(s.mesh, -a, -e, a, -a);
  s.start_points = {{0.0, 0.0}};
  return s;
}

Scene empty_square_scene() {
  constexpr double h = 6.0;
  Scene s;
  s.name = "builtin:empty_square";
  walls_around(s.mesh, {{-h, -h}, {h, -h}, {h, h}, {-h, h}});
  floor_and_ceiling(s.mesh, -h, -h, h, h);
  s.start_points = {{0.0, 0.0}};
  return s;
}

Scene suncg1_like_scene() {
  Scene s = apartment(11, 110.0);
  s.name = "builtin:suncg1_like";
  return s;
}

Scene mp3d1_like_scene() {
  ApartmentOptions o;
  o.furniture_density = 1.8;
  Scene s = apartment(23, 125.0, o);
  s.name = "builtin:mp3d1_like";
  return s;
}

Scene table_pass_scene() {
  Scene s;
  s.name = "builtin:table_pass";
  walls_around(s.mesh, {{0, 0},
                        {3, 0},
                        {3, 1},
                        {7.4, 1},
                        {7.4, 6},
                        {8.4, 6},
                        {8.4, 9},
                        {5, 9},
                        {5, 6},
                        {6, 6},
                        {6, 2.2},
                        {3, 2.2},
                        {3, 3},
                        {0, 3}});
  floor_and_ceiling(s.mesh, 0, 0, 3, 3);    // room A (start)
  floor_and_ceiling(s.mesh, 3, 1, 6, 2.2);  // corridor east
  floor_and_ceiling(s.mesh, 6, 1, 7.4, 6);  // corridor north, round the corner
  floor_and_ceiling(s.mesh, 5, 6, 8.4, 9);  // room B
  // A wall desk just round the corner: a top 0.70-0.74 m up reaching 0.65 m into the 1.4 m
  // corridor, held by two thin legs against the wall. The lidar (0.35 m) sees only the legs; the
  // camera (1.1 m) sees the top only from farther than about 0.9 m, and not from the corridor
  // before the corner.
  constexpr SurfaceLabel kF = SurfaceLabel::kFurniture;
  append_box(s.mesh, {6.0, 2.7, 0.70}, {6.65, 3.9, 0.74}, kF);
  append_box(s.mesh, {6.0, 2.7, 0.0}, {6.04, 2.74, 0.70}, kF);
  append_box(s.mesh, {6.0, 3.86, 0.0}, {6.04, 3.9, 0.70}, kF);
  s.start_points = {{1.5, 1.5}};
  return s;
}

Scene builtin_scene(std::string_view name) {
  if (name == "narrow_cross") return narrow_cross_scene();
  if (name == "empty_square") return empty_square_scene();
  if (name == "suncg1_like") return suncg1_like_scene();
  if (name == "mp3d1_like") return mp3d1_like_scene();
  if (name == "table_pass") return table_pass_scene();
  throw UnknownNameError("unknown builtin scene '" + std::string(name) +
                         "'; valid: " + join_names(builtin_scene_names()));
}

std::uint64_t scene_content_hash(const Scene& scene) {
  std::uint64_t h = fnv1a64("omtscan-scene");
  auto bytes = [&](const void* p, std::size_t n) {
    h = fnv1a64(std::string_view(static_cast<const char*>(p), n), h);
  };
  bytes(scene.mesh.vertices.data(), scene.mesh.vertices.size() * sizeof(Vec3));
  bytes(scene.mesh.triangles.data(), scene.mesh.triangles.size() * sizeof(scene.mesh.triangles[0]));
  bytes(scene.mesh.labels.data(), scene.mesh.labels.size() * sizeof(SurfaceLabel));
  bytes(&scene.floor_z, sizeof(double));
  bytes(scene.start_points.data(), scene.start_points.size() * sizeof(Point2));
  return h;
}

}  // namespace omtscan
