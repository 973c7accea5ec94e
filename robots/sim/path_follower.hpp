// The motion and frame-trigger logic of a simulated robot, independent of any sensor: a holonomic
// follower of a timed path at fixed time steps, with a speed and a camera yaw-rate limit.
//
// The robot stays on the path: it advances a path time tau towards the clock (never ahead of the
// path's schedule), by at most speed * dt of path length per step, so a schedule faster than the
// robot makes it lag rather than cut corners. The camera turns towards the path's yaw at tau, by
// at most max_yaw_rate * dt per step. At a task-view sample tau waits until the camera has reached
// the sample's yaw; then a frame is triggered. Frames are also triggered once the robot has moved
// more than trigger_distance or the camera turned more than trigger_angle since the last frame,
// and at the first step. Before each move the disc is checked against the collider: a move into
// an obstacle is not made, recorded as a CollisionEvent, and the robot stops (blocked) until it
// is given a new path.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/geometry.hpp"
#include "robots/sim/disc_collider.hpp"
#include "robots/sim/timed_path.hpp"

namespace omtscan::sim {

struct MotionOptions {
  double speed = 0.3;                     // m/s (per robot)
  double max_yaw_rate = 0.5 * kPi;        // rad/s of the camera (Turtlebot 2 turns faster)
  double dt = 0.05;                       // s per simulation step
  double radius = 0.18;                   // m, robot disc (Kobuki)
  double trigger_distance = 0.2;          // m moved since the last frame
  double trigger_angle = kPi / 3.0;       // rad turned since the last frame (60 deg)
  double task_view_yaw_tolerance = 1e-6;  // rad; the yaw is snapped once within one step anyway
  /// Throws InvalidArgument naming the broken field.
  void validate() const;
};

enum FrameReason : std::uint8_t {
  kFrameInitial = 1 << 0,
  kFrameMoved = 1 << 1,
  kFrameTurned = 1 << 2,
  kFrameTaskView = 1 << 3,
  kFrameLook = 1 << 4,  // the end of a look (PathFollower::look)
};

struct FrameTrigger {
  double t = 0.0;
  Pose2 pose{};               // where the frame is taken (theta = camera yaw)
  std::uint8_t reasons = 0;   // FrameReason bits
  int task_view_sample = -1;  // index into the path's samples when reasons has kFrameTaskView
  bool at_task_view() const { return (reasons & kFrameTaskView) != 0; }
};

struct CollisionEvent {
  int robot = -1;
  double t = 0.0;
  Point2 attempted{};   // the disc centre that would have overlapped an obstacle
  Point2 stopped_at{};  // where the robot stays
  /// Unit vector from stopped_at towards what the disc touched (its bumper side): the mean of the
  /// probed directions in which a small move would overlap, else towards `attempted`.
  Point2 contact_direction{};
};

struct StepResult {
  std::optional<FrameTrigger> frame;
  std::optional<CollisionEvent> collision;
};

class PathFollower {
 public:
  /// `collider` must outlive the follower. Throws InvalidArgument on bad options.
  PathFollower(Pose2 start, const DiscCollider& collider, MotionOptions options = {},
               double start_time = 0.0);

  /// Follows `path` from now on (its first sample time maps to time()). When the path does not
  /// start at the robot, a straight segment at the robot's speed is put in front of it.
  /// Clears a collision stop. Throws InvalidArgument on an invalid path.
  void follow(TimedPath path);
  /// Drops the current path; the robot stands still.
  void stop();
  /// Held (the reactive safety layer: a teammate close ahead), the robot stands still and its
  /// path waits for it: the clock runs, the path does not advance, and once released it goes on
  /// from where it stopped at no more than its speed.
  void hold(bool on) { held_ = on; }
  bool held() const { return held_; }
  /// A look: the robot stands still as when held while its camera turns to `yaw` (at its yaw
  /// rate), takes a frame there and goes on along its path (the camera turning back as it
  /// drives). Ignored without a path; a new look replaces one under way.
  void look(double yaw) {
    if (has_path_) look_ = yaw;
  }
  bool looking() const { return look_.has_value(); }
  /// The unit direction the robot is about to move in (along its path, `ahead` metres on), or
  /// none when it is not moving along a path.
  std::optional<Point2> motion_direction(double ahead = 0.1) const;
  /// The least distance from `p` to the path over the next `metres` (from where the robot is),
  /// +inf without a path.
  double clearance_ahead(Point2 p, double metres) const;

  /// Advances the clock by dt and moves.
  StepResult step();

  const MotionOptions& options() const { return options_; }
  Pose2 pose() const { return pose_; }
  double time() const { return time_; }
  double odometer() const { return odometer_; }  // metres travelled
  bool blocked() const { return blocked_; }
  /// No path, or the path's end reached with the final yaw and every task view done.
  bool idle() const { return !has_path_; }
  /// The path as followed (a lead-in sample first when it did not start at the robot).
  const TimedPath& path() const { return path_; }
  /// Task views of the current path reached so far.
  int task_views_reached() const { return task_views_reached_; }
  /// The path time reached, on the clock of the path as given (a lead-in not counted); 0 without
  /// a path.
  double path_time() const {
    if (!has_path_) return 0.0;
    return std::max(0.0, tau_ - (lead_ == 1 && times_.size() > 1 ? times_[1] : 0.0));
  }
  const std::vector<CollisionEvent>& collisions() const { return collisions_; }
  std::size_t frames_triggered() const { return frames_triggered_; }

 private:
  Point2 contact_direction(Point2 attempted) const;
  /// The camera one step towards `target` at the yaw-rate limit, snapped when within the step;
  /// true when it is there.
  bool turn_camera_to(double target);
  double length_at(double tau) const;
  double tau_at_length(double s) const;
  Point2 position_at(double tau) const;
  double yaw_at(double tau) const;
  int next_task_view(int from) const;
  std::optional<FrameTrigger> check_triggers(bool at_task_view, int sample, bool look_done = false);

  const DiscCollider* collider_;
  MotionOptions options_;
  Pose2 pose_;
  double time_;
  double odometer_ = 0.0;
  bool blocked_ = false;
  bool held_ = false;
  std::optional<double> look_;  // the yaw of a look under way

  bool has_path_ = false;
  TimedPath path_;  // as followed, with a lead-in sample first when lead_ == 1
  int lead_ = 0;
  std::vector<double> times_;    // sample times relative to the path start
  std::vector<double> lengths_;  // cumulative arc length
  std::vector<double> yaws_;     // unwrapped
  double elapsed_ = 0.0;         // clock since follow()
  double tau_ = 0.0;             // path time reached
  int pending_task_view_ = -1;   // sample index of the next task view, -1 if none
  int task_views_reached_ = 0;

  bool has_frame_ = false;
  Pose2 last_frame_{};
  std::size_t frames_triggered_ = 0;
  std::vector<CollisionEvent> collisions_;
};

}  // namespace omtscan::sim
