#include "solvers/coordination/none_coordinator.hpp"

namespace omtscan {

CoordinationResult NoneCoordinator::solve(const CoordinationProblem& problem) const {
  CoordinationResult r;
  for (const CoordinationRobot& robot : problem.robots) {
    r.trajectories.push_back(robot.trajectory);
    r.order.push_back(robot.id);
  }
  r.summary = SolveSummary::success("none", 0, "trajectories as planned");
  return r;
}

}  // namespace omtscan
