#include "solvers/smoothing/nlopt_smoother.hpp"

#include <fmt/format.h>

#include <nlopt.hpp>

#include "formulations/smoothing/smoothing_energy.hpp"
#include "solvers/smoothing/smoother_common.hpp"

namespace omtscan {

namespace {

struct Context {
  const SmoothingProblem* problem;
  const SmoothingEnergy* energy;
  std::vector<double> bound;
  std::vector<Point2> path, grad;
  int evaluations = 0;

  void load(const double* x) {
    for (std::size_t i = 1; i < path.size(); ++i) path[i] = {x[2 * (i - 1)], x[2 * (i - 1) + 1]};
  }
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto& c = *static_cast<Context*>(data);
  ++c.evaluations;
  c.load(x);
  if (grad == nullptr) return c.energy->value(c.path);
  const double e = c.energy->gradient(c.path, c.grad);
  for (unsigned j = 0; j < n / 2; ++j) {
    grad[2 * j] = c.grad[j + 1].x;
    grad[2 * j + 1] = c.grad[j + 1].y;
  }
  return e;
}

// result[k] = bound - eta(p_{k+1}) <= 0; grad is m x n row-major (dense, as NLopt wants it).
void clearance(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto& c = *static_cast<Context*>(data);
  c.load(x);
  if (grad != nullptr) std::fill(grad, grad + static_cast<std::size_t>(m) * n, 0.0);
  for (unsigned k = 0; k < m; ++k) {
    const FieldSample s = c.problem->eta->sample(c.path[k + 1]);
    result[k] = c.bound[k + 1] - s.value;
    if (grad != nullptr) {
      grad[static_cast<std::size_t>(k) * n + 2 * k] = -s.gradient.x;
      grad[static_cast<std::size_t>(k) * n + 2 * k + 1] = -s.gradient.y;
    }
  }
}

}  // namespace

SmoothingResult NloptSmoother::solve(const SmoothingProblem& problem) const {
  if (auto bad = smoothing_detail::invalid_input(problem, "nlopt")) return std::move(*bad);
  SmoothingResult r;
  r.path = problem.polyline;
  const SmoothingEnergy energy(problem);
  r.energy_before = r.energy_after = energy.value(r.path);
  if (problem.size() <= 1) {
    r.summary = SolveSummary::success("nlopt", 0, "nothing to optimise");
    return r;
  }
  Context ctx{&problem, &energy, clearance_bounds(problem), problem.polyline,
              std::vector<Point2>(problem.size())};
  std::vector<double> x = smoothing_detail::to_variables(problem.polyline);
  const auto n = static_cast<unsigned>(x.size());
  const nlopt::algorithm alg = options_.algorithm == NloptAlgorithm::kMma     ? nlopt::LD_MMA
                               : options_.algorithm == NloptAlgorithm::kSlsqp ? nlopt::LD_SLSQP
                                                                              : nlopt::LD_LBFGS;
  SolveStatus status = SolveStatus::kSuccess;
  std::string what;
  try {
    nlopt::opt opt(alg, n);
    opt.set_min_objective(objective, &ctx);
    opt.set_ftol_rel(options_.tolerance);
    opt.set_maxeval(options_.max_evaluations);
    // NLopt's default L-BFGS memory is ~1.3M / n vectors (thousands here), which makes every
    // iteration cost O(n * memory); a short history is the usual choice and far faster.
    opt.set_vector_storage(static_cast<unsigned>(options_.memory));
    if (alg != nlopt::LD_LBFGS) {
      opt.add_inequality_mconstraint(clearance, &ctx, std::vector<double>(n / 2, 1e-8));
    }
    double f = 0.0;
    const nlopt::result res = opt.optimize(x, f);
    status = res == nlopt::MAXEVAL_REACHED || res == nlopt::MAXTIME_REACHED
                 ? SolveStatus::kApproximate
                 : SolveStatus::kSuccess;
    what = fmt::format("NLopt {} result {}", opt.get_algorithm_name(), static_cast<int>(res));
  } catch (const nlopt::roundoff_limited&) {
    // x holds the best point found; L-BFGS often ends this way on the kinks of bilinear eta.
    status = SolveStatus::kApproximate;
    what = "NLopt: roundoff limited";
  } catch (const std::exception& e) {
    r.summary =
        SolveSummary::failure("nlopt", SolveStatus::kFailed, std::string("NLopt: ") + e.what());
    return r;
  }
  smoothing_detail::from_variables(x, r.path);
  r.energy_after = energy.value(r.path);
  r.summary = status == SolveStatus::kSuccess
                  ? SolveSummary::success("nlopt", ctx.evaluations, what)
                  : SolveSummary::failure("nlopt", status, what);
  r.summary.iterations = ctx.evaluations;
  return r;
}

}  // namespace omtscan
