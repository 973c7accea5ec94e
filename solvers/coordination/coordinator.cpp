#include "solvers/coordination/coordinator.hpp"

#include <fmt/format.h>

#include <string>

#include "solvers/fallback.hpp"

namespace omtscan {

namespace {

std::vector<int> task_sequence(const TimedTrajectory& t) {
  std::vector<int> out;
  for (const TrajectoryPoint& p : t.points)
    if (p.is_task()) out.push_back(p.task);
  return out;
}

}  // namespace

std::string check_coordination(const CoordinationProblem& problem,
                               const CoordinationResult& result) {
  if (result.trajectories.size() != problem.robots.size())
    return fmt::format("{} trajectories for {} robots", result.trajectories.size(),
                       problem.robots.size());
  for (std::size_t i = 0; i < problem.robots.size(); ++i) {
    const CoordinationRobot& r = problem.robots[i];
    const TimedTrajectory& t = result.trajectories[i];
    if (!r.moving()) {
      if (!t.points.empty() && !r.movable)
        return fmt::format("robot {} cannot move but was given a path", r.id);
      for (const TrajectoryPoint& p : t.points)
        if (p.is_task()) return fmt::format("robot {} was given a task view it did not have", r.id);
      if (!t.points.empty() &&
          (std::abs(t.points.front().t) > 1e-9 ||
           distance(Point2{t.points.front().x, t.points.front().y}, r.position) > 1e-6))
        return fmt::format("robot {}: trajectory does not start now at the robot", r.id);
      continue;
    }
    if (t.points.empty()) continue;  // stopped where it is
    if (std::abs(t.points.front().t) > 1e-9 ||
        distance(Point2{t.points.front().x, t.points.front().y}, r.position) > 1e-6)
      return fmt::format("robot {}: trajectory does not start now at the robot", r.id);
    for (std::size_t k = 1; k < t.points.size(); ++k) {
      if (!(t.points[k].t >= t.points[k - 1].t))
        return fmt::format("robot {}: trajectory times decrease at point {}", r.id, k);
    }
    const std::vector<int> in = task_sequence(r.trajectory);
    const std::vector<int> out = task_sequence(t);
    if (out.size() > in.size() || !std::equal(out.begin(), out.end(), in.begin()))
      return fmt::format("robot {}: task views are not a prefix of its own, in order", r.id);
  }
  return {};
}

CoordinationResult Coordinator::coordinate(const CoordinationProblem& problem) const {
  if (fallbacks_.empty()) return coordinate_alone(problem);
  return solver_detail::solve_with_fallbacks<CoordinationResult>(
      fallbacks_.size() + 1, name(),
      [&](std::size_t k) {
        return k == 0 ? coordinate_alone(problem) : fallbacks_[k - 1]->coordinate(problem);
      },
      [](const CoordinationResult& r) {
        return r.summary.usable() ? std::string() : r.summary.brief();
      });
}

CoordinationResult Coordinator::coordinate_alone(const CoordinationProblem& problem) const {
  const std::string backend(name());
  if (const std::string err = problem.validate(); !err.empty()) {
    CoordinationResult bad;
    bad.summary = SolveSummary::failure(backend, SolveStatus::kInvalidInput, err);
    return bad;
  }
  CoordinationResult result;
  try {
    result = solve(problem);
  } catch (const std::exception& e) {
    CoordinationResult broken;
    broken.summary = SolveSummary::failure(backend, SolveStatus::kFailed, e.what());
    return broken;
  }
  result.summary.backend = backend;
  if (!result.summary.usable()) return result;
  if (const std::string err = check_coordination(problem, result); !err.empty()) {
    // A back-end bug, never a property of the input: report it rather than hand out bad paths.
    CoordinationResult broken;
    broken.summary = SolveSummary::failure(backend, SolveStatus::kFailed, "not valid: " + err);
    return broken;
  }
  std::vector<TimedTrajectory> input;
  for (const CoordinationRobot& r : problem.robots) input.push_back(r.trajectory);
  result.conflicts_before =
      static_cast<int>(footprint_conflicts(problem, input, problem.time_step).size());
  result.conflicts =
      static_cast<int>(footprint_conflicts(problem, result.trajectories, problem.time_step).size());
  return result;
}

}  // namespace omtscan
