#include "scanner/mapping/teammate_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace omtscan {

bool in_teammate_body(const Vec3& p, const TeammateBody& b, double margin) {
  const double dx = p.x - b.centre.x, dy = p.y - b.centre.y;
  const double r = b.radius + margin;
  return dx * dx + dy * dy <= r * r && p.z >= b.z_lo - margin && p.z <= b.z_hi + margin;
}

double ray_body_distance(const Vec3& o, const Vec3& d, const TeammateBody& b) {
  if (in_teammate_body(o, b, 0.0)) return std::numeric_limits<double>::infinity();
  double best = std::numeric_limits<double>::infinity();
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

bool behind_teammate_body(const Vec3& o, const Vec3& p, const TeammateBody& b, double margin) {
  const TeammateBody grown{b.robot, b.centre, b.radius + margin, b.z_lo - margin, b.z_hi + margin};
  // In it, or the ray to p enters it before p.
  return in_teammate_body(p, b, margin) || ray_body_distance(o, p - o, grown) <= 1.0;
}

int drop_teammate_pixels(DepthFrame& frame, std::span<const TeammateBody> bodies, double margin) {
  // The camera looks horizontally: a pixel's ray has the bearing of its column. A body can only
  // be met by the rays of the columns whose bearing is within its angular half-width of its
  // bearing, so each column tests only those bodies (most teammates are out of view).
  const int w = frame.width(), h = frame.height();
  std::vector<std::vector<const TeammateBody*>> per_column(static_cast<std::size_t>(w));
  bool any = false;
  for (const TeammateBody& b : bodies) {
    if (b.robot == frame.robot) continue;
    const double dx = b.centre.x - frame.origin.x, dy = b.centre.y - frame.origin.y;
    const double d = std::hypot(dx, dy), r = b.radius + margin;
    const double bearing = std::atan2(dy, dx);
    const double half = d <= r ? kPi : std::asin(r / d) + 1e-9;
    for (int u = 0; u < w; ++u) {
      const Vec3 ray = frame.ray(u, h / 2);
      if (std::abs(angle_diff(std::atan2(ray.y, ray.x), bearing)) > half) continue;
      per_column[static_cast<std::size_t>(u)].push_back(&b);
      any = true;
    }
  }
  if (!any) return 0;
  int dropped = 0;
  for (int u = 0; u < w; ++u) {
    const auto& candidates = per_column[static_cast<std::size_t>(u)];
    if (candidates.empty()) continue;
    for (int v = 0; v < h; ++v) {
      if (!frame.valid(u, v)) continue;
      const Vec3 p = frame.point(u, v);
      for (const TeammateBody* b : candidates) {
        if (!behind_teammate_body(frame.origin, p, *b, margin)) continue;
        frame.depth[static_cast<std::size_t>(v) * w + u] = kDroppedDepth;
        ++dropped;
        break;
      }
    }
  }
  return dropped;
}

int drop_teammate_hits(std::vector<Vec3>& hits, const Vec3& origin, int self,
                       std::span<const TeammateBody> bodies, double margin) {
  const auto before = hits.size();
  std::erase_if(hits, [&](const Vec3& p) {
    return std::any_of(bodies.begin(), bodies.end(), [&](const TeammateBody& b) {
      return b.robot != self && behind_teammate_body(origin, p, b, margin);
    });
  });
  return static_cast<int>(before - hits.size());
}

}  // namespace omtscan
