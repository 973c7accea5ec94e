#include "solvers/assignment/assigner.hpp"

#include <string>

#include "core/error.hpp"

namespace omtscan {

AssignmentResult Assigner::assign(const AssignmentProblem& problem) const {
  const std::string backend(name());
  try {
    problem.validate();
  } catch (const InvalidArgument& e) {
    AssignmentResult bad;
    bad.assignment = Assignment::empty(problem.robots.size(), problem.tasks.size());
    bad.summary = SolveSummary::failure(backend, SolveStatus::kInvalidInput, e.what());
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
