// The smoothing energy and its exact derivatives:
//   E(p) = sum_i 2 / (eta(p_i) + eta(p_{i+1})) |p_i - p_{i+1}|^2 + lambda sum_t |p_t - p_t0|^2
// with eta bilinear (DistanceField) and floored at eta_floor. Derivatives are with respect to every
// sample, p_0 included; solvers drop p_0 (it is fixed). The Hessian is block tridiagonal with 2x2
// blocks, because each term couples only neighbouring samples.
#pragma once

#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "formulations/grid/distance_field.hpp"
#include "formulations/smoothing/smoothing_problem.hpp"

namespace omtscan {

/// A 2x2 matrix, row-major: m[r][c].
struct Mat2 {
  double m[2][2] = {{0.0, 0.0}, {0.0, 0.0}};
};

/// d2E / dp_i dp_i (diagonal[i], symmetric) and d2E / dp_i dp_{i+1} (upper[i]: rows are p_i's
/// coordinates, columns p_{i+1}'s); the block below the diagonal is its transpose.
struct PathHessian {
  std::vector<Mat2> diagonal;
  std::vector<Mat2> upper;
};

class SmoothingEnergy {
 public:
  /// Keeps references to the problem's eta and tasks: the problem must outlive the evaluator.
  explicit SmoothingEnergy(const SmoothingProblem& problem);

  double value(std::span<const Point2> path) const;
  /// The value from already sampled floored eta values (eta[i] at path[i]).
  double value(std::span<const Point2> path, std::span<const double> eta) const;
  /// Fills grad (one entry per sample) and returns the value; with eta_out, also the floored eta
  /// of each sample.
  double gradient(std::span<const Point2> path, std::span<Point2> grad,
                  std::vector<double>* eta_out = nullptr) const;
  /// The exact Hessian (bilinear eta: only d2 eta / dx dy is nonzero inside a cell).
  void hessian(std::span<const Point2> path, PathHessian& h) const;
  /// The segment weights 2 / (eta(p_i) + eta(p_{i+1})), one per segment (Gauss-Newton frozen
  /// weights).
  void segment_weights(std::span<const Point2> path, std::vector<double>& w) const;
  /// The floored eta sample the energy uses (zero derivatives where the floor binds).
  FieldSample eta(Point2 p) const;
  double floor() const { return floor_; }

  double lambda() const { return lambda_; }

 private:
  const DistanceField& field_;
  const std::vector<SmoothingTask>& tasks_;
  double lambda_;
  double floor_;
};

}  // namespace omtscan
