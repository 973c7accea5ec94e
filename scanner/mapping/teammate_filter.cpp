#include "scanner/mapping/teammate_filter.hpp"

#include <algorithm>
#include <cmath>

namespace omtscan {

bool in_teammate_body(const Vec3& p, const TeammateBody& b, double margin) {
  const double dx = p.x - b.centre.x, dy = p.y - b.centre.y;
  const double r = b.radius + margin;
  return dx * dx + dy * dy <= r * r && p.z >= b.z_lo - margin && p.z <= b.z_hi + margin;
}

bool behind_teammate_body(const Vec3& o, const Vec3& p, const TeammateBody& b, double margin) {
  const double r = b.radius + margin, z_lo = b.z_lo - margin, z_hi = b.z_hi + margin;
  const double dx = p.x - o.x, dy = p.y - o.y, dz = p.z - o.z;
  const double fx = o.x - b.centre.x, fy = o.y - b.centre.y;
  // The part t in [lo, hi] of o + t (p - o), t in [0, 1], inside the grown disc in plan view.
  const double a = dx * dx + dy * dy, c = fx * fx + fy * fy - r * r;
  double lo = 0.0, hi = 1.0;
  if (a < 1e-18) {
    if (c > 0.0) return false;  // a vertical segment beside the body
  } else {
    const double half_b = fx * dx + fy * dy, disc = half_b * half_b - a * c;
    if (disc < 0.0) return false;
    const double root = std::sqrt(disc);
    lo = std::max(lo, (-half_b - root) / a);
    hi = std::min(hi, (-half_b + root) / a);
    if (lo > hi) return false;
  }
  // ... and within the grown height there (z is linear along the segment).
  const double za = o.z + lo * dz, zb = o.z + hi * dz;
  return std::max(za, zb) >= z_lo && std::min(za, zb) <= z_hi;
}

int drop_teammate_pixels(DepthFrame& frame, std::span<const TeammateBody> bodies, double margin) {
  bool any = false;
  for (const TeammateBody& b : bodies) any = any || b.robot != frame.robot;
  if (!any) return 0;
  int dropped = 0;
  const int w = frame.width(), h = frame.height();
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (!frame.valid(u, v)) continue;
      const Vec3 p = frame.point(u, v);
      for (const TeammateBody& b : bodies) {
        if (b.robot == frame.robot || !behind_teammate_body(frame.origin, p, b, margin)) continue;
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
