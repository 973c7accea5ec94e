#include "robots/turtlebot/trajectory_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace omtscan::turtlebot {

namespace {
constexpr double kDeg = kPi / 180.0;
// move_base stops within its own goal tolerance, which is coarser than ours.
constexpr double kMoveBaseTolerance = 0.2;
}  // namespace

TrackerOptions tracker_options(const TurtlebotConfig& c) {
  TrackerOptions o;
  o.speed = c.speed;
  o.max_angular_speed = c.follower.max_angular_speed_deg * kDeg;
  o.lookahead_m = c.follower.lookahead_m;
  o.position_tolerance_m = c.follower.position_tolerance_m;
  o.yaw_tolerance = c.follower.yaw_tolerance_deg * kDeg;
  o.max_lag_m = c.follower.max_lag_m;
  o.rotate_in_place = c.follower.rotate_in_place_deg * kDeg;
  o.task_view_timeout_s = c.follower.task_view_timeout_s;
  o.camera = c.camera;
  o.control = c.control;
  return o;
}

void TrajectoryTracker::follow(const TimedTrajectory& t, double now) {
  trajectory_ = t;
  active_ = !t.points.empty();
  tau_ = 0.0;
  pending_ = next_task_point(-1);
  waiting_ = arrived_ = false;
  wait_start_ = now;
  look_.reset();
}

void TrajectoryTracker::stop() {
  active_ = false;
  waiting_ = arrived_ = held_ = false;
  look_.reset();
}

void TrajectoryTracker::look(double yaw, double now) {
  if (!active_) return;
  look_ = yaw;
  look_aligned_ = false;
  look_start_ = now;
}

double TrajectoryTracker::clearance_ahead(Point2 base, Point2 p, double metres) const {
  if (!active_) return std::numeric_limits<double>::infinity();
  double best = distance(base, p);
  // Sampled along the schedule at the nominal speed: 5 cm steps of the route ahead.
  const double step = 0.05 / options_.speed,
               end = std::min(tau_ + metres / options_.speed, trajectory_.duration());
  for (double t = tau_; t <= end + 1e-9; t += step) {
    const TrajectoryPoint q = trajectory_.at(std::min(t, end));
    best = std::min(best, distance({q.x, q.y}, p));
  }
  return best;
}

int TrajectoryTracker::next_task_point(int after) const {
  for (std::size_t k = static_cast<std::size_t>(std::max(0, after + 1));
       k < trajectory_.points.size(); ++k) {
    if (trajectory_.points[k].is_task()) return static_cast<int>(k);
  }
  return -1;
}

double TrajectoryTracker::limit_time() const {
  return pending_ >= 0 ? trajectory_.points[static_cast<std::size_t>(pending_)].t
                       : trajectory_.duration();
}

double TrajectoryTracker::yaw_at(double t) const {
  return trajectory_.at(t).yaw;
}

void TrajectoryTracker::advance_schedule(double dt, const Pose2& base, double camera_yaw,
                                         double now) {
  if (!active_) return;
  if (look_) {  // the schedule waits for the look's frame (or gives up on it)
    if (!look_aligned_ && std::abs(angle_diff(camera_yaw, *look_)) <= options_.yaw_tolerance) {
      look_aligned_ = true;
      look_aligned_t_ = now;
    }
    // A look waits for its frame a little once the camera is there, and for the camera no longer
    // than a turn takes: a pan unit that cannot reach the yaw, or clouds that stop, must not
    // keep the robot standing (the loop asks for each unseen column once).
    const double turn_s = kPi / std::max(options_.max_angular_speed, 1e-3) + kLookDwell_s;
    if ((look_aligned_ && now - look_aligned_t_ > kLookDwell_s) ||
        now - look_start_ > std::min(options_.task_view_timeout_s, turn_s))
      look_.reset();
    return;
  }
  if (held_) return;
  const double pos_tol = options_.control == ControlMode::kMoveBase
                             ? std::max(kMoveBaseTolerance, options_.position_tolerance_m)
                             : options_.position_tolerance_m;
  if (waiting_) {
    const TrajectoryPoint& p = trajectory_.points[static_cast<std::size_t>(pending_)];
    const bool there = distance(base.position(), {p.x, p.y}) <= pos_tol;
    const bool aligned = std::abs(angle_diff(camera_yaw, p.yaw)) <= options_.yaw_tolerance;
    if (!arrived_ && there && aligned) {
      arrived_ = true;
      arrived_t_ = now;
    }
    if (now - wait_start_ > options_.task_view_timeout_s) {  // never got there, or no frame came
      ++task_views_skipped_;
      waiting_ = arrived_ = false;
      pending_ = next_task_point(pending_);
      wait_start_ = now;
    }
    return;
  }
  const double limit = limit_time();
  if (tau_ >= limit - 1e-9 && pending_ < 0) {
    // At the end of the schedule: done once the robot is there (or it cannot get there).
    const TrajectoryPoint& p = trajectory_.points.back();
    const bool there = distance(base.position(), {p.x, p.y}) <= 2.0 * pos_tol;
    if (there || now - wait_start_ > options_.task_view_timeout_s) active_ = false;
    return;
  }
  if (options_.control == ControlMode::kMoveBase) {
    const TrajectoryPoint& p = pending_ >= 0
                                   ? trajectory_.points[static_cast<std::size_t>(pending_)]
                                   : trajectory_.points.back();
    if (distance(base.position(), {p.x, p.y}) <= pos_tol) tau_ = limit;
  } else {
    const TrajectoryPoint carrot = trajectory_.at(tau_);
    if (distance(base.position(), {carrot.x, carrot.y}) > options_.max_lag_m)
      return;  // wait for the robot
    bool gate_yaw = options_.camera == CameraMount::kPan;
    if (!gate_yaw) {  // fixed camera: only where the schedule turns on the spot does the base yaw
                      // matter
      const TrajectoryPoint ahead =
          trajectory_.at(std::min(tau_ + options_.lookahead_m / options_.speed, limit));
      gate_yaw = distance({carrot.x, carrot.y}, {ahead.x, ahead.y}) < options_.position_tolerance_m;
    }
    if (gate_yaw && std::abs(angle_diff(camera_yaw, carrot.yaw)) > options_.max_yaw_lag) return;
    tau_ = std::min(tau_ + dt, limit);
  }
  if (tau_ >= limit - 1e-9) {
    wait_start_ = now;
    if (pending_ >= 0) {
      waiting_ = true;
      arrived_ = false;
    }
  }
}

void TrajectoryTracker::task_frame_taken() {
  if (!waiting_ || !arrived_) return;
  ++task_views_done_;
  waiting_ = arrived_ = false;
  pending_ = next_task_point(pending_);
}

std::optional<TrackerGoal> TrajectoryTracker::goal() const {
  if (!active_) return std::nullopt;
  const int k = pending_ >= 0 ? pending_ : static_cast<int>(trajectory_.points.size()) - 1;
  const TrajectoryPoint& p = trajectory_.points[static_cast<std::size_t>(k)];
  return TrackerGoal{{p.x, p.y, wrap_angle(p.yaw)}, k};
}

TrackerCommand TrajectoryTracker::command(const Pose2& base, double camera_yaw) const {
  TrackerCommand c;
  c.pan = options_.camera == CameraMount::kPan ? angle_diff(camera_yaw, base.theta) : 0.0;  // hold
  if (!active_) return c;
  const double wmax = options_.max_angular_speed;
  if (look_) {  // stand; the camera (or the base, for a fixed camera) turns to the look
    if (options_.camera == CameraMount::kPan)
      c.pan = angle_diff(*look_, base.theta);
    else
      c.w = std::clamp(options_.angular_gain * angle_diff(*look_, base.theta), -wmax, wmax);
    return c;
  }
  if (options_.control ==
      ControlMode::kMoveBase) {  // move_base drives; the camera looks as the goal will
    if (options_.camera == CameraMount::kPan) c.pan = angle_diff(goal()->pose.theta, base.theta);
    return c;
  }
  const double yaw =
      waiting_ ? trajectory_.points[static_cast<std::size_t>(pending_)].yaw : yaw_at(tau_);
  if (options_.camera == CameraMount::kPan) c.pan = angle_diff(yaw, base.theta);

  const double look_t = std::min(tau_ + options_.lookahead_m / options_.speed, limit_time());
  const TrajectoryPoint target = trajectory_.at(look_t);
  const Point2 local = base.inverse_transform({target.x, target.y});
  const double d = local.norm();
  if (d <= options_.position_tolerance_m) {
    if (options_.camera == CameraMount::kFixed)
      c.w = std::clamp(options_.angular_gain * angle_diff(yaw, base.theta), -wmax, wmax);
    return c;
  }
  const double alpha = std::atan2(local.y, local.x);
  if (std::abs(alpha) > options_.rotate_in_place) {
    c.w = std::clamp(options_.angular_gain * alpha, -wmax, wmax);
    return c;
  }
  // Full speed until half a lookahead from a stop point, then slowing (never crawling) to it.
  double v = std::max(0.1, options_.speed * std::min(1.0, 2.0 * d / options_.lookahead_m));
  v = std::min(v, options_.speed);
  double w = v * 2.0 * std::sin(alpha) / d;  // pure-pursuit curvature times speed
  if (std::abs(w) > wmax) {
    v *= wmax / std::abs(w);
    w = std::copysign(wmax, w);
  }
  c.v = v;
  c.w = w;
  return c;
}

}  // namespace omtscan::turtlebot
