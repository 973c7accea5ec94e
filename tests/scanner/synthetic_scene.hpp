// Analytic depth frames for scanner tests: a world of boxes (optionally turned about z), depth
// computed exactly by slab intersection along each pixel ray, no noise.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/geometry.hpp"
#include "core/vec3.hpp"
#include "scanner/mapping/depth_frame.hpp"

namespace omtscan::test {

struct Box {
  Vec3 lo{};
  Vec3 hi{};
  double yaw = 0.0;  // rotation about the vertical axis through `pivot`
  Point2 pivot{};
};

struct BoxWorld {
  std::vector<Box> boxes;

  /// Walls of a closed rectangular room [x0, x1] x [y0, y1], 0.1 m thick outside it, 2.6 m high.
  void add_room(double x0, double y0, double x1, double y1, double t = 0.1, double h = 2.6) {
    boxes.push_back({{x0 - t, y0 - t, 0.0}, {x1 + t, y0, h}});
    boxes.push_back({{x0 - t, y1, 0.0}, {x1 + t, y1 + t, h}});
    boxes.push_back({{x0 - t, y0, 0.0}, {x0, y1, h}});
    boxes.push_back({{x1, y0, 0.0}, {x1 + t, y1, h}});
  }

  /// Smallest t > 0 with origin + t * dir inside some box (dir need not be unit), or +inf.
  double cast(const Vec3& origin, const Vec3& dir) const {
    double best = std::numeric_limits<double>::infinity();
    for (const Box& b : boxes) {
      // Into the box frame: rotate by -yaw about the pivot.
      const double c = std::cos(-b.yaw), s = std::sin(-b.yaw);
      const double ox = origin.x - b.pivot.x, oy = origin.y - b.pivot.y;
      const double o[3] = {c * ox - s * oy + b.pivot.x, s * ox + c * oy + b.pivot.y, origin.z};
      const double d[3] = {c * dir.x - s * dir.y, s * dir.x + c * dir.y, dir.z};
      const double lo[3] = {b.lo.x, b.lo.y, b.lo.z}, hi[3] = {b.hi.x, b.hi.y, b.hi.z};
      double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
      bool hit = true;
      for (int a = 0; a < 3 && hit; ++a) {
        if (std::fabs(d[a]) < 1e-15) {
          hit = o[a] >= lo[a] && o[a] <= hi[a];
          continue;
        }
        double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        hit = t0 <= t1;
      }
      if (hit && t0 > 1e-9) best = std::min(best, t0);
    }
    return best;
  }

  /// A depth frame from (x, y, height) looking along yaw; depth along the optical axis, 0 where
  /// nothing is hit within [min_range, max_range].
  DepthFrame render(Pose2 pose, double height = 1.1, CameraModel camera = {},
                    double min_range = 0.2, double max_range = 3.0, int robot = 0) const {
    DepthFrame f;
    f.robot = robot;
    f.origin = {pose.x, pose.y, height};
    f.yaw = pose.theta;
    f.camera = camera;
    f.depth.assign(static_cast<std::size_t>(f.width()) * f.height(), 0.0f);
    for (int v = 0; v < f.height(); ++v) {
      for (int u = 0; u < f.width(); ++u) {
        const double t = cast(f.origin, f.ray(u, v));  // ray has unit depth: t is the depth
        if (t >= min_range && t <= max_range)
          f.depth[static_cast<std::size_t>(v) * f.width() + u] = static_cast<float>(t);
      }
    }
    return f;
  }
};

/// Poses on a ring of yaws at one position.
inline std::vector<Pose2> turn_in_place(Point2 p, int yaws, double start = 0.0) {
  std::vector<Pose2> out;
  for (int k = 0; k < yaws; ++k) out.push_back({p.x, p.y, start + k * kTwoPi / yaws});
  return out;
}

}  // namespace omtscan::test
