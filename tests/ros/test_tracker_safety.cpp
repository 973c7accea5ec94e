// The ROS tracker's reactive safety layer (robots/turtlebot/tracker_safety.hpp) on fake bases:
// the control loop omtscan_ros runs per robot, without a roscore. Two robots head-on hold short of
// touching and are stopped as a deadlock; at a crossing the lower id goes first and both arrive;
// a robot driving at a parked teammate slows, stops short and is stopped to replan.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "robots/turtlebot/fake_base.hpp"
#include "robots/turtlebot/tracker_safety.hpp"
#include "robots/turtlebot/trajectory_tracker.hpp"

namespace omtscan::turtlebot {
namespace {

struct OpenFloor : sim::DiscCollider {
  bool collides(Point2, double) const override { return false; }
};

constexpr double kSpeed = 0.3, kRadius = 0.18, kDt = 0.05;

// A straight timed line from a to b at kSpeed, heading along it, no task views.
TimedTrajectory straight_line(Point2 a, Point2 b) {
  TimedTrajectory t;
  const double len = distance(a, b), yaw = std::atan2(b.y - a.y, b.x - a.x);
  const int n = static_cast<int>(std::ceil(len / 0.1));
  for (int k = 0; k <= n; ++k) {
    const double s = len * k / n;
    t.points.push_back({s / kSpeed, a.x + (b.x - a.x) * s / len, a.y + (b.y - a.y) * s / len, yaw});
  }
  return t;
}

SafetyOptions safety_opts(double moving_lead_m) {
  SafetyOptions o;
  o.radius = kRadius;
  o.stop_gap = 0.1;
  o.moving_lead_m = moving_lead_m;
  o.slow_gap = 0.3;
  o.deadlock_s = 3.0;
  return o;
}

struct SafetyRun {
  double closest = std::numeric_limits<double>::infinity();
  std::vector<int> held_ticks, deadlocks, contacts;
  std::vector<double> first_deadlock_t;
  double min_scale_moving = 1.0;  // the smallest speed fraction a driving robot was given
};

// Every robot's tracker, safety tick and fake base at 20 Hz for `seconds`, as TurtlebotRobot's
// control timer runs them (the bases see each other: a move into a teammate is refused).
SafetyRun drive_team(std::vector<FakeBase>& bases, std::vector<TrajectoryTracker>& trackers,
                     SafetyLayer& layer, double seconds) {
  const std::size_t n = bases.size();
  SafetyRun out;
  out.held_ticks.assign(n, 0);
  out.deadlocks.assign(n, 0);
  out.contacts.assign(n, 0);
  out.first_deadlock_t.assign(n, -1.0);
  for (double t = 0.0; t < seconds; t += kDt) {
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<Point2> others;
      for (std::size_t j = 0; j < n; ++j) {
        if (j != i) others.push_back(bases[j].pose().position());
      }
      bases[i].set_teammates(others);
      TrackerCommand c = trackers[i].command(bases[i].pose(), bases[i].camera_yaw());
      const bool driving = c.v > 1e-3;
      const SafetyOutcome s = apply_safety(layer, i, bases[i].pose(), trackers[i], c, kDt);
      if (s.blocker >= 0) ++out.held_ticks[i];
      if (driving && s.blocker < 0) out.min_scale_moving = std::min(out.min_scale_moving, s.scale);
      if (s.deadlock) {
        if (out.deadlocks[i]++ == 0) out.first_deadlock_t[i] = t;
      }
      bases[i].command(c.v, c.w, t);
      bases[i].pan_command(c.pan);
    }
    for (std::size_t i = 0; i < n; ++i) {
      bases[i].step(kDt, t);
      trackers[i].advance_schedule(kDt, bases[i].pose(), bases[i].camera_yaw(), t);
    }
    for (std::size_t i = 0; i < n; ++i) {
      out.contacts[i] = bases[i].robot_contacts();
      for (std::size_t j = i + 1; j < n; ++j)
        out.closest =
            std::min(out.closest, distance(bases[i].pose().position(), bases[j].pose().position()));
    }
  }
  return out;
}

TrackerOptions tracker_opts() {
  TrackerOptions o;
  o.speed = kSpeed;
  return o;
}

TEST(TrackerSafety, HeadOnBothHoldShortOfTouchingAndAreStoppedAsADeadlock) {
  const OpenFloor free;
  FakeBaseOptions bo;
  bo.radius = kRadius;
  std::vector<FakeBase> bases{FakeBase({0, 0, 0}, free, bo), FakeBase({3, 0, kPi}, free, bo)};
  std::vector<TrajectoryTracker> tr(2, TrajectoryTracker(tracker_opts()));
  tr[0].follow(straight_line({0, 0}, {3, 0}), 0.0);
  tr[1].follow(straight_line({3, 0}, {0, 0}), 0.0);
  SafetyLayer layer(2, safety_opts(0.0));
  const SafetyRun o = drive_team(bases, tr, layer, 15.0);
  EXPECT_GT(o.closest, 2 * kRadius) << "the discs touched";
  EXPECT_GT(o.closest, 2 * kRadius + 0.1 - 0.05) << "they came inside the stop gap";
  EXPECT_EQ(o.contacts, (std::vector<int>{0, 0}));
  for (int i = 0; i < 2; ++i) {
    EXPECT_GT(o.held_ticks[i], 0) << "robot " << i;
    EXPECT_GE(o.deadlocks[i], 1) << "robot " << i << " was never stopped to replan";
    EXPECT_TRUE(tr[i].idle()) << "robot " << i;
  }
  // They meet after about (3 - 0.46) / 0.6 s; each is stopped 3 s of holding later.
  EXPECT_NEAR(o.first_deadlock_t[0], (3.0 - 0.46) / (2 * kSpeed) + 3.0, 1.0);
}

TEST(TrackerSafety, AtACrossingTheLowerIdGoesFirstAndBothArrive) {
  const OpenFloor free;
  FakeBaseOptions bo;
  bo.radius = kRadius;
  std::vector<FakeBase> bases{FakeBase({-1.5, 0, 0}, free, bo),
                              FakeBase({0, -1.5, kPi / 2}, free, bo)};
  std::vector<TrajectoryTracker> tr(2, TrajectoryTracker(tracker_opts()));
  tr[0].follow(straight_line({-1.5, 0}, {1.5, 0}), 0.0);
  tr[1].follow(straight_line({0, -1.5}, {0, 1.5}), 0.0);
  // Without the coordination stage a moving teammate gets a second of travel more (0.3 m).
  SafetyLayer layer(2, safety_opts(kSpeed));
  const SafetyRun o = drive_team(bases, tr, layer, 25.0);
  EXPECT_GT(o.closest, 2 * kRadius);
  EXPECT_EQ(o.contacts, (std::vector<int>{0, 0}));
  EXPECT_EQ(o.held_ticks[0], 0) << "robot 0 has the right of way";
  EXPECT_GT(o.held_ticks[1], 0) << "robot 1 should have yielded";
  EXPECT_EQ(o.deadlocks, (std::vector<int>{0, 0})) << "waiting for a moving robot is no deadlock";
  EXPECT_TRUE(tr[0].idle());
  EXPECT_TRUE(tr[1].idle());
  EXPECT_NEAR(bases[0].pose().x, 1.5, 0.2);
  EXPECT_NEAR(bases[1].pose().y, 1.5, 0.2);
}

TEST(TrackerSafety, DrivingAtAParkedTeammateSlowsStopsShortAndReplans) {
  const OpenFloor free;
  FakeBaseOptions bo;
  bo.radius = kRadius;
  std::vector<FakeBase> bases{FakeBase({0, 0, 0}, free, bo), FakeBase({2, 0, kPi / 2}, free, bo)};
  std::vector<TrajectoryTracker> tr(2, TrajectoryTracker(tracker_opts()));
  tr[0].follow(straight_line({0, 0}, {3, 0}), 0.0);  // through where robot 1 is parked (no plan)
  SafetyLayer layer(2, safety_opts(0.0));
  const SafetyRun o = drive_team(bases, tr, layer, 15.0);
  EXPECT_LT(o.min_scale_moving, 0.6) << "robot 0 never slowed in the slow band";
  EXPECT_GT(o.closest, 2 * kRadius + 0.05);
  EXPECT_LT(o.closest, 2 * kRadius + 0.1 + 0.1) << "it stopped much earlier than it had to";
  EXPECT_EQ(o.contacts[0], 0);
  EXPECT_EQ(o.deadlocks[0], 1);
  EXPECT_EQ(o.deadlocks[1], 0);
  EXPECT_TRUE(tr[0].idle());
  EXPECT_NEAR(bases[1].pose().x, 2.0, 1e-12);  // the parked robot never moved
}

TEST(TrackerSafety, ARobotWithoutAFreshPoseIsAnObstacleWhereItWasLastSeen) {
  const OpenFloor free;
  FakeBaseOptions bo;
  bo.radius = kRadius;
  SafetyLayer layer(2, safety_opts(0.0));
  TrajectoryTracker stale_tracker(tracker_opts());
  TrackerCommand none;
  apply_safety(layer, 1, {0.4, 0.0, 0.0}, stale_tracker, none, kDt, /*responsive=*/false);
  TrajectoryTracker tr(tracker_opts());
  tr.follow(straight_line({0, 0}, {3, 0}), 0.0);
  FakeBase base({0, 0, 0}, free, bo);
  TrackerCommand c = tr.command(base.pose(), base.camera_yaw());
  ASSERT_GT(c.v, 0.0);
  const SafetyOutcome s = apply_safety(layer, 0, base.pose(), tr, c, kDt);
  EXPECT_EQ(s.blocker, 1);
  EXPECT_EQ(c.v, 0.0);
  EXPECT_TRUE(tr.held());
}

}  // namespace
}  // namespace omtscan::turtlebot
