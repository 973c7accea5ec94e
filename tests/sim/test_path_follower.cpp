#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "core/error.hpp"
#include "robots/sim/path_follower.hpp"

namespace omtscan::sim {
namespace {

// A wall along x = wall_x (nothing else).
class WallCollider : public DiscCollider {
 public:
  explicit WallCollider(double wall_x) : wall_x_(wall_x) {}
  bool collides(Point2 c, double r) const override {
    ++calls;
    return c.x + r > wall_x_;
  }
  mutable int calls = 0;

 private:
  double wall_x_;
};

class NoObstacles : public DiscCollider {
 public:
  bool collides(Point2, double) const override { return false; }
};

TimedPath straight(Point2 a, Point2 b, double speed, double yaw = 0.0, bool end_task_view = false) {
  const double len = distance(a, b);
  return TimedPath{{{0.0, a.x, a.y, yaw, false}, {len / speed, b.x, b.y, yaw, end_task_view}}};
}

// Distance from p to the polyline of the path.
double off_path(const TimedPath& path, Point2 p) {
  double best = 1e9;
  for (std::size_t i = 0; i + 1 < path.samples.size(); ++i) {
    const Point2 a = path.samples[i].position(), b = path.samples[i + 1].position();
    const Point2 ab = b - a;
    const double l2 = ab.squared_norm();
    const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, distance(p, a + ab * t));
  }
  return best;
}

TEST(PathFollower, FollowsAScheduleAtItsSpeed) {
  NoObstacles none;
  PathFollower f({0, 0, 0}, none);
  f.follow(straight({0, 0}, {3, 0}, 0.3));  // exactly the robot's speed: 10 s
  int steps = 0;
  while (!f.idle() && steps < 1000) {
    f.step();
    ++steps;
    EXPECT_NEAR(f.pose().x, std::min(3.0, 0.3 * f.time()), 1e-9);
    EXPECT_DOUBLE_EQ(f.pose().y, 0.0);
  }
  EXPECT_NEAR(f.pose().x, 3.0, 1e-9);
  EXPECT_NEAR(f.time(), 10.0, 0.05 + 1e-9);
  EXPECT_NEAR(f.odometer(), 3.0, 1e-9);
}

TEST(PathFollower, LagsOnTheBendsOfAScheduleFasterThanItself) {
  NoObstacles none;
  MotionOptions o;
  o.speed = 0.5;
  PathFollower f({0, 0, 0}, none, o);
  // An L-shaped path scheduled at 2 m/s; a corner-cutting follower would leave the polyline.
  const TimedPath path{{{0.0, 0, 0, 0, false}, {1.0, 2, 0, 0, false}, {2.0, 2, 2, 0, false}}};
  f.follow(path);
  Point2 prev = f.pose().position();
  int steps = 0;
  while (!f.idle() && steps < 1000) {
    f.step();
    ++steps;
    const Point2 p = f.pose().position();
    EXPECT_LE(distance(p, prev), o.speed * o.dt + 1e-9);
    EXPECT_LT(off_path(path, p), 1e-9);
    prev = p;
  }
  EXPECT_NEAR(f.pose().x, 2.0, 1e-9);
  EXPECT_NEAR(f.pose().y, 2.0, 1e-9);
  EXPECT_NEAR(f.odometer(), 4.0, 1e-9);
  EXPECT_NEAR(steps * o.dt, 4.0 / o.speed, o.dt + 1e-9);  // at full speed throughout
}

TEST(PathFollower, YawRateIsLimited) {
  NoObstacles none;
  MotionOptions o;
  o.max_yaw_rate = 1.0;
  PathFollower f({0, 0, 0}, none, o);
  // Turn in place by 3 rad within 0.1 s (asks for 30 rad/s).
  f.follow(TimedPath{{{0.0, 0, 0, 0.0, false}, {0.1, 0, 0, 3.0, false}}});
  double prev = f.pose().theta;
  int steps = 0;
  while (!f.idle() && steps < 1000) {
    f.step();
    ++steps;
    EXPECT_LE(std::abs(angle_diff(f.pose().theta, prev)), o.max_yaw_rate * o.dt + 1e-12);
    prev = f.pose().theta;
  }
  EXPECT_NEAR(f.pose().theta, 3.0, 1e-9);
  EXPECT_NEAR(steps, 3.0 / (o.max_yaw_rate * o.dt), 1.0);  // turning at the limit throughout
}

TEST(PathFollower, TurnsTheShortWayAcrossPi) {
  NoObstacles none;
  PathFollower f({0, 0, 3.0}, none);
  f.follow(TimedPath{{{0.0, 0, 0, 3.0, false}, {1.0, 0, 0, -3.0, false}}});
  double turned = 0.0, prev = f.pose().theta;
  while (!f.idle()) {
    f.step();
    turned += std::abs(angle_diff(f.pose().theta, prev));
    prev = f.pose().theta;
  }
  EXPECT_NEAR(turned, 2 * kPi - 6.0, 1e-9);
}

TEST(PathFollower, FramesWhenMovedOrTurnedOrAtTaskViews) {
  NoObstacles none;
  const MotionOptions o;
  PathFollower f({0, 0, 0}, none, o);
  // 2 m straight, then a task view turning to +90 deg, then 1 m along y.
  TimedPath path{{{0.0, 0, 0, 0, false},
                  {2.0 / 0.3, 2, 0, 0, false},
                  {2.0 / 0.3 + 2.0, 2, 0, kPi / 2, true},
                  {2.0 / 0.3 + 2.0 + 1.0 / 0.3, 2, 1, kPi / 2, false}}};
  f.follow(path);
  std::vector<FrameTrigger> frames;
  int task_views = 0;
  Pose2 last{};
  while (!f.idle()) {
    const StepResult r = f.step();
    const Pose2 p = f.pose();
    const bool moved = distance(p.position(), last.position()) > o.trigger_distance;
    const bool turned = std::abs(angle_diff(p.theta, last.theta)) > o.trigger_angle;
    if (frames.empty()) {
      ASSERT_TRUE(r.frame.has_value());  // the first step always takes a frame
      EXPECT_TRUE(r.frame->reasons & kFrameInitial);
    } else if (moved || turned) {
      // Exactly the rule: a frame whenever a threshold is passed, with the reasons set ...
      ASSERT_TRUE(r.frame.has_value()) << "t = " << f.time();
      EXPECT_EQ(moved, (r.frame->reasons & kFrameMoved) != 0);
      EXPECT_EQ(turned, (r.frame->reasons & kFrameTurned) != 0);
      EXPECT_LE(distance(p.position(), last.position()),
                o.trigger_distance + o.speed * o.dt + 1e-9);
    } else if (r.frame) {
      // ... and otherwise only at a task view, there with the view's pose.
      ASSERT_TRUE(r.frame->at_task_view()) << "t = " << f.time();
    }
    if (r.frame) {
      EXPECT_EQ(r.frame->pose, p);
      if (r.frame->at_task_view()) {
        ++task_views;
        EXPECT_EQ(r.frame->task_view_sample, 2);
        EXPECT_NEAR(p.x, 2.0, 1e-9);
        EXPECT_NEAR(p.theta, kPi / 2, 1e-9);
      }
      frames.push_back(*r.frame);
      last = p;
    }
  }
  EXPECT_EQ(task_views, 1);
  EXPECT_EQ(f.task_views_reached(), 1);
  // About one frame per 0.2 m over 3 m plus the turn (which alone triggers once, at 60 deg).
  EXPECT_GE(frames.size(), 14u);
  EXPECT_LE(frames.size(), 18u);
  EXPECT_EQ(f.frames_triggered(), frames.size());
}

TEST(PathFollower, WaitsAtATaskViewUntilTheCameraIsThere) {
  NoObstacles none;
  MotionOptions o;
  o.max_yaw_rate = 0.5;
  PathFollower f({0, 0, 0}, none, o);
  // The task view asks for +pi/2 at once at t = 0.05 then moves on; the robot must first turn.
  f.follow(TimedPath{
      {{0.0, 0, 0, 0.0, false}, {0.05, 0, 0, kPi / 2, true}, {1.05, 0.3, 0, kPi / 2, false}}});
  std::optional<FrameTrigger> tv;
  while (!f.idle()) {
    const StepResult r = f.step();
    if (!tv) {
      EXPECT_NEAR(f.pose().x, 0.0, 1e-12);  // does not leave before the view is taken
    }
    if (r.frame && r.frame->at_task_view()) tv = r.frame;
  }
  ASSERT_TRUE(tv.has_value());
  EXPECT_NEAR(tv->t, (kPi / 2) / o.max_yaw_rate, o.dt + 1e-9);
  EXPECT_NEAR(f.pose().x, 0.3, 1e-9);
}

// A look (the loop's unseen_look_m): the robot stands still while its camera turns to the look's
// yaw at the rate limit, a frame there ends the look, and the path goes on from where it stopped.
TEST(PathFollower, ALookStopsTheRobotTurnsTheCameraTakesAFrameAndGoesOn) {
  NoObstacles none;
  MotionOptions o;
  o.max_yaw_rate = 1.0;
  PathFollower f({0, 0, 0}, none, o);
  f.follow(straight({0, 0}, {1.5, 0}, 0.3));  // 5 s, the camera along the way
  for (int k = 0; k < 10; ++k) f.step();
  const double x0 = f.pose().x;
  EXPECT_NEAR(x0, 0.15, 1e-9);
  f.look(kPi / 2);
  EXPECT_TRUE(f.looking());
  std::optional<FrameTrigger> look;
  int steps = 0;
  while (f.looking() && steps < 200) {
    const StepResult r = f.step();
    ++steps;
    EXPECT_NEAR(f.pose().x, x0, 1e-12);  // stands still
    if (r.frame && (r.frame->reasons & kFrameLook)) look = r.frame;
  }
  ASSERT_TRUE(look.has_value());
  EXPECT_NEAR(look->pose.theta, kPi / 2, 1e-12);
  EXPECT_NEAR(steps * o.dt, (kPi / 2) / o.max_yaw_rate, o.dt + 1e-9);
  // Goes on along the path, the camera turning back at the rate limit.
  f.step();
  EXPECT_NEAR(f.pose().x, x0 + 0.3 * o.dt, 1e-9);
  EXPECT_NEAR(f.pose().theta, kPi / 2 - o.max_yaw_rate * o.dt, 1e-9);
  while (!f.idle()) f.step();
  EXPECT_NEAR(f.pose().x, 1.5, 1e-9);
  EXPECT_NEAR(f.pose().theta, 0.0, 1e-12);
  // Without a path there is nothing to look for; a stop ends a look.
  f.look(1.0);
  EXPECT_FALSE(f.looking());
  f.follow(straight({1.5, 0}, {2, 0}, 0.3));
  f.look(1.0);
  f.stop();
  EXPECT_FALSE(f.looking());
}

TEST(PathFollower, ReportsACollisionAndStops) {
  WallCollider wall(1.0);
  const MotionOptions o;
  PathFollower f({0, 0, 0}, wall, o);
  f.follow(straight({0, 0}, {2, 0}, 0.3));
  std::vector<CollisionEvent> events;
  for (int i = 0; i < 400; ++i) {
    if (auto r = f.step(); r.collision) events.push_back(*r.collision);
    EXPECT_LE(f.pose().x + o.radius, 1.0 + 1e-12);  // never inside the wall
  }
  ASSERT_EQ(events.size(), 1u);  // one event, then it stands still
  EXPECT_TRUE(f.blocked());
  EXPECT_GT(events[0].attempted.x + o.radius, 1.0);
  EXPECT_NEAR(events[0].stopped_at.x, f.pose().x, 1e-12);
  EXPECT_GT(f.pose().x + o.radius, 1.0 - o.speed * o.dt - 1e-9);  // stopped at the last free step
  EXPECT_EQ(f.collisions().size(), 1u);
  // A new path away from the wall clears the stop.
  f.follow(straight(f.pose().position(), {0, 0}, 0.3));
  EXPECT_FALSE(f.blocked());
  for (int i = 0; i < 400 && !f.idle(); ++i) f.step();
  EXPECT_NEAR(f.pose().x, 0.0, 1e-9);
}

TEST(PathFollower, DrivesToAPathThatStartsElsewhere) {
  NoObstacles none;
  PathFollower f({0, 0, 0}, none);
  TimedPath path = straight({1, 0}, {1, 1}, 0.3, 0.0, true);
  f.follow(path);
  std::optional<FrameTrigger> tv;
  while (!f.idle()) {
    if (auto r = f.step(); r.frame && r.frame->at_task_view()) tv = r.frame;
  }
  EXPECT_NEAR(f.pose().x, 1.0, 1e-9);
  EXPECT_NEAR(f.pose().y, 1.0, 1e-9);
  EXPECT_NEAR(f.odometer(), 2.0, 1e-9);
  ASSERT_TRUE(tv.has_value());
  EXPECT_EQ(tv->task_view_sample, 1);  // index in the path as given
}

TEST(PathFollower, RejectsBadPathsAndOptions) {
  NoObstacles none;
  PathFollower f({0, 0, 0}, none);
  EXPECT_THROW(f.follow(TimedPath{}), InvalidArgument);
  EXPECT_THROW(f.follow(TimedPath{{{0.0, 0, 0, 0, false}, {0.0, 1, 0, 0, false}}}),
               InvalidArgument);
  EXPECT_THROW(f.follow(TimedPath{{{0.0, NAN, 0, 0, false}}}), InvalidArgument);
  MotionOptions o;
  o.dt = 0.0;
  EXPECT_THROW(PathFollower({0, 0, 0}, none, o), InvalidArgument);
}

}  // namespace
}  // namespace omtscan::sim
