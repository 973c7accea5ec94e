// greedy (GRD baseline): each step gives every robot one target. Within a step, over all pairs of
// a robot still without a target this step and a free task it can reach, the pair with the best
// importance per geodesic distance wins, until every robot has one or no pair is left. A robot's
// later steps measure from its previous target. Distances are floored at one grid cell so a task
// under the robot does not divide by zero; ties go to the lower robot, then task index.
#pragma once

#include "solvers/assignment/assigner.hpp"

namespace omtscan {

struct GreedyOptions {
  int targets = 1;  // steps, i.e. targets per robot
};

class GreedyAssigner final : public Assigner {
 public:
  explicit GreedyAssigner(GreedyOptions options = {});
  std::string_view name() const override { return "greedy"; }

 protected:
  AssignmentResult solve(const AssignmentGeodesics& geo) const override;

 private:
  GreedyOptions options_;
};

}  // namespace omtscan
