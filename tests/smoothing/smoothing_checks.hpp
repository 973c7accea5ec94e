// Reusable invariant checkers for smoothing results and camera trajectories.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <string>

#include "core/geometry.hpp"
#include "formulations/smoothing/camera_trajectory.hpp"
#include "formulations/smoothing/path_clearance.hpp"
#include "formulations/smoothing/smoothing_problem.hpp"

namespace omtscan::test {

/// Every cell any sample or segment of `path` touches has eta >= clearance and is traversable
/// when the problem has a mask (no exemptions).
inline ::testing::AssertionResult StrictlyClear(const SmoothingProblem& p,
                                                std::span<const Point2> path) {
  const Grid2D<double>& eta = p.eta->grid();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    Cell bad{-1, -1};
    const bool ok = for_each_cell_on_segment(eta.geometry(), path[i], path[i + 1], [&](Cell c) {
      if (eta.in_bounds(c) && eta[c] >= p.clearance && (!p.traversable || (*p.traversable)[c]))
        return true;
      bad = c;
      return false;
    });
    if (!ok) {
      return ::testing::AssertionFailure()
             << "segment " << i << " (" << path[i].x << ", " << path[i].y << ") - ("
             << path[i + 1].x << ", " << path[i + 1].y << ") enters cell (" << bad.ix << ", "
             << bad.iy << ") with eta " << (eta.in_bounds(bad) ? eta[bad] : -1.0) << " (clearance "
             << p.clearance << ")"
             << (p.traversable && eta.in_bounds(bad) && !(*p.traversable)[bad] ? ", not traversable"
                                                                               : "");
    }
  }
  return ::testing::AssertionSuccess();
}

/// The trajectory looks along each task's theta at that task's sample, is continuous and within
/// the yaw-rate limit, with non-decreasing time and the base never faster than `speed`.
inline void ExpectValidTrajectory(const TimedTrajectory& traj, std::span<const Point2> path,
                                  std::span<const SmoothingTask> tasks, double speed,
                                  double max_rate) {
  ASSERT_FALSE(traj.points.empty());
  EXPECT_EQ(traj.points.front().t, 0.0);
  EXPECT_NEAR(traj.points.front().x, path[0].x, 1e-12);
  EXPECT_NEAR(traj.points.front().y, path[0].y, 1e-12);
  std::vector<int> seen(tasks.size(), 0);
  for (std::size_t i = 0; i < traj.points.size(); ++i) {
    const TrajectoryPoint& q = traj.points[i];
    if (q.is_task()) {
      ASSERT_LT(static_cast<std::size_t>(q.task), tasks.size());
      const SmoothingTask& t = tasks[q.task];
      EXPECT_NEAR(angle_diff(q.yaw, t.theta), 0.0, 1e-9) << "task " << q.task;
      EXPECT_NEAR(q.x, path[t.sample].x, 1e-9) << "task " << q.task;
      EXPECT_NEAR(q.y, path[t.sample].y, 1e-9) << "task " << q.task;
      seen[q.task]++;
    }
    if (i == 0) continue;
    const TrajectoryPoint& p = traj.points[i - 1];
    const double dt = q.t - p.t;
    ASSERT_GT(dt, 0.0) << "time must increase at point " << i;
    EXPECT_LE(std::abs(q.yaw - p.yaw), max_rate * dt * (1 + 1e-9) + 1e-12)
        << "yaw rate at point " << i;
    EXPECT_LE(std::hypot(q.x - p.x, q.y - p.y), speed * dt * (1 + 1e-9) + 1e-12)
        << "speed at point " << i;
  }
  // Every task is reached exactly once, unless it coincides with another one (merged).
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    bool merged = false;
    for (std::size_t j = 0; j < tasks.size(); ++j) {
      merged = merged || (j != k && tasks[j].sample == tasks[k].sample &&
                          std::abs(angle_diff(tasks[j].theta, tasks[k].theta)) < 1e-12);
    }
    if (!merged) {
      EXPECT_EQ(seen[k], 1) << "task " << k;
    }
  }
}

}  // namespace omtscan::test
