// Reusable invariant checkers for assignment results (contract and behaviour tests). They use the
// problem's oracle and capacities directly, independent of the back-ends' own bookkeeping.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "formulations/assignment/assignment.hpp"
#include "formulations/assignment/assignment_problem.hpp"
#include "formulations/assignment/objective.hpp"
#include "solvers/assignment/assigner.hpp"

namespace omtscan::test {

/// Every task exactly once over the robots' sets and the unassigned list; sets sorted.
inline void ExpectValidPartition(const AssignmentProblem& p, const AssignmentResult& r) {
  const std::string e = check_partition(r.assignment, p.robots.size(), p.tasks.size());
  EXPECT_TRUE(e.empty()) << r.summary.brief() << ": " << e;
  for (const auto& set : r.assignment.tasks_of_robot) {
    EXPECT_TRUE(std::is_sorted(set.begin(), set.end())) << r.summary.brief();
  }
}

/// |Omega_r| <= ceil(C_r) for every robot.
inline void ExpectWithinCapacities(const AssignmentProblem& p, const AssignmentResult& r) {
  const std::vector<double> caps = p.resolved_capacities();
  for (std::size_t i = 0; i < p.robots.size() && i < r.assignment.tasks_of_robot.size(); ++i) {
    EXPECT_LE(static_cast<int>(r.assignment.tasks_of_robot[i].size()), capacity_limit(caps[i]))
        << r.summary.brief() << ": robot " << i << " has capacity " << caps[i];
  }
}

/// No robot holds a task it cannot reach (oracle distance infinite).
inline void ExpectOnlyReachable(const AssignmentProblem& p, const AssignmentResult& r) {
  for (std::size_t i = 0; i < r.assignment.tasks_of_robot.size(); ++i) {
    for (int t : r.assignment.tasks_of_robot[i]) {
      EXPECT_TRUE(std::isfinite(p.geodesic->distance(
          p.robots[i].pose.position(), p.tasks[static_cast<std::size_t>(t)].view.position())))
          << r.summary.brief() << ": robot " << i << " got unreachable task " << t;
    }
  }
}

/// The full contract for a valid problem: usable status, partition, reachability, capacities
/// where claimed, and an objective equal to a fresh evaluation.
inline void ExpectValidAssignment(const AssignmentProblem& p, const AssignmentResult& r) {
  EXPECT_TRUE(r.summary.usable()) << r.summary.brief();
  ExpectValidPartition(p, r);
  ExpectOnlyReachable(p, r);
  if (r.respects_capacities) ExpectWithinCapacities(p, r);
  if (check_partition(r.assignment, p.robots.size(), p.tasks.size()).empty()) {
    const ObjectiveTerms o = evaluate_objective(p, r.assignment);
    EXPECT_DOUBLE_EQ(o.total(), r.objective.total()) << r.summary.brief();
    EXPECT_DOUBLE_EQ(o.balance, r.objective.balance) << r.summary.brief();
  }
}

}  // namespace omtscan::test
