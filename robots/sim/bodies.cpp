#include "robots/sim/bodies.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace omtscan::sim {

double ray_bodies_distance(const Vec3& o, const Vec3& d, std::span<const TeammateBody> bodies,
                           int self) {
  double best = std::numeric_limits<double>::infinity();
  for (const TeammateBody& b : bodies)
    if (b.robot != self) best = std::min(best, ray_body_distance(o, d, b));
  return best;
}

}  // namespace omtscan::sim
