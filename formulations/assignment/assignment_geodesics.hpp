// The geodesic quantities of one assignment problem, looked up from the problem's GeodesicOracle:
// one distance field per robot (fetched up front) and one per task (fetched on first use). Every
// distance the objective and the back-ends need is then a table look-up:
//   gamma(R_r, T_t) = robot field r at the task's cell,
//   gamma(T_t, w)   = task field t at cell w (the grid graph is undirected, so this equals the
//                     distance from w to the task without a Dijkstra from every centroid).
//
// Centroid snapping (w_r in the objective): the Euclidean mean of the task positions, moved to the
// nearest grid cell (Euclidean distance to the cell centre, ties to the lower cell index) that is
// free and reachable, i.e. has a finite value in a given field (the robot's, for a robot's set).
// A mean that falls inside a wall, or in another room across a wall, therefore lands on the
// closest cell of the robot's own connected free space.
//
// Not thread-safe (the lazy task fields); the oracle itself is.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "core/grid2d.hpp"
#include "formulations/assignment/assignment_problem.hpp"

namespace omtscan {

class AssignmentGeodesics {
 public:
  /// Fetches every robot field. Throws InvalidArgument when problem.geodesic is null.
  explicit AssignmentGeodesics(const AssignmentProblem& problem);

  const AssignmentProblem& problem() const { return *problem_; }
  const GeodesicOracle& oracle() const { return *problem_->geodesic; }
  const GridGeometry& geometry() const { return problem_->geodesic->grid().geometry(); }
  std::size_t robots() const { return robot_fields_.size(); }
  std::size_t tasks() const { return task_cells_.size(); }
  /// The resolved capacities C_r.
  const std::vector<double>& capacities() const { return capacities_; }

  Point2 robot_position(std::size_t r) const { return problem_->robots[r].pose.position(); }
  Point2 task_position(std::size_t t) const { return problem_->tasks[t].view.position(); }
  /// The free cell a robot / task stands on after the oracle's snapping; nullopt when off the map.
  const std::optional<Cell>& robot_cell(std::size_t r) const { return robot_cells_[r]; }
  const std::optional<Cell>& task_cell(std::size_t t) const { return task_cells_[t]; }

  const Grid2D<double>& robot_field(std::size_t r) const { return *robot_fields_[r]; }
  /// Fetched from the oracle on first use (a Dijkstra if the oracle has not cached it yet).
  const Grid2D<double>& task_field(std::size_t t) const;
  /// Fetches every task field now (e.g. before timing a solver).
  void prefetch_task_fields() const;

  /// gamma(R_r, T_t); kUnreachable when the task lies off the robot's connected free space.
  double robot_task(std::size_t r, std::size_t t) const;
  bool reachable(std::size_t r, std::size_t t) const;
  /// gamma(T_t, c) for a grid cell c.
  double task_to_cell(std::size_t t, Cell c) const { return task_field(t)[c]; }
  /// gamma(R_r, c) for a grid cell c.
  double robot_to_cell(std::size_t r, Cell c) const { return robot_field(r)[c]; }

  /// Euclidean mean of the tasks' positions, snapped to the nearest cell where `reach` is finite
  /// (see the file comment). nullopt for an empty set or a field that is infinite everywhere.
  std::optional<Cell> snapped_mean(std::span<const int> tasks, const Grid2D<double>& reach) const;

 private:
  const AssignmentProblem* problem_;
  std::vector<double> capacities_;
  std::vector<std::optional<Cell>> robot_cells_;
  std::vector<std::optional<Cell>> task_cells_;
  std::vector<const Grid2D<double>*> robot_fields_;
  mutable std::vector<const Grid2D<double>*> task_fields_;
};

/// The cell nearest to p (Euclidean, to cell centres; ties to the lower index) with a finite value
/// in `reach`; nullopt when there is none.
std::optional<Cell> nearest_finite_cell(const Grid2D<double>& reach, Point2 p);

}  // namespace omtscan
