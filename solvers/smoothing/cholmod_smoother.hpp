// `cholmod`: Gauss-Newton / fixed point. Each iteration freezes the weights w_i = 2 / (eta_i +
// eta_{i+1}); the frozen energy is quadratic with the SPD block matrix (2 L_w + 2 lambda T) (x) I_2
// (L_w the weighted path Laplacian with p_0 fixed, T the task samples), factored by CHOLMOD with
// the symbolic analysis done once per problem. The step solves that system against the exact
// gradient (so the fixed point is a stationary point of the true energy), with Levenberg-Marquardt
// damping and an Armijo line search; the clearance is kept by projecting samples uphill on eta.
#pragma once

#include "solvers/smoothing/smoother.hpp"

namespace omtscan {

struct CholmodSmootherOptions {
  int max_iterations = 100;
  double tolerance = 1e-5;  // stop when an iteration lowers the energy by less than this (relative)
  bool project = true;      // project samples to eta(p_i) >= clearance + margin
  double initial_damping = 1.0;  // Levenberg-Marquardt mu, adapted per iteration
  bool kink_curvature = true;    // add eta's concavity (estimated across its kinks) to the metric
};

class CholmodSmoother final : public Smoother {
 public:
  explicit CholmodSmoother(CholmodSmootherOptions options = {}) : options_(options) {}
  std::string_view name() const override { return "cholmod"; }

 protected:
  SmoothingResult solve(const SmoothingProblem& problem) const override;

 private:
  CholmodSmootherOptions options_;
};

}  // namespace omtscan
