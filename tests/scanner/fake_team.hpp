// A scripted RobotTeam for loop tests: robots glide along the trajectories they are given (exact
// interpolation, no collisions, no sensing), and the test decides when a robot stops reporting
// its pose or what a step reports (range sweeps, events).
#pragma once

#include <algorithm>
#include <functional>
#include <vector>

#include "scanner/loop/robot.hpp"

namespace omtscan::test {

class FakeTeam final : public RobotTeam {
 public:
  explicit FakeTeam(std::vector<Pose2> starts, double speed = 0.3) {
    for (std::size_t i = 0; i < starts.size(); ++i) {
      Robot r;
      r.state.id = static_cast<int>(i);
      r.state.pose = starts[i];
      r.state.speed = speed;
      robots_.push_back(r);
    }
  }

  int size() const override { return static_cast<int>(robots_.size()); }
  RobotState state(int i) const override {
    const Robot& r = robots_.at(static_cast<std::size_t>(i));
    RobotState s = r.state;
    if (unresponsive && unresponsive(i, now_)) s.responsive = false;
    if (!s.idle && !r.plan.points.empty()) {
      // It glides exactly on schedule.
      s.plan_time_s = std::min(now_ - r.t0, r.plan.duration());
      s.plan_views_reached = 0;
      for (const TrajectoryPoint& q : r.plan.points)
        if (q.is_task() && q.t <= s.plan_time_s + 1e-9) ++s.plan_views_reached;
    }
    return s;
  }
  double now() const override { return now_; }
  void follow(int i, const TimedTrajectory& plan) override {
    Robot& r = robots_.at(static_cast<std::size_t>(i));
    r.plan = plan;
    r.t0 = now_;
    r.state.idle = plan.points.empty();
    followed.push_back(i);
  }
  void stop(int i) override {
    Robot& r = robots_.at(static_cast<std::size_t>(i));
    r.plan = {};
    r.state.idle = true;
    stopped.push_back(i);
  }
  bool look(int i, double yaw) override {
    looks.push_back({i, yaw, now_});
    return can_look;
  }
  TeamStep advance(double dt) override {
    now_ += dt;
    for (Robot& r : robots_) {
      if (r.state.idle || r.plan.points.empty()) continue;
      const double t = now_ - r.t0;
      const TrajectoryPoint p = r.plan.at(t);
      r.state.odometer_m += distance(r.state.pose.position(), {p.x, p.y});
      r.state.pose = {p.x, p.y, p.yaw};
      if (t >= r.plan.duration()) r.state.idle = true;
    }
    TeamStep step;
    if (on_step) on_step(*this, step);
    return step;
  }

  /// Robot i reports no pose at time t when this says so.
  std::function<bool(int i, double t)> unresponsive;
  /// Called after every step with what the step reports (add scans and events here).
  std::function<void(FakeTeam&, TeamStep&)> on_step;
  std::vector<int> followed, stopped;  // robot ids in call order
  struct Look {
    int robot;
    double yaw, t;
  };
  std::vector<Look> looks;  // every look asked for (it ends at once: no frames, no turning)
  bool can_look = true;

 private:
  struct Robot {
    RobotState state;
    TimedTrajectory plan;
    double t0 = 0.0;
  };
  std::vector<Robot> robots_;
  double now_ = 0.0;
};

/// A straight drive from `a` to `b` at `speed`, facing along it.
inline TimedTrajectory straight(Point2 a, Point2 b, double speed = 0.3) {
  const double yaw = std::atan2(b.y - a.y, b.x - a.x);
  TimedTrajectory t;
  t.points.push_back({0.0, a.x, a.y, yaw, -1});
  t.points.push_back({distance(a, b) / speed, b.x, b.y, yaw, 0});
  return t;
}

}  // namespace omtscan::test
