// `ipopt`: the energy minimised by Ipopt 3.11's interior point method with exact first and second
// derivatives (sparse block-tridiagonal Hessian of the Lagrangian) and, per free sample, the
// clearance constraint eta(p_i) >= clearance + margin (lowered to the raw route's own eta where
// that is closer, so the warm start, the raw route, is feasible). Bilinear eta has a C0 gradient,
// so Ipopt's KKT test may never be met near a minimum on a kink and its iterates can wander: the
// best feasible point visited is returned, and a stall criterion ends the solve. For the same
// reason Newton steps from the raw route overshoot the kinks and need 60-200 iterations (each a
// MUMPS factorisation, ~2-3 ms at 200 samples), so by default the route is first brought near the
// minimum by the cholmod Gauss-Newton pass and Ipopt polishes it under the exact constraints.
#pragma once

#include "solvers/smoothing/smoother.hpp"

namespace omtscan {

enum class IpoptWarmStart { kRoute, kCholmod };

/// When Ipopt runs after the cholmod warm start. kAlways: on every problem. kUnfinished: only
/// where the warm start left work, i.e. it did not converge, or a sample lies more than
/// `accept_tolerance` below its clearance bound; where it runs from an unconverged warm start
/// within that tolerance, its result is kept only if it beats the warm start. Measured on whole
/// scans, Ipopt's polish of a converged warm start returned it unchanged (the stall test ends the
/// solve after one iteration), and where the projection left a sample a hair below its bound Ipopt
/// could not start from it and returned a rougher path (the counts: docs/design_history.md,
/// "Smoothing").
enum class IpoptPolish { kAlways, kUnfinished };

struct IpoptSmootherOptions {
  int max_iterations = 200;  // Ipopt max_iter; no wall-clock limit
  double tolerance = 1e-7;   // Ipopt tol
  bool clearance_constraints = true;
  /// Stop once the best feasible energy improved by less than stall_tolerance (relative) over
  /// this many iterations (0: never); the best feasible iterate is returned either way. 1 suits
  /// the cholmod warm start (Ipopt only polishes); from the raw route the first Newton steps
  /// creep over the kinks of eta and need 10-30.
  int stall_iterations = 1;
  double stall_tolerance = 1e-5;
  bool adaptive_mu = true;  // Ipopt mu_strategy adaptive (else monotone)
  double mu_init = 0.1;     // Ipopt mu_init (monotone only; Ipopt's default 0.1)
  /// kCholmod: the route after a few frozen-weight Gauss-Newton steps (see the note above);
  /// kRoute: the raw route itself.
  IpoptWarmStart warm_start = IpoptWarmStart::kCholmod;
  int cholmod_iterations = 50;  // at most; the Gauss-Newton pass stops once converged
  IpoptPolish polish = IpoptPolish::kUnfinished;  // with the cholmod warm start only
  // m, against a bound of clearance + margin (0.09 m by default; at most 0.05 as a parameter).
  // The Smoother base repairs any cell of the result closer than the clearance.
  double accept_tolerance = 0.005;
};

class IpoptSmoother final : public Smoother {
 public:
  explicit IpoptSmoother(IpoptSmootherOptions options = {}) : options_(options) {}
  std::string_view name() const override { return "ipopt"; }

 protected:
  SmoothingResult solve(const SmoothingProblem& problem) const override;

 private:
  IpoptSmootherOptions options_;
};

}  // namespace omtscan
