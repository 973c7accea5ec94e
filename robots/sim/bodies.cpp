#include "robots/sim/bodies.hpp"

#include <algorithm>
#include <cmath>

namespace omtscan::sim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

bool inside_body(const Vec3& p, const Body& b, double margin) {
  const double dx = p.x - b.centre.x, dy = p.y - b.centre.y;
  const double r = b.radius + margin;
  return dx * dx + dy * dy <= r * r && p.z >= b.z_lo - margin && p.z <= b.z_hi + margin;
}

double ray_body_distance(const Vec3& o, const Vec3& d, const Body& b) {
  if (inside_body(o, b)) return kInf;
  double best = kInf;
  // Side: |(o + t d)_xy - c|^2 = r^2 with z in [z_lo, z_hi].
  const double ox = o.x - b.centre.x, oy = o.y - b.centre.y;
  const double a = d.x * d.x + d.y * d.y;
  if (a > 0.0) {
    const double half_b = ox * d.x + oy * d.y;
    const double c = ox * ox + oy * oy - b.radius * b.radius;
    const double disc = half_b * half_b - a * c;
    if (disc >= 0.0) {
      const double t = (-half_b - std::sqrt(disc)) / a;  // entry (the origin is outside)
      if (t > 0.0) {
        const double z = o.z + t * d.z;
        if (z >= b.z_lo && z <= b.z_hi) best = t;
      }
    }
  }
  // Caps: z = z_hi from above, z = z_lo from below.
  if (d.z != 0.0) {
    for (const double zc : {b.z_hi, b.z_lo}) {
      const double t = (zc - o.z) / d.z;
      if (t <= 0.0 || t >= best) continue;
      const double x = ox + t * d.x, y = oy + t * d.y;
      if (x * x + y * y <= b.radius * b.radius) best = t;
    }
  }
  return best;
}

double ray_bodies_distance(const Vec3& o, const Vec3& d, std::span<const Body> bodies) {
  double best = kInf;
  for (const Body& b : bodies) best = std::min(best, ray_body_distance(o, d, b));
  return best;
}

double ray_bodies_distance(const Vec3& o, const Vec3& d, std::span<const OwnedBody> bodies,
                           int self) {
  double best = kInf;
  for (const OwnedBody& b : bodies)
    if (b.owner != self) best = std::min(best, ray_body_distance(o, d, b.body));
  return best;
}

}  // namespace omtscan::sim
