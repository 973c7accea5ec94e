// The motion model of the fake Turtlebot: a differential-drive (unicycle) base obeying velocity
// commands within its limits, a camera pan unit turning towards its commanded angle at a rate
// limit, a command timeout (a Kobuki stops when cmd_vel stops), and the disc collision check of
// the simulator: a move into an obstacle is not made and presses the bumper. Knows no ROS.
#pragma once

#include <vector>

#include "core/geometry.hpp"
#include "robots/sim/disc_collider.hpp"

namespace omtscan::turtlebot {

struct FakeBaseOptions {
  double radius = 0.18;
  double max_linear = 0.7;         // m/s (Kobuki)
  double max_angular = kPi;        // rad/s
  double pan_rate = kPi;           // rad/s of the pan unit
  bool pan = true;                 // false: the camera is fixed to the base
  double command_timeout_s = 0.5;  // no cmd_vel for this long: stand still
};

class FakeBase {
 public:
  /// `collider` must outlive the base.
  FakeBase(Pose2 start, const sim::DiscCollider& collider, FakeBaseOptions options = {});

  void command(double v, double w, double now);
  void pan_command(double angle) { pan_target_ = options_.pan ? angle : 0.0; }
  /// Where the teammates' bodies stand now (discs of this base's radius): a move into one is not
  /// made, presses the bumper and counts as a robot contact.
  void set_teammates(std::vector<Point2> centres) { teammates_ = std::move(centres); }
  /// Integrates over dt (at time `now`). Returns true when a move was refused (a new collision
  /// with the scene or a new contact with a teammate).
  bool step(double dt, double now);

  Pose2 pose() const { return pose_; }
  double pan() const { return pan_; }
  double camera_yaw() const { return wrap_angle(pose_.theta + pan_); }
  bool bumper() const { return bumper_; }
  int collisions() const { return collisions_; }          // with the scene
  int robot_contacts() const { return robot_contacts_; }  // with a teammate
  double odometer() const { return odometer_; }

 private:
  const sim::DiscCollider* collider_;
  FakeBaseOptions options_;
  Pose2 pose_;
  double pan_ = 0.0, pan_target_ = 0.0;
  double v_ = 0.0, w_ = 0.0, command_t_ = -1e18;
  bool bumper_ = false;
  int collisions_ = 0;
  int robot_contacts_ = 0;
  std::vector<Point2> teammates_;
  double odometer_ = 0.0;
};

}  // namespace omtscan::turtlebot
