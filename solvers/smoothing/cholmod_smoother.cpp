#include "solvers/smoothing/cholmod_smoother.hpp"

#include <suitesparse/cholmod.h>

#include <algorithm>
#include <cmath>

#include "formulations/smoothing/smoothing_energy.hpp"
#include "solvers/smoothing/smoother_common.hpp"

namespace omtscan {

namespace {

// RAII over one cholmod_common and the objects allocated with it.
class Cholmod {
 public:
  Cholmod() {
    cholmod_start(&c_);
    c_.print = 0;  // quiet: failures are reported through the result
    // A path's system is tridiagonal: natural ordering has no fill, simplicial is cheapest.
    c_.nmethods = 1;
    c_.method[0].ordering = CHOLMOD_NATURAL;
    c_.postorder = 0;
    c_.supernodal = CHOLMOD_SIMPLICIAL;
  }
  ~Cholmod() {
    if (x_) cholmod_free_dense(&x_, &c_);
    if (y_) cholmod_free_dense(&y_, &c_);
    if (e_) cholmod_free_dense(&e_, &c_);
    if (b_) cholmod_free_dense(&b_, &c_);
    if (l_) cholmod_free_factor(&l_, &c_);
    if (a_) cholmod_free_sparse(&a_, &c_);
    cholmod_finish(&c_);
  }
  Cholmod(const Cholmod&) = delete;
  Cholmod& operator=(const Cholmod&) = delete;

  /// The lower triangle (stype -1) of an n x n tridiagonal matrix, pattern filled; values set
  /// later.
  bool allocate_tridiagonal(std::size_t n) {
    a_ = cholmod_allocate_sparse(n, n, 2 * n - 1, 1, 1, -1, CHOLMOD_REAL, &c_);
    b_ = cholmod_allocate_dense(n, 2, n, CHOLMOD_REAL, &c_);
    if (!a_ || !b_) return false;
    int* p = static_cast<int*>(a_->p);
    int* i = static_cast<int*>(a_->i);
    double* x = static_cast<double*>(a_->x);
    int nz = 0;
    for (std::size_t k = 0; k < n; ++k) {
      p[k] = nz;
      i[nz] = static_cast<int>(k);
      x[nz++] = 1.0;
      if (k + 1 < n) {
        i[nz] = static_cast<int>(k + 1);
        x[nz++] = 0.0;
      }
    }
    p[n] = nz;
    return true;
  }
  /// Symbolic analysis, once: the pattern never changes between iterations.
  bool analyze() {
    l_ = cholmod_analyze(a_, &c_);
    return l_ != nullptr;
  }
  /// Numeric factorisation of the current values; false when not positive definite.
  bool factorize() {
    return cholmod_factorize(a_, l_, &c_) && c_.status == CHOLMOD_OK && l_->minor == a_->nrow;
  }
  /// Solves A X = B for both right-hand sides, reusing X and the workspaces across iterations.
  bool solve() {
    return cholmod_solve2(CHOLMOD_A, l_, b_, nullptr, &x_, nullptr, &y_, &e_, &c_) && x_;
  }

  double* a_values() { return static_cast<double*>(a_->x); }
  const int* a_columns() const { return static_cast<const int*>(a_->p); }
  double* rhs() { return static_cast<double*>(b_->x); }
  const double* solution() const { return static_cast<const double*>(x_->x); }

 private:
  cholmod_common c_{};
  cholmod_sparse* a_ = nullptr;
  cholmod_factor* l_ = nullptr;
  cholmod_dense* b_ = nullptr;
  cholmod_dense* x_ = nullptr;
  cholmod_dense* y_ = nullptr;
  cholmod_dense* e_ = nullptr;
};

// Stiffness the frozen-weight Laplacian lacks: where eta is concave (near ridges between
// obstacles) the energy's sideways curvature is -de/ds times eta's curvature, which for bilinear
// eta sits in the kinks between patches. Estimated by second differences of the cell values around
// the sample's cell, only its positive (convex) part, isotropic so the x and y systems stay
// identical.
void kink_curvature(const SmoothingProblem& problem, const std::vector<Point2>& path,
                    const std::vector<double>& w, std::vector<double>& kappa) {
  const Grid2D<double>& v = problem.eta->grid();
  const GridGeometry& g = v.geometry();
  const double inv2 = 1.0 / (g.resolution * g.resolution);
  for (std::size_t i = 1; i < path.size(); ++i) {
    kappa[i] = 0.0;
    const Cell c = g.world_to_cell(path[i]);
    if (c.ix < 1 || c.iy < 1 || c.ix + 1 >= g.width || c.iy + 1 >= g.height) continue;
    auto at = [&](int dx, int dy) { return v[Cell{c.ix + dx, c.iy + dy}]; };
    const double hxx = (at(1, 0) - 2 * at(0, 0) + at(-1, 0)) * inv2;
    const double hyy = (at(0, 1) - 2 * at(0, 0) + at(0, -1)) * inv2;
    const double hxy = 0.25 * (at(1, 1) - at(1, -1) - at(-1, 1) + at(-1, -1)) * inv2;
    const double lmin = 0.5 * (hxx + hyy) - std::sqrt(0.25 * (hxx - hyy) * (hxx - hyy) + hxy * hxy);
    if (lmin >= 0.0) continue;
    // Pull of the adjacent segments: -de/ds = 2 q / s^2 = q w^2 / 2.
    double pull = 0.5 * squared_distance(path[i - 1], path[i]) * w[i - 1] * w[i - 1];
    if (i + 1 < path.size()) pull += 0.5 * squared_distance(path[i], path[i + 1]) * w[i] * w[i];
    kappa[i] = -pull * lmin;
  }
}

}  // namespace

SmoothingResult CholmodSmoother::solve(const SmoothingProblem& problem) const {
  if (auto bad = smoothing_detail::invalid_input(problem, "cholmod")) return std::move(*bad);
  SmoothingResult r;
  r.path = problem.polyline;
  const SmoothingEnergy energy(problem);
  const std::size_t n = problem.size();
  std::vector<Point2> grad(n), trial(n);
  std::vector<double> eta, eta_trial;  // floored eta per sample, reused by weights and the energy
  double e = energy.gradient(r.path, grad, &eta);
  r.energy_before = e;
  if (n <= 1) {
    r.energy_after = e;
    r.summary = SolveSummary::success("cholmod", 0, "nothing to optimise");
    return r;
  }
  const std::size_t nv = n - 1;
  std::vector<double> task_weight(n, 0.0);
  for (const SmoothingTask& t : problem.tasks) task_weight[t.sample] += 2.0 * problem.lambda;
  const std::vector<double> bound = clearance_bounds(problem);

  Cholmod chol;
  if (!chol.allocate_tridiagonal(nv) || !chol.analyze()) {
    r.summary = SolveSummary::failure("cholmod", SolveStatus::kFailed,
                                      "CHOLMOD could not allocate or analyse");
    return r;
  }
  std::vector<double> w, kappa(n, 0.0);
  // Levenberg-Marquardt damping mu I on top of the frozen-weight Laplacian: the Laplacian is soft
  // for smooth sideways bends, whose curvature comes from eta (and its kinks), so undamped steps
  // overshoot sideways and the line search would shrink every step.
  double mu = options_.initial_damping;
  int iterations = 0;
  bool converged = false;
  std::string stop = "iteration cap";
  for (; iterations < options_.max_iterations; ++iterations) {
    // Frozen weights: Hessian of sum w_i |p_i - p_{i+1}|^2 + lambda sum |p_t - p_t0|^2, per axis.
    w.resize(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) w[i] = 2.0 / (eta[i] + eta[i + 1]);
    if (options_.kink_curvature) kink_curvature(problem, r.path, w, kappa);
    double* ax = chol.a_values();
    const int* ap = chol.a_columns();
    for (std::size_t k = 0; k < nv; ++k) {
      const std::size_t i = k + 1;
      ax[ap[k]] = 2.0 * w[i - 1] + (i + 1 < n ? 2.0 * w[i] : 0.0) + task_weight[i] + mu + kappa[i];
      if (k + 1 < nv) ax[ap[k] + 1] = -2.0 * w[i];
    }
    if (!chol.factorize()) {
      r.summary = SolveSummary::failure("cholmod", SolveStatus::kFailed,
                                        "the frozen-weight system is not positive definite");
      r.energy_after = energy.value(r.path);
      return r;
    }
    double* b = chol.rhs();
    for (std::size_t k = 0; k < nv; ++k) {
      b[k] = -grad[k + 1].x;
      b[nv + k] = -grad[k + 1].y;
    }
    if (!chol.solve()) {
      r.summary = SolveSummary::failure("cholmod", SolveStatus::kFailed, "CHOLMOD solve failed");
      r.energy_after = energy.value(r.path);
      return r;
    }
    const double* d = chol.solution();
    double slope = 0.0;
    for (std::size_t k = 0; k < nv; ++k) slope += grad[k + 1].x * d[k] + grad[k + 1].y * d[nv + k];
    if (-slope <= options_.tolerance * std::max(1.0, std::abs(e))) {
      converged = true;
      stop = "stationary";
      break;
    }
    // Armijo backtracking on the true energy (the projection is part of the trial step).
    double alpha = 1.0, e_trial = e;
    bool accepted = false;
    int trials = 0;
    for (; trials < 30 && !accepted; ++trials, alpha *= 0.5) {
      trial[0] = r.path[0];
      for (std::size_t k = 0; k < nv; ++k)
        trial[k + 1] = r.path[k + 1] + Point2{d[k], d[nv + k]} * alpha;
      if (options_.project) {
        smoothing_detail::project_clearance(problem, bound, trial, &eta_trial);
        e_trial = energy.value(trial, eta_trial);
      } else {
        e_trial = energy.value(trial);
      }
      accepted = e_trial <= e + 1e-4 * alpha * slope;
    }
    if (!accepted) {
      stop = "line search stalled";
      break;
    }
    mu = trials == 1 ? std::max(0.3 * mu, 1e-9) : mu * 4.0;
    const double decrease = e - e_trial;
    r.path.swap(trial);
    e = energy.gradient(r.path, grad, &eta);
    if (decrease <= options_.tolerance * std::max(1.0, std::abs(e))) {
      converged = true;
      stop = "energy converged";
      ++iterations;
      break;
    }
  }
  r.energy_after = e;
  r.summary = converged ? SolveSummary::success("cholmod", iterations, stop)
                        : SolveSummary::failure("cholmod", SolveStatus::kApproximate, stop);
  r.summary.iterations = iterations;
  return r;
}

}  // namespace omtscan
