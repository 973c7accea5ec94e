#include "solvers/smoothing/none_smoother.hpp"

#include "formulations/smoothing/smoothing_energy.hpp"
#include "solvers/smoothing/smoother_common.hpp"

namespace omtscan {

SmoothingResult NoneSmoother::solve(const SmoothingProblem& problem) const {
  if (auto bad = smoothing_detail::invalid_input(problem, "none")) return std::move(*bad);
  SmoothingResult r;
  r.path = problem.polyline;
  r.energy_before = r.energy_after = SmoothingEnergy(problem).value(r.path);
  r.summary = SolveSummary::success("none", 0, "raw route");
  return r;
}

}  // namespace omtscan
