#include "solvers/smoothing/ipopt_smoother.hpp"

#include <fmt/format.h>

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>
#include <limits>
#include <mutex>
#include <optional>

#include "formulations/smoothing/smoothing_energy.hpp"
#include "solvers/smoothing/cholmod_smoother.hpp"
#include "solvers/smoothing/smoother_common.hpp"

namespace omtscan {

namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr Number kInfinity = 1e20;  // beyond Ipopt's nlp_{lower,upper}_bound_inf (1e19)

// Variables: samples 1 .. N-1 as (x, y) pairs; variable 2(i-1) + c is coordinate c of sample i.
// Constraints: g_{i-1} = eta(p_i) >= bound[i] for i = 1 .. N-1.
class SmoothingNlp final : public Ipopt::TNLP {
 public:
  SmoothingNlp(const SmoothingProblem& problem, std::vector<Point2> start, bool constraints,
               int stall_iterations, double stall_tolerance)
      : problem_(problem),
        energy_(problem),
        n_samples_(problem.size()),
        constraints_(constraints),
        stall_iterations_(stall_iterations),
        stall_tolerance_(stall_tolerance),
        bound_(clearance_bounds(problem)),
        start_(std::move(start)),
        path_(problem.polyline),
        grad_(problem.size()) {
    // The raw route is feasible (bounds never exceed its own eta): the first best point.
    best_path_ = problem.polyline;
    best_energy_ = energy_.value(best_path_);
    if (feasible(start_)) {
      const double e = energy_.value(start_);
      if (e < best_energy_) best_energy_ = e, best_path_ = start_;
    }
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    const Index free = static_cast<Index>(n_samples_ - 1);
    n = 2 * free;
    m = constraints_ ? free : 0;
    nnz_jac_g = 2 * m;
    nnz_h_lag =
        3 * free + 4 * (free - 1);  // lower triangles of diagonal blocks + off-diagonal blocks
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index j = 0; j < n; ++j) {
      x_l[j] = -kInfinity;
      x_u[j] = kInfinity;
    }
    for (Index k = 0; k < m; ++k) {
      g_l[k] = bound_[static_cast<std::size_t>(k) + 1];
      g_u[k] = kInfinity;
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (!init_x || init_z || init_lambda) return false;  // only the primal warm start: the route
    const std::vector<double> x0 = smoothing_detail::to_variables(start_);
    std::copy(x0.begin(), x0.end(), x);
    (void)n;
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    load(x);
    obj_value = energy_.value(path_);
    // Ipopt returns its last iterate, but on the kinks of bilinear eta it can wander away from
    // the best point it visited: remember the best feasible one.
    if (obj_value < best_energy_ && feasible(path_)) {
      best_energy_ = obj_value;
      best_path_ = path_;
    }
    return std::isfinite(obj_value);
  }

  // Stops (User_Requested_Stop) once the best feasible energy has not improved by more than
  // stall_tolerance (relative) for stall_iterations iterations: the gradient of a C0-gradient
  // energy need not vanish at its minimum, so Ipopt's own KKT test may never fire.
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    if (best_energy_ < reference_energy_ * (1.0 - stall_tolerance_)) {
      reference_energy_ = best_energy_;
      reference_iteration_ = iter;
    }
    stalled_ = stall_iterations_ > 0 && iter - reference_iteration_ >= stall_iterations_;
    return !stalled_;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    load(x);
    energy_.gradient(path_, grad_);
    for (Index j = 0; j < n / 2; ++j) {
      grad_f[2 * j] = grad_[static_cast<std::size_t>(j) + 1].x;
      grad_f[2 * j + 1] = grad_[static_cast<std::size_t>(j) + 1].y;
    }
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    load(x);
    for (Index k = 0; k < m; ++k)
      g[k] = problem_.eta->value(path_[static_cast<std::size_t>(k) + 1]);
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index m, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values == nullptr) {
      for (Index k = 0; k < m; ++k) {
        iRow[2 * k] = iRow[2 * k + 1] = k;
        jCol[2 * k] = 2 * k;
        jCol[2 * k + 1] = 2 * k + 1;
      }
      return true;
    }
    load(x);
    for (Index k = 0; k < m; ++k) {
      const FieldSample s = problem_.eta->sample(path_[static_cast<std::size_t>(k) + 1]);
      values[2 * k] = s.gradient.x;
      values[2 * k + 1] = s.gradient.y;
    }
    return true;
  }

  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index m, const Number* lambda, bool,
              Index nele_hess, Index* iRow, Index* jCol, Number* values) override {
    const Index free = static_cast<Index>(n_samples_ - 1);
    if (values == nullptr) {
      Index e = 0;
      for (Index k = 0; k < free; ++k) {
        // Diagonal block of sample k + 1 (lower triangle), then its coupling to sample k + 2.
        iRow[e] = 2 * k, jCol[e++] = 2 * k;
        iRow[e] = 2 * k + 1, jCol[e++] = 2 * k;
        iRow[e] = 2 * k + 1, jCol[e++] = 2 * k + 1;
        if (k + 1 < free) {
          for (Index r = 0; r < 2; ++r) {
            for (Index c = 0; c < 2; ++c) iRow[e] = 2 * k + 2 + r, jCol[e++] = 2 * k + c;
          }
        }
      }
      return e == nele_hess;
    }
    load(x);
    energy_.hessian(path_, hess_);
    Index e = 0;
    for (Index k = 0; k < free; ++k) {
      const std::size_t i = static_cast<std::size_t>(k) + 1;
      const Mat2& d = hess_.diagonal[i];
      double cxy = 0.0;  // constraint curvature: only d2 eta / dx dy of the bilinear patch
      if (m > 0 && lambda != nullptr) cxy = lambda[k] * problem_.eta->sample(path_[i]).d2_dxdy;
      values[e++] = obj_factor * d.m[0][0];
      values[e++] = obj_factor * d.m[1][0] + cxy;
      values[e++] = obj_factor * d.m[1][1];
      if (k + 1 < free) {
        // Row: sample i + 1's coordinate r; column: sample i's coordinate c -> upper[i] transposed.
        const Mat2& u = hess_.upper[i];
        for (int r = 0; r < 2; ++r) {
          for (int c = 0; c < 2; ++c) values[e++] = obj_factor * u.m[c][r];
        }
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    if (x != nullptr && n == static_cast<Index>(2 * (n_samples_ - 1))) {
      load(x);
      if (obj_value < best_energy_ && feasible(path_)) {
        best_energy_ = obj_value;
        best_path_ = path_;
      }
    }
  }

  Ipopt::SolverReturn status() const { return status_; }
  bool stalled() const { return stalled_; }
  /// The best feasible point visited (the raw route at worst).
  const std::vector<Point2>& solution() const { return best_path_; }

 private:
  bool feasible(const std::vector<Point2>& path) const {
    if (!constraints_) return true;
    for (std::size_t i = 1; i < n_samples_; ++i) {
      if (problem_.eta->value(path[i]) < bound_[i] - 1e-9) return false;
    }
    return true;
  }

  void load(const Number* x) {
    for (std::size_t i = 1; i < n_samples_; ++i) path_[i] = {x[2 * (i - 1)], x[2 * (i - 1) + 1]};
  }

  const SmoothingProblem& problem_;
  SmoothingEnergy energy_;
  std::size_t n_samples_;
  bool constraints_;
  int stall_iterations_;
  double stall_tolerance_;
  std::vector<double> bound_;
  std::vector<Point2> start_, path_, grad_, best_path_;
  PathHessian hess_;
  double best_energy_ = 0.0;
  double reference_energy_ = std::numeric_limits<double>::infinity();
  Index reference_iteration_ = 0;
  bool stalled_ = false;
  Ipopt::SolverReturn status_ = Ipopt::UNASSIGNED;
};

SolveStatus status_of(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      return SolveStatus::kSuccess;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Search_Direction_Becomes_Too_Small:
    case Ipopt::Feasible_Point_Found:
      return SolveStatus::kApproximate;
    case Ipopt::Infeasible_Problem_Detected:
      return SolveStatus::kNoSolution;
    default:
      return SolveStatus::kFailed;
  }
}

const char* status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "solve succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "solved to acceptable level";
    case Ipopt::Infeasible_Problem_Detected:
      return "infeasible problem detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "search direction becomes too small";
    case Ipopt::Diverging_Iterates:
      return "diverging iterates";
    case Ipopt::User_Requested_Stop:
      return "user requested stop";
    case Ipopt::Feasible_Point_Found:
      return "feasible point found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "maximum iterations exceeded";
    case Ipopt::Restoration_Failed:
      return "restoration failed";
    case Ipopt::Error_In_Step_Computation:
      return "error in step computation";
    case Ipopt::Invalid_Number_Detected:
      return "invalid number detected";
    default:
      return "error";
  }
}

// True when no free sample's clearance is more than `tolerance` below its bound.
bool within_bounds(const SmoothingProblem& problem, const std::vector<Point2>& path,
                   double tolerance) {
  const std::vector<double> bound = clearance_bounds(problem);
  for (std::size_t i = 1; i < path.size(); ++i)
    if (problem.eta->value(path[i]) < bound[i] - tolerance) return false;
  return true;
}

// MUMPS as built into Debian's Ipopt 3.11 is not re-entrant: one solve at a time per process.
std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

SmoothingResult IpoptSmoother::solve(const SmoothingProblem& problem) const {
  if (auto bad = smoothing_detail::invalid_input(problem, "ipopt")) return std::move(*bad);
  SmoothingResult r;
  r.path = problem.polyline;
  r.energy_before = r.energy_after = SmoothingEnergy(problem).value(r.path);
  if (problem.size() <= 1) {
    r.summary = SolveSummary::success("ipopt", 0, "nothing to optimise");
    return r;
  }
  std::vector<Point2> start = problem.polyline;
  std::string start_note = "from the route";
  bool near_minimum = false;                  // started from the cholmod pass
  std::optional<SmoothingResult> unfinished;  // a warm start within the bounds, not converged
  if (options_.warm_start == IpoptWarmStart::kCholmod) {
    // A few frozen-weight Gauss-Newton steps bring the start near the minimum; Ipopt then only
    // polishes it under the clearance constraints.
    CholmodSmootherOptions pre;
    pre.max_iterations = options_.cholmod_iterations;
    const SmoothingResult gn = CholmodSmoother(pre).smooth_unchecked(problem);
    if (gn.summary.usable() && gn.path.size() == start.size()) {
      const bool in_bounds = options_.polish == IpoptPolish::kUnfinished &&
                             (!options_.clearance_constraints ||
                              within_bounds(problem, gn.path, options_.accept_tolerance));
      if (in_bounds && gn.summary.status == SolveStatus::kSuccess) {
        r.path = gn.path;
        r.energy_after = gn.energy_after;
        r.summary = SolveSummary::success(
            "ipopt", 0,
            fmt::format("the cholmod warm start converged in {} iterations within the clearance "
                        "bounds: no Ipopt polish",
                        gn.summary.iterations));
        return r;
      }
      start = gn.path;
      start_note = fmt::format("from {} cholmod iterations", gn.summary.iterations);
      near_minimum = true;
      // Ipopt only starts from a point feasible to 1e-9: from one a hair outside a bound it
      // returned a rougher path than its start (measured), which is kept only if it is better.
      if (in_bounds) unfinished = gn;
    }
  }
  Ipopt::ApplicationReturnStatus status;
  int iterations = 0;
  bool stalled = false;
  {
    // One application for the process, made once: building one registers every Ipopt option
    // (about a third of a short solve). Every option this back-end uses is set on each solve, so
    // no solve sees another's settings. The application keeps the last problem until the next
    // solve, and Ipopt's reference counts are not atomic: the problem is made, read and let go
    // only under the lock.
    std::lock_guard lock(ipopt_mutex());
    auto* nlp = new SmoothingNlp(problem, std::move(start), options_.clearance_constraints,
                                 options_.stall_iterations, options_.stall_tolerance);
    const Ipopt::SmartPtr<Ipopt::TNLP> tnlp = nlp;  // owns nlp (with the application)
    static Ipopt::IpoptApplication* const app = [] {
      Ipopt::SmartPtr<Ipopt::IpoptApplication> made = IpoptApplicationFactory();
      Ipopt::IpoptApplication* raw = Ipopt::GetRawPtr(made);
      raw->AddRef(nullptr);  // kept for the process's life (no destruction-order questions)
      made->Options()->SetIntegerValue("print_level", 0);
      made->Options()->SetStringValue("sb", "yes");                           // no banner
      return made->Initialize("") == Ipopt::Solve_Succeeded ? raw : nullptr;  // "": no file
    }();
    if (!app) {
      r.summary =
          SolveSummary::failure("ipopt", SolveStatus::kFailed, "Ipopt failed to initialise");
      return r;
    }
    Ipopt::OptionsList& o = *app->Options();
    o.SetIntegerValue("max_iter", options_.max_iterations);
    o.SetNumericValue("tol", options_.tolerance);
    o.SetStringValue("hessian_approximation", "exact");
    o.SetStringValue("mu_strategy", options_.adaptive_mu ? "adaptive" : "monotone");
    // The first barrier parameter counts only for the monotone strategy (the adaptive one picks
    // its own); below Ipopt's 0.1 it keeps a warm-started iterate near its start.
    o.SetNumericValue("mu_init", options_.adaptive_mu ? 0.1 : options_.mu_init);
    // From the cholmod warm start (a near-minimum, constraints barely active) skip the
    // least-squares multiplier estimate: one KKT factorisation less per solve, half the cost of
    // a one-iteration solve here; the multipliers start at zero. From the raw route it pays off
    // (Ipopt's default 1000).
    o.SetNumericValue("constr_mult_init_max", near_minimum ? 0.0 : 1000.0);
    // MUMPS defaults tuned for big systems: 1000 % extra workspace (allocated per factorisation)
    // and an automatic ordering; the KKT system of a path is banded, AMD suffices.
    o.SetIntegerValue("mumps_mem_percent", 5);
    o.SetIntegerValue("mumps_pivot_order", 0);
    status = app->OptimizeTNLP(tnlp);
    iterations = Ipopt::IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : 0;
    stalled = nlp->stalled();
    r.path = nlp->solution();
  }
  SolveStatus s = status_of(status);
  std::string what = fmt::format("Ipopt: {} ({})", status_name(status), start_note);
  if (status == Ipopt::User_Requested_Stop && stalled) {
    s = SolveStatus::kSuccess;
    what = fmt::format("Ipopt: energy stalled for {} iterations ({})", options_.stall_iterations,
                       start_note);
  }
  r.energy_after = SmoothingEnergy(problem).value(r.path);
  if (unfinished && (!usable(s) || unfinished->energy_after < r.energy_after)) {
    r.path = std::move(unfinished->path);
    r.energy_after = unfinished->energy_after;
    s = SolveStatus::kApproximate;
    what =
        fmt::format("the cholmod warm start ({}), not converged, kept: Ipopt ({}) ended above it",
                    unfinished->summary.message, what);
  }
  r.summary = s == SolveStatus::kSuccess ? SolveSummary::success("ipopt", iterations, what)
                                         : SolveSummary::failure("ipopt", s, what);
  r.summary.iterations = iterations;
  return r;
}

}  // namespace omtscan
