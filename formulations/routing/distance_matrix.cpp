#include "formulations/routing/distance_matrix.hpp"

#include <string>

#include "core/error.hpp"
#include "formulations/grid/geodesic.hpp"

namespace omtscan {

DistanceMatrix::DistanceMatrix(std::size_t n, std::vector<double> values) : n_(n) {
  if (values.size() != n * n) {
    throw InvalidArgument("DistanceMatrix: " + std::to_string(values.size()) + " values for a " +
                          std::to_string(n) + " x " + std::to_string(n) + " matrix");
  }
  values_ = std::make_shared<const std::vector<double>>(std::move(values));
}

DistanceMatrix DistanceMatrix::euclidean(std::span<const Point2> points) {
  return from_function(
      points.size(), [&](std::size_t i, std::size_t j) { return distance(points[i], points[j]); });
}

DistanceMatrix DistanceMatrix::geodesic(const GeodesicOracle& oracle,
                                        std::span<const Point2> points) {
  return DistanceMatrix(points.size(), oracle.matrix(points));
}

DistanceMatrix DistanceMatrix::from_function(
    std::size_t n, const std::function<double(std::size_t, std::size_t)>& d) {
  std::vector<double> v(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) v[i * n + j] = v[j * n + i] = d(i, j);
  }
  return DistanceMatrix(n, std::move(v));
}

}  // namespace omtscan
