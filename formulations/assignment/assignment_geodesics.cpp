#include "formulations/assignment/assignment_geodesics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace omtscan {

AssignmentGeodesics::AssignmentGeodesics(const AssignmentProblem& problem) : problem_(&problem) {
  if (problem.geodesic == nullptr)
    throw InvalidArgument("AssignmentGeodesics: problem.geodesic is null");
  capacities_ = problem.resolved_capacities();
  const GeodesicOracle& oracle = *problem.geodesic;
  robot_cells_.reserve(problem.robots.size());
  robot_fields_.reserve(problem.robots.size());
  for (const auto& r : problem.robots) {
    robot_cells_.push_back(oracle.snap(r.pose.position()));
    robot_fields_.push_back(&oracle.field_from(r.pose.position()));
  }
  task_cells_.reserve(problem.tasks.size());
  for (const auto& t : problem.tasks) task_cells_.push_back(oracle.snap(t.view.position()));
  task_fields_.assign(problem.tasks.size(), nullptr);
}

const Grid2D<double>& AssignmentGeodesics::task_field(std::size_t t) const {
  if (task_fields_[t] == nullptr) task_fields_[t] = &oracle().field_from(task_position(t));
  return *task_fields_[t];
}

void AssignmentGeodesics::prefetch_task_fields() const {
  for (std::size_t t = 0; t < tasks(); ++t) task_field(t);
}

double AssignmentGeodesics::robot_task(std::size_t r, std::size_t t) const {
  const auto& c = task_cells_[t];
  return c ? (*robot_fields_[r])[*c] : kUnreachable;
}

bool AssignmentGeodesics::reachable(std::size_t r, std::size_t t) const {
  return std::isfinite(robot_task(r, t));
}

std::optional<Cell> AssignmentGeodesics::snapped_mean(std::span<const int> tasks,
                                                      const Grid2D<double>& reach) const {
  if (tasks.empty()) return std::nullopt;
  Point2 sum{};
  for (int t : tasks) sum += task_position(static_cast<std::size_t>(t));
  return nearest_finite_cell(reach, sum / static_cast<double>(tasks.size()));
}

std::optional<Cell> nearest_finite_cell(const Grid2D<double>& reach, Point2 p) {
  const GridGeometry& g = reach.geometry();
  if (g.width <= 0 || g.height <= 0) return std::nullopt;
  const Cell raw = g.world_to_cell(p);
  const Cell c0{std::clamp(raw.ix, 0, g.width - 1), std::clamp(raw.iy, 0, g.height - 1)};
  const double h = g.resolution;
  // Cells on Chebyshev ring r around c0 lie at least (r - 0.5) h - offset from p, where offset
  // covers a p that was clamped into the grid.
  const double offset = c0 == raw ? 0.0 : distance(p, g.cell_center(c0));
  std::optional<Cell> best;
  double best_d2 = std::numeric_limits<double>::infinity();
  std::size_t best_index = 0;
  auto consider = [&](Cell c) {
    if (!g.in_bounds(c) || !std::isfinite(reach[c])) return;
    const double d2 = squared_distance(g.cell_center(c), p);
    const std::size_t i = g.index(c);
    if (d2 < best_d2 || (d2 == best_d2 && i < best_index)) {
      best = c;
      best_d2 = d2;
      best_index = i;
    }
  };
  const int max_r = std::max(g.width, g.height);
  for (int r = 0; r <= max_r; ++r) {
    if (best && (r - 0.5) * h - offset > std::sqrt(best_d2)) break;
    if (r == 0) {
      consider(c0);
      continue;
    }
    for (int d = -r; d <= r; ++d) {
      consider({c0.ix + d, c0.iy - r});
      consider({c0.ix + d, c0.iy + r});
      if (d != -r && d != r) {
        consider({c0.ix - r, c0.iy + d});
        consider({c0.ix + r, c0.iy + d});
      }
    }
  }
  return best;
}

}  // namespace omtscan
