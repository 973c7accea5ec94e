// The paper's OMT assignment objective, its three terms reported separately:
//   compactness = sum_r sum_{T in Omega_r} gamma(T, w_r)
//   approach    = sum_r gamma(R_r, w_r)
//   balance     = sum_r (|Omega_r| - C_r)^2
// with w_r the centroid of Omega_r snapped to the nearest cell reachable from robot r (see
// assignment_geodesics.hpp). A robot with no task has no centroid and adds only C_r^2. Unassigned
// tasks add nothing. A task its robot cannot reach makes the objective infinite.
#pragma once

#include <optional>
#include <vector>

#include "core/grid2d.hpp"
#include "formulations/assignment/assignment.hpp"
#include "formulations/assignment/assignment_geodesics.hpp"
#include "formulations/assignment/assignment_problem.hpp"

namespace omtscan {

struct ObjectiveTerms {
  double compactness = 0.0;
  double approach = 0.0;
  double balance = 0.0;
  std::vector<std::optional<Cell>> centroids;          // per robot; nullopt for an empty set
  std::vector<std::optional<Point2>> centroid_points;  // the same cells' centres, in metres
  std::vector<double> per_robot;  // robot r's share of total(): its three terms summed

  double total() const { return compactness + approach + balance; }
};

/// Evaluates an assignment (which must be a partition, see check_partition; throws
/// InvalidArgument otherwise).
ObjectiveTerms evaluate_objective(const AssignmentGeodesics& geo, const Assignment& a);
/// Same, building the geodesic tables from the problem's oracle.
ObjectiveTerms evaluate_objective(const AssignmentProblem& problem, const Assignment& a);

/// The centroid w_r of one robot's set (nullopt when empty or nothing reachable).
std::optional<Cell> robot_centroid(const AssignmentGeodesics& geo, std::size_t robot,
                                   const std::vector<int>& tasks);

}  // namespace omtscan
