// Every declared default of every smoother equals the field of its options struct.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "solvers/registries.hpp"
#include "solvers/smoothing/cholmod_smoother.hpp"
#include "solvers/smoothing/ipopt_smoother.hpp"
#include "solvers/smoothing/nlopt_smoother.hpp"
#include "solvers/smoothing/none_smoother.hpp"
#include "tests/support/backend_defaults.hpp"

namespace omtscan {
namespace {

std::int64_t i(int v) {
  return v;
}

TEST(SmootherDefaults, EveryDeclaredDefaultIsTheOptionsDefault) {
  const IpoptSmootherOptions ipopt;
  const NloptSmootherOptions nlopt;
  const CholmodSmootherOptions cholmod;
  // The yaw interpolation is the Smoother base class's default.
  const std::string yaw = yaw_interpolation_names().name(NoneSmoother().yaw_interpolation());
  const char* algorithm = nlopt.algorithm == NloptAlgorithm::kMma     ? "mma"
                          : nlopt.algorithm == NloptAlgorithm::kSlsqp ? "slsqp"
                                                                      : "lbfgs";
  const test::OptionDefaults options{
      {"ipopt",
       {{"yaw_interpolation", yaw},
        {"max_iterations", i(ipopt.max_iterations)},
        {"tolerance", ipopt.tolerance},
        {"clearance_constraints", ipopt.clearance_constraints},
        {"mu_strategy", std::string(ipopt.adaptive_mu ? "adaptive" : "monotone")},
        {"mu_init", ipopt.mu_init},
        {"warm_start",
         std::string(ipopt.warm_start == IpoptWarmStart::kRoute ? "route" : "cholmod")},
        {"cholmod_iterations", i(ipopt.cholmod_iterations)},
        {"stall_iterations", i(ipopt.stall_iterations)},
        {"stall_tolerance", ipopt.stall_tolerance},
        {"polish", std::string(ipopt.polish == IpoptPolish::kAlways ? "always" : "unfinished")},
        {"accept_tolerance", ipopt.accept_tolerance}}},
      {"nlopt",
       {{"yaw_interpolation", yaw},
        {"algorithm", std::string(algorithm)},
        {"max_evaluations", i(nlopt.max_evaluations)},
        {"tolerance", nlopt.tolerance},
        {"memory", i(nlopt.memory)}}},
      {"cholmod",
       {{"yaw_interpolation", yaw},
        {"max_iterations", i(cholmod.max_iterations)},
        {"tolerance", cholmod.tolerance},
        {"project", cholmod.project},
        {"kink_curvature", cholmod.kink_curvature}}},
      {"none", {}},
  };
  // `fallback` switches the declared chain; it configures no options field.
  test::ExpectDefaultsMatchOptions(smoother_registry().info(), options, {"fallback"});
}

}  // namespace
}  // namespace omtscan
