#include "solvers/assignment/assigner.hpp"

#include <fmt/format.h>

#include <string>

#include "solvers/fallback.hpp"

namespace omtscan {

AssignmentResult Assigner::assign(const AssignmentProblem& problem) const {
  if (fallbacks_.empty()) return assign_alone(problem);
  return solver_detail::solve_with_fallbacks<AssignmentResult>(
      fallbacks_.size() + 1, name(),
      [&](std::size_t k) {
        return k == 0 ? assign_alone(problem) : fallbacks_[k - 1]->assign(problem);
      },
      [&](const AssignmentResult& r) { return why_not_acceptable(problem, r); });
}

std::string Assigner::why_not_acceptable(const AssignmentProblem& problem,
                                         const AssignmentResult& result) {
  if (!result.summary.usable()) return result.summary.brief();
  if (!problem.tasks.empty() && result.assignment.assigned_count() == 0)
    return fmt::format("{}: assigned no task", result.summary.backend);
  return {};
}

AssignmentResult Assigner::assign_alone(const AssignmentProblem& problem) const {
  const std::string backend(name());
  if (const std::string e = problem.validate(); !e.empty()) {
    AssignmentResult bad;
    bad.assignment = Assignment::empty(problem.robots.size(), problem.tasks.size());
    bad.summary = SolveSummary::failure(backend, SolveStatus::kInvalidInput, e);
    return bad;
  }
  const AssignmentGeodesics geo(problem);
  AssignmentResult result = solve(geo);
  result.summary.backend = backend;
  if (const std::string e = check_partition(result.assignment, geo.robots(), geo.tasks());
      !e.empty()) {
    // A back-end bug; report it rather than hand a broken partition downstream.
    AssignmentResult broken;
    broken.assignment = Assignment::empty(geo.robots(), geo.tasks());
    broken.objective = evaluate_objective(geo, broken.assignment);
    broken.summary = SolveSummary::failure(backend, SolveStatus::kFailed, "not a partition: " + e);
    return broken;
  }
  result.objective = evaluate_objective(geo, result.assignment);
  return result;
}

}  // namespace omtscan
