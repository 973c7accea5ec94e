#include "solvers/smoothing/smoother_common.hpp"

#include <algorithm>
#include <cmath>

namespace omtscan::smoothing_detail {

std::vector<double> to_variables(std::span<const Point2> path) {
  std::vector<double> x;
  x.reserve(path.empty() ? 0 : 2 * (path.size() - 1));
  for (std::size_t i = 1; i < path.size(); ++i) {
    x.push_back(path[i].x);
    x.push_back(path[i].y);
  }
  return x;
}

void from_variables(std::span<const double> x, std::vector<Point2>& path) {
  for (std::size_t i = 1; i < path.size(); ++i) path[i] = {x[2 * (i - 1)], x[2 * (i - 1) + 1]};
}

std::optional<SmoothingResult> invalid_input(const SmoothingProblem& problem,
                                             const std::string& backend) {
  if (const std::string e = problem.validate(); !e.empty()) {
    SmoothingResult r;
    r.summary = SolveSummary::failure(backend, SolveStatus::kInvalidInput, e);
    return r;
  }
  return std::nullopt;
}

bool project_clearance(const SmoothingProblem& problem, std::span<const double> bound,
                       std::vector<Point2>& path, std::vector<double>* eta_out) {
  const DistanceField& eta = *problem.eta;
  const double max_step = 0.5 * eta.grid().resolution();
  if (eta_out) {
    eta_out->resize(path.size());
    if (!path.empty()) (*eta_out)[0] = std::max(eta.value(path[0]), problem.eta_floor);
  }
  bool moved = false;
  for (std::size_t i = 1; i < path.size(); ++i) {
    FieldSample s = eta.sample(path[i]);
    for (int k = 0; k < 4; ++k) {
      const double deficit = bound[i] - s.value;
      const double g2 = s.gradient.squared_norm();
      if (deficit <= 0.0 || g2 < 1e-12) break;
      Point2 step = s.gradient * (deficit / g2);
      const double len = step.norm();
      if (len > max_step) step = step * (max_step / len);
      path[i] += step;
      s = eta.sample(path[i]);
      moved = true;
    }
    if (eta_out) (*eta_out)[i] = std::max(s.value, problem.eta_floor);
  }
  return moved;
}

}  // namespace omtscan::smoothing_detail
