// Whether a robot's footprint (a disc in the floor plane) at a position touches an obstacle. The
// simulator asks the ground truth (MeshDiscCollider in ground_truth.hpp); tests may use anything.
#pragma once

#include "core/geometry.hpp"

namespace omtscan::sim {

class DiscCollider {
 public:
  virtual ~DiscCollider() = default;
  /// True when a disc of `radius` centred at `centre` overlaps an obstacle.
  virtual bool collides(Point2 centre, double radius) const = 0;
};

}  // namespace omtscan::sim
