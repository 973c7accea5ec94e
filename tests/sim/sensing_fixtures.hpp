// Small hand-built meshes for the sensing tests: a closed box room (inward walls, floor,
// ceiling) and solid boxes inside it, with analytic geometry to compare against.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>

#include "core/geometry.hpp"
#include "core/vec3.hpp"
#include "formulations/smoothing/camera_trajectory.hpp"
#include "robots/sim/scene.hpp"

namespace omtscan::sim::test {

inline void add_quad(TriangleMesh& m, Vec3 a, Vec3 b, Vec3 c, Vec3 d, SurfaceLabel label) {
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), {a, b, c, d});
  m.triangles.push_back({base, base + 1, base + 2});
  m.triangles.push_back({base, base + 2, base + 3});
  m.labels.insert(m.labels.end(), {label, label});
}

/// Solid axis-aligned box [lo, hi], outward faces.
inline void add_box(TriangleMesh& m, Vec3 lo, Vec3 hi,
                    SurfaceLabel label = SurfaceLabel::kFurniture) {
  const double x0 = lo.x, y0 = lo.y, z0 = lo.z, x1 = hi.x, y1 = hi.y, z1 = hi.z;
  add_quad(m, {x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {x1, y0, z0}, label);  // bottom
  add_quad(m, {x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}, label);  // top
  add_quad(m, {x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}, label);  // -y
  add_quad(m, {x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}, label);  // +y
  add_quad(m, {x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}, label);  // -x
  add_quad(m, {x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}, label);  // +x
}

/// Room [x0, x1] x [y0, y1] x [0, h]: four inward walls, floor, ceiling (labelled).
inline Scene box_room(double x0, double y0, double x1, double y1, double h = 2.6) {
  Scene s;
  s.name = "test:box_room";
  TriangleMesh& m = s.mesh;
  add_quad(m, {x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}, SurfaceLabel::kFloor);
  add_quad(m, {x0, y0, h}, {x0, y1, h}, {x1, y1, h}, {x1, y0, h}, SurfaceLabel::kCeiling);
  add_quad(m, {x0, y0, 0}, {x0, y0, h}, {x1, y0, h}, {x1, y0, 0}, SurfaceLabel::kWall);  // y = y0
  add_quad(m, {x0, y1, 0}, {x1, y1, 0}, {x1, y1, h}, {x0, y1, h}, SurfaceLabel::kWall);  // y = y1
  add_quad(m, {x0, y0, 0}, {x0, y1, 0}, {x0, y1, h}, {x0, y0, h}, SurfaceLabel::kWall);  // x = x0
  add_quad(m, {x1, y0, 0}, {x1, y0, h}, {x1, y1, h}, {x1, y1, 0}, SurfaceLabel::kWall);  // x = x1
  s.floor_z = 0.0;
  s.start_points = {{0.5 * (x0 + x1), 0.5 * (y0 + y1)}};
  return s;
}

/// Analytic first hit of a ray inside the box room (no furniture): smallest positive t.
inline double room_hit(Vec3 o, Vec3 d, double x0, double y0, double x1, double y1, double h) {
  double t = 1e300;
  auto plane = [&](double origin, double dir, double value) {
    if (dir != 0.0) {
      const double s = (value - origin) / dir;
      if (s > 0.0) t = std::min(t, s);
    }
  };
  plane(o.x, d.x, x0);
  plane(o.x, d.x, x1);
  plane(o.y, d.y, y0);
  plane(o.y, d.y, y1);
  plane(o.z, d.z, 0.0);
  plane(o.z, d.z, h);
  return t;
}

/// A straight drive from `from` to `to` at `speed`, the camera keeping from's yaw.
inline TimedTrajectory straight_drive(Pose2 from, Point2 to, double speed) {
  TimedTrajectory t;
  const double d = distance(from.position(), to);
  t.points = {{0.0, from.x, from.y, from.theta, -1}, {d / speed, to.x, to.y, from.theta, -1}};
  return t;
}

}  // namespace omtscan::sim::test
