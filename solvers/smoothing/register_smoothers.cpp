// Every smoother back-end is registered here, explicitly, in one place, with its fallback chain:
// with `fallback: true` (the default) a failed solve falls back ipopt -> cholmod -> none (nlopt ->
// cholmod -> none, cholmod -> none), the fallbacks with their default parameters, recorded in the
// summary. Whatever the back-end, Smoother::smooth() returns a path that never enters cells closer
// than the clearance to an obstacle.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "solvers/registries.hpp"
#include "solvers/smoothing/cholmod_smoother.hpp"
#include "solvers/smoothing/ipopt_smoother.hpp"
#include "solvers/smoothing/nlopt_smoother.hpp"
#include "solvers/smoothing/none_smoother.hpp"
#include "solvers/smoothing/smoother.hpp"

namespace omtscan {

namespace {

using P = ParamSpec;

P fallback_param(const char* chain) {
  return P::boolean("fallback", true,
                    std::string("on failure fall back to ") + chain + " (recorded in the summary)");
}

P yaw_param() {
  return P::text("yaw_interpolation", "hermite", {"hermite", "linear"},
                 "camera yaw between task samples: Hermite (Catmull-Rom) or linear in time");
}

/// The back-end with the yaw interpolation its parameters ask for.
std::unique_ptr<Smoother> with_yaw(std::unique_ptr<Smoother> smoother, const ParamSet& p) {
  smoother->set_yaw_interpolation(
      yaw_interpolation_names().parse(p.get_string("yaw_interpolation")));
  return smoother;
}

const char* nlopt_algorithm_name(NloptAlgorithm a) {
  return a == NloptAlgorithm::kMma ? "mma" : a == NloptAlgorithm::kSlsqp ? "slsqp" : "lbfgs";
}

FallbackChain fallback_chain(std::vector<std::string> backends) {
  return {std::move(backends), "fallback"};
}

}  // namespace

const Registry<Smoother>& smoother_registry() {
  static const Registry<Smoother> registry = [] {
    Registry<Smoother> r("smoother", "path optimisation of a route");
    // Every default is the one of the back-end's options struct (tests/smoothing check it).
    const IpoptSmootherOptions ipopt;
    const NloptSmootherOptions nlopt;
    const CholmodSmootherOptions cholmod;
    r.add(
        {"ipopt",
         "Ipopt interior point on the smoothing energy, exact sparse Hessian, clearance "
         "constraints",
         {fallback_param("cholmod, then none"), yaw_param(),
          P::integer("max_iterations", ipopt.max_iterations, 1, 100000,
                     "Ipopt iteration cap (no wall-clock limit)"),
          P::real("tolerance", ipopt.tolerance, 1e-14, 1.0, "Ipopt convergence tolerance (tol)"),
          P::boolean("clearance_constraints", ipopt.clearance_constraints,
                     "constrain eta(p_i) >= robot radius + margin"),
          P::text("mu_strategy", ipopt.adaptive_mu ? "adaptive" : "monotone",
                  {"adaptive", "monotone"}, "Ipopt barrier parameter update"),
          P::real("mu_init", ipopt.mu_init, 1e-12, 1e3,
                  "Ipopt initial barrier parameter (monotone only)"),
          P::text("warm_start", ipopt.warm_start == IpoptWarmStart::kRoute ? "route" : "cholmod",
                  {"cholmod", "route"},
                  "start from the route after cholmod_iterations Gauss-Newton steps, or from the "
                  "raw route"),
          P::integer("cholmod_iterations", ipopt.cholmod_iterations, 1, 100000,
                     "at most this many Gauss-Newton steps of the cholmod warm start"),
          P::integer("stall_iterations", ipopt.stall_iterations, 0, 100000,
                     "stop when the best energy improved by less than stall_tolerance over this "
                     "many iterations (0: never)"),
          P::real("stall_tolerance", ipopt.stall_tolerance, 0.0, 1.0,
                  "relative energy improvement that counts as progress"),
          P::text("polish", ipopt.polish == IpoptPolish::kAlways ? "always" : "unfinished",
                  {"unfinished", "always"},
                  "after the cholmod warm start, run Ipopt on every problem, or only where the "
                  "warm start did not converge or is outside the clearance bounds"),
          P::real("accept_tolerance", ipopt.accept_tolerance, 0.0, 0.05,
                  "m: with polish unfinished, a converged warm start no more than this below "
                  "every clearance bound is returned as is")}},
        [](const ParamSet& p) {
          IpoptSmootherOptions o;
          o.max_iterations = static_cast<int>(p.get_int("max_iterations"));
          o.tolerance = p.get_double("tolerance");
          o.clearance_constraints = p.get_bool("clearance_constraints");
          o.adaptive_mu = p.get_string("mu_strategy") == "adaptive";
          o.mu_init = p.get_double("mu_init");
          o.warm_start = p.get_string("warm_start") == "route" ? IpoptWarmStart::kRoute
                                                               : IpoptWarmStart::kCholmod;
          o.cholmod_iterations = static_cast<int>(p.get_int("cholmod_iterations"));
          o.stall_iterations = static_cast<int>(p.get_int("stall_iterations"));
          o.stall_tolerance = p.get_double("stall_tolerance");
          o.polish =
              p.get_string("polish") == "always" ? IpoptPolish::kAlways : IpoptPolish::kUnfinished;
          o.accept_tolerance = p.get_double("accept_tolerance");
          return with_yaw(std::make_unique<IpoptSmoother>(o), p);
        },
        fallback_chain({"cholmod", "none"}));
    r.add(
        {"nlopt",
         "NLopt: L-BFGS on the energy, or MMA / SLSQP with clearance constraints",
         {fallback_param("cholmod, then none"), yaw_param(),
          P::text("algorithm", nlopt_algorithm_name(nlopt.algorithm), {"lbfgs", "mma", "slsqp"},
                  "lbfgs: unconstrained; mma, slsqp: with the clearance constraints"),
          P::integer("max_evaluations", nlopt.max_evaluations, 1, 10000000,
                     "cap on energy evaluations"),
          P::real("tolerance", nlopt.tolerance, 0.0, 1.0,
                  "relative energy change to stop at (ftol_rel)"),
          P::integer("memory", nlopt.memory, 1, 1000, "L-BFGS / MMA / SLSQP vector storage")}},
        [](const ParamSet& p) {
          NloptSmootherOptions o;
          const std::string& a = p.get_string("algorithm");
          o.algorithm = a == "mma"     ? NloptAlgorithm::kMma
                        : a == "slsqp" ? NloptAlgorithm::kSlsqp
                                       : NloptAlgorithm::kLbfgs;
          o.max_evaluations = static_cast<int>(p.get_int("max_evaluations"));
          o.tolerance = p.get_double("tolerance");
          o.memory = static_cast<int>(p.get_int("memory"));
          return with_yaw(std::make_unique<NloptSmoother>(o), p);
        },
        fallback_chain({"cholmod", "none"}));
    r.add(
        {"cholmod",
         "Gauss-Newton with frozen 1/(eta+eta) weights, CHOLMOD sparse Cholesky, clearance by "
         "projection",
         {fallback_param("none"), yaw_param(),
          P::integer("max_iterations", cholmod.max_iterations, 1, 100000,
                     "Gauss-Newton iteration cap"),
          P::real("tolerance", cholmod.tolerance, 0.0, 1.0,
                  "stop when an iteration lowers the energy by less than this (relative)"),
          P::boolean("project", cholmod.project,
                     "project samples to eta(p_i) >= robot radius + margin"),
          P::boolean("kink_curvature", cholmod.kink_curvature,
                     "add eta's concavity across the bilinear kinks to the Gauss-Newton metric")}},
        [](const ParamSet& p) {
          CholmodSmootherOptions o;
          o.max_iterations = static_cast<int>(p.get_int("max_iterations"));
          o.tolerance = p.get_double("tolerance");
          o.project = p.get_bool("project");
          o.kink_curvature = p.get_bool("kink_curvature");
          return with_yaw(std::make_unique<CholmodSmoother>(o), p);
        },
        fallback_chain({"none"}));
    r.add({"none", "NoPO ablation: the raw route; the camera turns in place at each task", {}},
          [](const ParamSet&) {
            auto none = std::make_unique<NoneSmoother>();
            none->set_yaw_interpolation(YawInterpolation::kTurnInPlace);
            return none;
          });
    return r;
  }();
  return registry;
}

}  // namespace omtscan
