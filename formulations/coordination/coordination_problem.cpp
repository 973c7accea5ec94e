#include "formulations/coordination/coordination_problem.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace omtscan {

std::string CoordinationProblem::validate() const {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!(std::isfinite(safety_margin) && safety_margin >= 0.0))
    return fmt::format("safety_margin must be >= 0 (is {})", safety_margin);
  if (!positive(time_step)) return fmt::format("time_step must be > 0 (is {})", time_step);
  if (!positive(horizon_s)) return fmt::format("horizon_s must be > 0 (is {})", horizon_s);
  if (horizon_s / time_step > 1e6)
    return fmt::format("horizon_s / time_step must be <= 1e6 (is {})", horizon_s / time_step);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const CoordinationRobot& r = robots[i];
    if (!positive(r.radius)) return fmt::format("robots[{}].radius must be > 0", i);
    if (!positive(r.speed)) return fmt::format("robots[{}].speed must be > 0", i);
    if (!std::isfinite(r.position.x) || !std::isfinite(r.position.y))
      return fmt::format("robots[{}].position must be finite", i);
    for (std::size_t j = 0; j < i; ++j) {
      if (robots[j].id == r.id) return fmt::format("robots[{}].id {} repeats", i, r.id);
    }
    const auto& pts = r.trajectory.points;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      if (!std::isfinite(pts[k].t) || !std::isfinite(pts[k].x) || !std::isfinite(pts[k].y))
        return fmt::format("robots[{}].trajectory point {} is not finite", i, k);
      if (k > 0 && pts[k].t < pts[k - 1].t)
        return fmt::format("robots[{}].trajectory times decrease at point {}", i, k);
    }
    if (!pts.empty() && std::abs(pts.front().t) > 1e-9)
      return fmt::format("robots[{}].trajectory must start at t = 0 (starts at {})", i,
                         pts.front().t);
    if (!pts.empty() && distance(Point2{pts.front().x, pts.front().y}, r.position) > 1e-6)
      return fmt::format("robots[{}].trajectory must start at the robot's position", i);
  }
  return {};
}

void CoordinationProblem::require_valid() const {
  if (const std::string err = validate(); !err.empty())
    throw InvalidArgument("coordination problem: " + err);
}

double CoordinationProblem::keep_apart(std::size_t a, std::size_t b) const {
  const double touch = robots[a].radius + robots[b].radius;
  const double now = distance(robots[a].position, robots[b].position);
  return std::min(touch + safety_margin, std::max(touch, now - 1e-6));
}

int CoordinationProblem::steps() const {
  return static_cast<int>(std::ceil(horizon_s / time_step - 1e-9));
}

Point2 position_at(const CoordinationRobot& robot, const TimedTrajectory& trajectory, double t) {
  if (trajectory.points.empty()) return robot.position;
  const TrajectoryPoint p = trajectory.at(t);
  return {p.x, p.y};
}

std::vector<FootprintConflict> footprint_conflicts(const CoordinationProblem& problem,
                                                   const std::vector<TimedTrajectory>& trajectories,
                                                   double time_step) {
  const std::size_t n = problem.robots.size();
  if (trajectories.size() != n)
    throw InvalidArgument(
        fmt::format("footprint_conflicts: {} trajectories for {} robots", trajectories.size(), n));
  if (!(time_step > 0.0)) throw InvalidArgument("footprint_conflicts: time_step must be > 0");
  const int steps = static_cast<int>(std::ceil(problem.horizon_s / time_step - 1e-9));
  const auto K = static_cast<std::size_t>(steps) + 1;
  // Every centre at every instant, and the box each robot sweeps: pairs whose boxes stay apart by
  // more than they must keep cannot conflict.
  std::vector<Point2> at(n * K);
  std::vector<Point2> lo(n), hi(n);
  for (std::size_t i = 0; i < n; ++i) {
    lo[i] = hi[i] = problem.robots[i].position;
    for (std::size_t k = 0; k < K; ++k) {
      const double t = std::min(static_cast<double>(k) * time_step, problem.horizon_s);
      const Point2 p = position_at(problem.robots[i], trajectories[i], t);
      at[i * K + k] = p;
      lo[i] = {std::min(lo[i].x, p.x), std::min(lo[i].y, p.y)};
      hi[i] = {std::max(hi[i].x, p.x), std::max(hi[i].y, p.y)};
    }
  }
  std::vector<FootprintConflict> out;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const double keep = problem.keep_apart(i, j);
      if (lo[i].x - keep > hi[j].x || lo[j].x - keep > hi[i].x || lo[i].y - keep > hi[j].y ||
          lo[j].y - keep > hi[i].y)
        continue;
      for (std::size_t k = 0; k < K; ++k) {
        const Point2 a = at[i * K + k], b = at[j * K + k];
        const double gap = distance(a, b) - keep;
        if (gap >= -1e-9) continue;
        out.push_back({std::min(problem.robots[i].id, problem.robots[j].id),
                       std::max(problem.robots[i].id, problem.robots[j].id),
                       std::min(static_cast<double>(k) * time_step, problem.horizon_s),
                       (a + b) * 0.5, gap});
        break;
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const FootprintConflict& x, const FootprintConflict& y) {
    return x.t != y.t ? x.t < y.t : (x.a != y.a ? x.a < y.a : x.b < y.b);
  });
  return out;
}

}  // namespace omtscan
