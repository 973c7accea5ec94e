// A simulated robot: the path follower's motion and frame triggers, plus the depth camera it
// captures with and its own noise stream. Collisions are checked against the ground truth the
// collider stands for and recorded with the robot's id; they are never dropped.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "core/rng.hpp"
#include "robots/sim/depth_camera.hpp"
#include "robots/sim/disc_collider.hpp"
#include "robots/sim/path_follower.hpp"
#include "robots/sim/timed_path.hpp"

namespace omtscan::sim {

class SimRobot {
 public:
  /// `camera` and `collider` must outlive the robot; `noise` is this robot's stream (e.g.
  /// run_rng.split("robot/3/noise")).
  SimRobot(int id, Pose2 start, const DepthCamera& camera, const DiscCollider& collider, Rng noise,
           MotionOptions motion = {}, double start_time = 0.0);

  int id() const { return id_; }
  Pose2 pose() const { return follower_.pose(); }
  double time() const { return follower_.time(); }
  double odometer() const { return follower_.odometer(); }
  bool idle() const { return follower_.idle(); }
  bool blocked() const { return follower_.blocked(); }
  const PathFollower& motion() const { return follower_; }
  const DepthCamera& camera() const { return *camera_; }
  const std::vector<CollisionEvent>& collisions() const { return collisions_; }
  std::size_t frames_captured() const { return frames_captured_; }

  void follow(TimedPath path) { follower_.follow(std::move(path)); }
  void stop() { follower_.stop(); }
  void hold(bool on) { follower_.hold(on); }
  void look(double yaw) { follower_.look(yaw); }

  /// One time step of motion; the frame (if triggered) is not captured yet. A collision carries
  /// this robot's id.
  StepResult step();
  /// What the camera needs to render a triggered frame (uses this robot's noise stream).
  CaptureRequest request(const FrameTrigger& trigger);
  DepthCapture capture(const FrameTrigger& trigger, std::vector<TeammateBody> bodies = {});
  /// step() and, when a frame is triggered, capture().
  std::optional<DepthCapture> advance();

 private:
  int id_;
  const DepthCamera* camera_;
  Rng noise_;
  PathFollower follower_;
  std::vector<CollisionEvent> collisions_;
  std::size_t frames_captured_ = 0;
};

struct StepAllResult {
  std::vector<DepthCapture> frames;        // in robot order
  std::vector<CollisionEvent> collisions;  // with robot ids
};

/// Advances every robot by one step (in order) and ray-casts the frames they trigger in parallel
/// (one image per TBB task; each robot's noise stream is used by its own task only). `bodies`, if
/// given, is asked once after the motion for the moving bodies every camera sees (its own left
/// out).
StepAllResult step_all(std::span<SimRobot* const> robots,
                       const std::function<std::vector<TeammateBody>()>& bodies = {});

}  // namespace omtscan::sim
