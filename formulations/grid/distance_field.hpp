// The outside distance field eta: Euclidean distance (metres) from each cell centre to the nearest
// occupied cell centre (0 on occupied cells), by the exact Felzenszwalb-Huttenlocher transform,
// with bilinear value, gradient and mixed second derivative lookup between cell centres.
#pragma once

#include <cstdint>

#include "core/geometry.hpp"
#include "core/grid2d.hpp"

namespace omtscan {

/// Exact squared-Euclidean transform; `occupied` nonzero marks obstacles. Distances in metres.
/// With no obstacle at all, every cell gets `empty_value`.
Grid2D<double> euclidean_distance_transform(const Grid2D<std::uint8_t>& occupied,
                                            double empty_value = 1e3);

struct FieldSample {
  double value = 0.0;
  Point2 gradient{};     // d value / d (x, y)
  double d2_dxdy = 0.0;  // the only nonzero second derivative of a bilinear patch
};

/// Bilinear interpolation over a grid of values at cell centres (clamped at the border).
class DistanceField {
 public:
  DistanceField() = default;
  explicit DistanceField(Grid2D<double> values) : values_(std::move(values)) {}
  static DistanceField from_occupancy(const Grid2D<std::uint8_t>& occupied) {
    return DistanceField(euclidean_distance_transform(occupied));
  }

  const Grid2D<double>& grid() const { return values_; }
  double value(Point2 p) const { return sample(p).value; }
  FieldSample sample(Point2 p) const;

 private:
  Grid2D<double> values_;
};

}  // namespace omtscan
