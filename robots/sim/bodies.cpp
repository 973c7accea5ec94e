#include "robots/sim/bodies.hpp"

#include <algorithm>
#include <cmath>

namespace omtscan::sim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

double ray_body_distance(const Vec3& o, const Vec3& d, const TeammateBody& b) {
  if (in_teammate_body(o, b, 0.0)) return kInf;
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

double ray_bodies_distance(const Vec3& o, const Vec3& d, std::span<const TeammateBody> bodies,
                           int self) {
  double best = kInf;
  for (const TeammateBody& b : bodies)
    if (b.robot != self) best = std::min(best, ray_body_distance(o, d, b));
  return best;
}

}  // namespace omtscan::sim
