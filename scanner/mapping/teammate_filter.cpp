#include "scanner/mapping/teammate_filter.hpp"

#include <algorithm>

namespace omtscan {

bool in_teammate_body(const Vec3& p, const TeammateBody& b, double margin) {
  const double dx = p.x - b.centre.x, dy = p.y - b.centre.y;
  const double r = b.radius + margin;
  return dx * dx + dy * dy <= r * r && p.z >= b.z_lo - margin && p.z <= b.z_hi + margin;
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
        if (b.robot == frame.robot || !in_teammate_body(p, b, margin)) continue;
        frame.depth[static_cast<std::size_t>(v) * w + u] = kDroppedDepth;
        ++dropped;
        break;
      }
    }
  }
  return dropped;
}

int drop_teammate_hits(std::vector<Vec3>& hits, int self, std::span<const TeammateBody> bodies,
                       double margin) {
  const auto before = hits.size();
  std::erase_if(hits, [&](const Vec3& p) {
    return std::any_of(bodies.begin(), bodies.end(), [&](const TeammateBody& b) {
      return b.robot != self && in_teammate_body(p, b, margin);
    });
  });
  return static_cast<int>(before - hits.size());
}

}  // namespace omtscan
