// Camera yaw along the path: hits each task's theta at its sample, continuous across +-pi, within
// the yaw-rate limit (slowing the base where it binds), with sequences that wrap several times.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "formulations/smoothing/camera_trajectory.hpp"
#include "formulations/smoothing/path_metrics.hpp"
#include "tests/smoothing/smoothing_checks.hpp"

namespace omtscan {
namespace {

std::vector<Point2> straight(std::size_t n, double step = 0.1) {
  std::vector<Point2> p;
  for (std::size_t i = 0; i < n; ++i) p.push_back({step * i, 0.0});
  return p;
}

class CameraTrajectoryTest : public ::testing::TestWithParam<YawInterpolation> {
 protected:
  CameraOptions options() const {
    CameraOptions o;
    o.interpolation = GetParam();
    return o;
  }
};

TEST_P(CameraTrajectoryTest, HitsEveryThetaWithinTheRateLimit) {
  Rng rng(17);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<Point2> path = straight(80 + trial);
    std::vector<SmoothingTask> tasks;
    for (std::size_t s = 5; s < path.size(); s += 3 + rng.integer(0, 12)) {
      tasks.push_back({s, path[s], rng.uniform(-kPi, kPi)});
    }
    const double start = rng.uniform(-kPi, kPi);
    const CameraOptions o = options();
    const TimedTrajectory t = plan_camera_trajectory(path, tasks, start, o);
    test::ExpectValidTrajectory(t, path, tasks, o.speed, o.max_yaw_rate);
    EXPECT_NEAR(t.points.front().yaw, start, 1e-12);
    EXPECT_GE(t.duration(), path_length(path) / o.speed - 1e-9);
  }
}

TEST_P(CameraTrajectoryTest, ContinuousAcrossPlusMinusPi) {
  // Views alternating just either side of +-pi: the camera must take the short way (~0.1 rad),
  // never the long way round.
  const std::vector<Point2> path = straight(60);
  std::vector<SmoothingTask> tasks;
  for (std::size_t k = 0; k < 10; ++k) {
    const std::size_t s = 5 + 5 * k;
    tasks.push_back({s, path[s], k % 2 == 0 ? kPi - 0.05 : -kPi + 0.05});
  }
  const CameraOptions o = options();
  const TimedTrajectory t = plan_camera_trajectory(path, tasks, kPi - 0.05, o);
  test::ExpectValidTrajectory(t, path, tasks, o.speed, o.max_yaw_rate);
  for (const TrajectoryPoint& q : t.points) {
    EXPECT_GT(std::cos(q.yaw), 0.9 * std::cos(kPi - 0.05) - 0.2)
        << "swung the long way at t = " << q.t;
  }
  for (std::size_t i = 1; i < t.points.size(); ++i) {
    EXPECT_LT(std::abs(t.points[i].yaw - t.points[i - 1].yaw), 0.2) << "jump at point " << i;
  }
}

TEST_P(CameraTrajectoryTest, SequencesThatWrapSeveralTimes) {
  // Each view 2.5 rad further round than the last: after 12 views the camera has turned 30 rad
  // (almost five turns) the same way, continuously.
  const std::vector<Point2> path = straight(130);
  std::vector<SmoothingTask> tasks;
  double theta = 0.3;
  for (std::size_t k = 0; k < 12; ++k) {
    theta = wrap_angle(theta + 2.5);
    tasks.push_back({10 + 10 * k, path[10 + 10 * k], theta});
  }
  const CameraOptions o = options();
  const TimedTrajectory t = plan_camera_trajectory(path, tasks, 0.3, o);
  test::ExpectValidTrajectory(t, path, tasks, o.speed, o.max_yaw_rate);
  const double total = t.points.back().yaw - t.points.front().yaw;
  EXPECT_NEAR(total, 12 * 2.5, 1e-9);
  // Key yaws increase monotonically: every task is reached turning the same way.
  double last = -1e9;
  for (const TrajectoryPoint& q : t.points) {
    if (!q.is_task()) continue;
    EXPECT_GT(q.yaw, last);
    last = q.yaw;
  }
  // And backwards: -2.5 rad per view.
  for (auto& task : tasks) task.theta = -task.theta + 0.6;
  const TimedTrajectory back = plan_camera_trajectory(path, tasks, -0.3 + 0.6, o);
  test::ExpectValidTrajectory(back, path, tasks, o.speed, o.max_yaw_rate);
  EXPECT_NEAR(back.points.back().yaw - back.points.front().yaw, -12 * 2.5, 1e-9);
}

TEST_P(CameraTrajectoryTest, SlowsTheBaseWhereTheRateLimitBinds) {
  // Two views 0.2 m apart but facing opposite ways: at 0.3 m/s the 0.67 s of driving cannot hold
  // a pi turn at 90 deg/s (2 s at least), so the stretch takes longer than driving would.
  const std::vector<Point2> path = straight(21);
  const std::vector<SmoothingTask> tasks{{10, path[10], 0.0}, {12, path[12], kPi - 1e-3}};
  const CameraOptions o = options();
  const TimedTrajectory t = plan_camera_trajectory(path, tasks, 0.0, o);
  test::ExpectValidTrajectory(t, path, tasks, o.speed, o.max_yaw_rate);
  double t10 = -1, t12 = -1;
  for (const TrajectoryPoint& q : t.points) {
    if (q.task == 0) t10 = q.t;
    if (q.task == 1) t12 = q.t;
  }
  EXPECT_GE(t12 - t10, (kPi - 1e-3) / o.max_yaw_rate - 1e-9);
  EXPECT_NEAR(t10, 1.0 / o.speed, 1e-9);  // no turn needed before the first view
}

TEST_P(CameraTrajectoryTest, TurnsInPlaceAtTheStartAndBetweenCoincidentTasks) {
  const std::vector<Point2> path = straight(11);
  const std::vector<SmoothingTask> tasks{
      {0, path[0], 1.5}, {10, path[10], -2.0}, {10, path[10], 2.0}};
  const CameraOptions o = options();
  const TimedTrajectory t = plan_camera_trajectory(path, tasks, -1.0, o);
  test::ExpectValidTrajectory(t, path, tasks, o.speed, o.max_yaw_rate);
  // The turn at the start and the one between the coincident tasks have no distance to hide in.
  EXPECT_GE(t.duration(),
            1.0 / o.speed + (2.5 + std::abs(angle_diff(2.0, -2.0))) / o.max_yaw_rate - 1e-9);
}

TEST_P(CameraTrajectoryTest, WithoutTasksTheBaseDrivesAtFullSpeed) {
  const std::vector<Point2> path = straight(31);
  const CameraOptions o = options();
  const TimedTrajectory t = plan_camera_trajectory(path, {}, 0.7, o);
  test::ExpectValidTrajectory(t, path, {}, o.speed, o.max_yaw_rate);
  EXPECT_NEAR(t.duration(), 3.0 / o.speed, 1e-9);
  for (const TrajectoryPoint& q : t.points) EXPECT_NEAR(q.yaw, 0.7, 1e-12);
  const TrajectoryPoint mid = t.at(5.0);
  EXPECT_NEAR(mid.x, 1.5, 1e-9);
  EXPECT_NEAR(mid.t, 5.0, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Modes, CameraTrajectoryTest,
                         ::testing::Values(YawInterpolation::kHermite, YawInterpolation::kLinear,
                                           YawInterpolation::kTurnInPlace),
                         [](const auto& info) {
                           return yaw_interpolation_names().name(info.param);
                         });

TEST(CameraTrajectory, HermiteIsSmootherThanLinear) {
  // The Hermite yaw rate changes continuously at interior keys; linear jumps there.
  const std::vector<Point2> path = straight(61);
  const std::vector<SmoothingTask> tasks{
      {20, path[20], 1.0}, {40, path[40], -0.5}, {60, path[60], 0.8}};
  CameraOptions o;
  auto rate_jump_at = [&](const TimedTrajectory& t, int task) {
    for (std::size_t i = 1; i + 1 < t.points.size(); ++i) {
      if (t.points[i].task != task) continue;
      const auto& a = t.points[i - 1];
      const auto& b = t.points[i];
      const auto& c = t.points[i + 1];
      return std::abs((c.yaw - b.yaw) / (c.t - b.t) - (b.yaw - a.yaw) / (b.t - a.t));
    }
    return -1.0;
  };
  o.interpolation = YawInterpolation::kHermite;
  const double hermite = rate_jump_at(plan_camera_trajectory(path, tasks, 0.0, o), 0);
  o.interpolation = YawInterpolation::kLinear;
  const double linear = rate_jump_at(plan_camera_trajectory(path, tasks, 0.0, o), 0);
  EXPECT_LT(hermite, 0.1 * linear);
}

TEST(CameraTrajectory, RejectsBadOptions) {
  const std::vector<Point2> path = straight(5);
  CameraOptions o;
  o.max_yaw_rate = 0.0;
  EXPECT_THROW(plan_camera_trajectory(path, {}, 0.0, o), InvalidArgument);
  o = {};
  const std::vector<SmoothingTask> beyond{{9, {}, 0.0}};
  EXPECT_THROW(plan_camera_trajectory(path, beyond, 0.0, o), InvalidArgument);
  EXPECT_EQ(yaw_interpolation_names().parse("linear"), YawInterpolation::kLinear);
  EXPECT_THROW(yaw_interpolation_names().parse("cubic"), UnknownNameError);
}

// The yaw the trajectory has when the base reaches sample `s` of `path`.
double yaw_at_sample(const TimedTrajectory& t, const std::vector<Point2>& path, std::size_t s) {
  for (const TrajectoryPoint& p : t.points)
    if (distance({p.x, p.y}, path[s]) < 1e-9) return p.yaw;
  return std::nan("");
}

TEST(CameraTrajectory, LooksAheadWhereThePathEntersUnseenFloor) {
  // An L-shaped path: 3 m along +x, then 2 m along +y; the floor beyond x = 2.5 is not yet seen.
  std::vector<Point2> path = straight(31);
  for (int i = 1; i <= 20; ++i) path.push_back({3.0, 0.1 * i});
  GridGeometry g;
  g.origin = {-1.0, -1.0};
  g.resolution = 0.1;
  g.width = 60;
  g.height = 40;
  Grid2D<std::uint8_t> unseen(g, 0);
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i)
      if (g.cell_center({i, j}).x > 2.5) unseen[Cell{i, j}] = 1;
  // The only task view, at the path's end, looks back along -x (away from the way ahead).
  const std::vector<SmoothingTask> tasks{{path.size() - 1, path.back(), kPi}};
  const std::vector<CameraLook> looks = look_ahead_keys(path, tasks, unseen, 1.5);
  ASSERT_FALSE(looks.empty());
  // The first look is 1.5 m of path before the first unseen sample (x = 2.6), towards it.
  EXPECT_LE(std::abs(static_cast<int>(looks.front().sample) - 11), 1);
  EXPECT_NEAR(looks.front().yaw, 0.0, 1e-9);
  for (std::size_t j = 1; j < looks.size(); ++j) EXPECT_GT(looks[j].sample, looks[j - 1].sample);
  for (const CameraLook& l : looks) {
    EXPECT_GE(l.sample, 3u) << "none at the start";
    EXPECT_LT(l.sample + 3, tasks.front().sample) << "none beside a task";
  }
  CameraOptions o;
  const TimedTrajectory with = plan_camera_trajectory(path, tasks, kPi / 2, o, looks);
  for (const CameraLook& l : looks)
    EXPECT_NEAR(wrap_angle(yaw_at_sample(with, path, l.sample) - l.yaw), 0.0, 1e-9) << l.sample;
  EXPECT_NEAR(wrap_angle(with.points.back().yaw - kPi), 0.0, 1e-9) << "the task is still hit";
  EXPECT_EQ(with.points.back().task, 0);
  // Without looks the camera turns from the start yaw straight to the task's: it does not look
  // along +x at sample 11.
  const TimedTrajectory without = plan_camera_trajectory(path, tasks, kPi / 2, o);
  EXPECT_GT(std::abs(wrap_angle(yaw_at_sample(without, path, 11))), 0.5);
  // Turn-in-place mode (NoPO) holds the yaw while driving: looks are ignored.
  o.interpolation = YawInterpolation::kTurnInPlace;
  EXPECT_EQ(plan_camera_trajectory(path, tasks, kPi / 2, o, looks).points.size(),
            plan_camera_trajectory(path, tasks, kPi / 2, o).points.size());
  // All seen: no looks.
  EXPECT_TRUE(look_ahead_keys(path, tasks, Grid2D<std::uint8_t>(g, 0), 1.5).empty());
  // Looks out of order are rejected.
  const std::vector<CameraLook> bad{{20, 0.0}, {10, 0.0}};
  EXPECT_THROW(plan_camera_trajectory(path, tasks, 0.0, CameraOptions{}, bad), InvalidArgument);
}

}  // namespace
}  // namespace omtscan
