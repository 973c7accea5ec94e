// Follows a planned TimedTrajectory with a differential-drive base, the way PathFollower does in
// simulation but over a real control loop. The schedule (path time tau) advances only when the
// scan loop lets time pass (advance_schedule) and only while the robot keeps up, so a robot that
// lags, or a loop that is busy planning, makes the carrot wait instead of run away. At each task
// view tau waits until the robot is there with the camera at the view's yaw and a frame was taken
// (or a timeout). Commands are pure pursuit towards the carrot a lookahead ahead of tau, turning
// on the spot when the carrot is far off the heading; the camera follows the schedule's yaw by
// the pan unit (CameraMount::kPan) or, with a fixed camera, by turning the base whenever the
// robot stands at its carrot (between task views the camera then looks along the path).
// For move_base the tracker hands out the next task view (or the end) as a goal instead.
// Knows no ROS: poses and times are plain values.
#pragma once

#include <optional>

#include "core/geometry.hpp"
#include "formulations/smoothing/camera_trajectory.hpp"
#include "robots/turtlebot/turtlebot_config.hpp"

namespace omtscan::turtlebot {

struct TrackerOptions {
  double speed = 0.3;              // m/s
  double max_angular_speed = 2.0;  // rad/s of the base
  double lookahead_m = 0.3;
  double position_tolerance_m = 0.08;
  double yaw_tolerance = 5.0 * kPi / 180.0;
  double max_lag_m = 0.3;
  double max_yaw_lag = kPi / 3.0;  // camera behind the schedule's yaw by more: the schedule waits
  double rotate_in_place = 50.0 * kPi / 180.0;
  double task_view_timeout_s = 6.0;
  double angular_gain = 2.5;  // rad/s per rad of heading error
  CameraMount camera = CameraMount::kPan;
  ControlMode control = ControlMode::kPurePursuit;
};

/// Options from the deployment config.
TrackerOptions tracker_options(const TurtlebotConfig& config);

struct TrackerCommand {
  double v = 0.0;    // m/s forward
  double w = 0.0;    // rad/s
  double pan = 0.0;  // camera angle relative to the base, rad (pan mount; 0 for a fixed camera)
};

struct TrackerGoal {  // move_base mode
  Pose2 pose;
  int point = -1;  // trajectory point index
};

class TrajectoryTracker {
 public:
  explicit TrajectoryTracker(TrackerOptions options = {}) : options_(options) {}

  /// Replaces the plan; its time 0 is `now`.
  void follow(const TimedTrajectory& trajectory, double now);
  void stop();

  /// Lets `dt` seconds of the schedule pass, as far as the robot (base pose, camera yaw) keeps up
  /// and task views allow. `now` is the caller's clock (for the task-view timeout).
  void advance_schedule(double dt, const Pose2& base, double camera_yaw, double now);

  /// Velocity and pan command towards the carrot.
  TrackerCommand command(const Pose2& base, double camera_yaw) const;
  /// The goal to send in move_base mode (none when idle).
  std::optional<TrackerGoal> goal() const;

  /// True while the robot stands at a task view with the camera aligned since `since()`: a frame
  /// stamped at or after since() is that task view's frame.
  bool wants_task_frame() const { return waiting_ && arrived_; }
  double arrived_at() const { return arrived_t_; }
  /// The task view's frame was taken: the schedule moves on.
  void task_frame_taken();

  /// A look (the scan loop's unseen_look_m): the schedule waits while the robot stands and its
  /// camera turns to `yaw` (the pan unit, or the base with a fixed camera); a frame taken once it
  /// is there ends the look (look_frame_taken), as do 1 s there without one and, before the
  /// camera gets there, the time a half turn takes plus 1 s. Ignored when idle.
  void look(double yaw, double now);
  bool looking() const { return look_.has_value(); }
  /// True while a look's camera is at its yaw since looked_at(): a frame stamped at or after it
  /// is the look's frame.
  bool wants_look_frame() const { return look_.has_value() && look_aligned_; }
  double looked_at() const { return look_aligned_t_; }
  void look_frame_taken() { look_.reset(); }

  /// The safety layer holds the robot: the schedule does not move on while held.
  void hold(bool on) { held_ = on; }
  bool held() const { return held_; }
  /// The least distance from `p` to the robot's route over its next `metres` of schedule,
  /// starting where the robot is (`base`); +inf when idle.
  double clearance_ahead(Point2 base, Point2 p, double metres) const;

  bool idle() const { return !active_; }
  bool active() const { return active_; }
  double tau() const { return tau_; }
  int task_views_done() const { return task_views_done_; }
  int task_views_skipped() const { return task_views_skipped_; }
  const TimedTrajectory& trajectory() const { return trajectory_; }

 private:
  double limit_time() const;             // tau may not pass the next task view (or the end)
  int next_task_point(int after) const;  // first task point after index `after`
  double yaw_at(double t) const;

  TrackerOptions options_;
  TimedTrajectory trajectory_;
  bool active_ = false;
  double tau_ = 0.0;
  int pending_ = -1;      // point index of the next task view, -1 if none left
  bool held_ = false;     // by the safety layer
  bool waiting_ = false;  // tau is at the pending task view
  bool arrived_ = false;  // ... and the robot is there, camera aligned
  double arrived_t_ = 0.0;
  double wait_start_ = 0.0;
  static constexpr double kLookDwell_s = 1.0;  // a look's wait for its frame once aligned
  std::optional<double> look_;                 // the yaw of a look under way
  bool look_aligned_ = false;
  double look_start_ = 0.0, look_aligned_t_ = 0.0;
  int task_views_done_ = 0;
  int task_views_skipped_ = 0;
};

}  // namespace omtscan::turtlebot
