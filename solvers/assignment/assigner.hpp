// The assigner family: splits the task views among the robots (DESIGN.md section 5, "OMT
// assignment"). Back-ends are created by name from assigner_registry() (solvers/registries.hpp).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/solve_status.hpp"
#include "formulations/assignment/assignment.hpp"
#include "formulations/assignment/assignment_geodesics.hpp"
#include "formulations/assignment/assignment_problem.hpp"
#include "formulations/assignment/objective.hpp"

namespace omtscan {

struct AssignmentResult {
  /// Always a partition of the tasks (all unassigned when the problem is invalid).
  Assignment assignment;
  /// The OMT objective of `assignment` (formulations/assignment/objective.hpp).
  ObjectiveTerms objective;
  /// The objective after each iteration of iterative back-ends (empty for one-shot ones).
  std::vector<double> objective_history;
  /// True when the back-end guarantees |Omega_r| <= capacity_limit(C_r) for this result (the
  /// contract tests check every result that claims it).
  bool respects_capacities = false;
  /// min_cost_flow: the optimum of the linear transportation problem it solved last (the cost of
  /// the assignment it returned under that problem's costs), for optimality-gap reporting.
  std::optional<double> linear_optimum;
  /// Status, back-end name, iterations (time_s is left to the caller, who owns the clock).
  SolveSummary summary;
};

class Assigner {
 public:
  virtual ~Assigner() = default;
  virtual std::string_view name() const = 0;

  /// Validates the problem, solves, checks that the result is a partition (else kFailed, "not a
  /// partition: ...") and evaluates its objective. Never throws for a bad problem: returns status
  /// kInvalidInput with validate()'s message. With fallbacks attached, a result that is not usable,
  /// or that assigns no task of a problem with tasks, passes to the next fallback (each run the
  /// same way); the result taken records it (summary.fallback_from, summary.message).
  AssignmentResult assign(const AssignmentProblem& problem) const;

  /// The fallbacks assign() tries, in order (Registry::create_with_fallbacks attaches the declared
  /// ones); none by default.
  void set_fallbacks(std::vector<std::unique_ptr<Assigner>> chain) {
    fallbacks_ = std::move(chain);
  }

  /// Why a result of `problem` is not acceptable ("" when it is): not usable, or no task assigned
  /// although the problem has tasks.
  static std::string why_not_acceptable(const AssignmentProblem& problem,
                                        const AssignmentResult& result);

 protected:
  /// The back-end proper: fills assignment, history, flags and the status / message /
  /// iterations of the summary. The problem is valid here.
  virtual AssignmentResult solve(const AssignmentGeodesics& geo) const = 0;

 private:
  AssignmentResult assign_alone(const AssignmentProblem& problem) const;

  std::vector<std::unique_ptr<Assigner>> fallbacks_;
};

}  // namespace omtscan
