// A symmetric matrix of travel distances between the nodes of a routing problem (robots' starts and
// tasks). Immutable with shared storage, so that problems built from one matrix copy it for free.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "core/geometry.hpp"

namespace omtscan {

class GeodesicOracle;  // formulations/grid/geodesic.hpp

class DistanceMatrix {
 public:
  DistanceMatrix() = default;
  /// Row-major n x n values. Throws InvalidArgument when values.size() != n * n.
  DistanceMatrix(std::size_t n, std::vector<double> values);

  /// Straight-line distances between points.
  static DistanceMatrix euclidean(std::span<const Point2> points);
  /// Geodesic (grid shortest-path) distances between points; unreachable pairs are +inf.
  static DistanceMatrix geodesic(const GeodesicOracle& oracle, std::span<const Point2> points);
  /// d(i, j) for i < j from a function, mirrored; zero diagonal.
  static DistanceMatrix from_function(std::size_t n,
                                      const std::function<double(std::size_t, std::size_t)>& d);

  std::size_t size() const { return n_; }
  double operator()(std::size_t i, std::size_t j) const { return (*values_)[i * n_ + j]; }
  std::span<const double> row(std::size_t i) const { return {values_->data() + i * n_, n_}; }
  std::span<const double> values() const {
    return values_ ? std::span<const double>(*values_) : std::span<const double>();
  }

 private:
  std::size_t n_ = 0;
  std::shared_ptr<const std::vector<double>> values_ =
      std::make_shared<const std::vector<double>>();
};

}  // namespace omtscan
