// What the scan loop drives: a team of robots, simulated (robots/sim) or real (robots/turtlebot).
// The loop only sees poses, plans to follow, frames that arrive and events; time advances when the
// loop asks the team to advance (a simulator steps, a ROS team waits).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/vec3.hpp"
#include "formulations/smoothing/camera_trajectory.hpp"
#include "scanner/mapping/depth_frame.hpp"

namespace omtscan {

struct RobotState {
  int id = 0;
  Pose2 pose{};             // position and camera yaw (theta)
  double odometer_m = 0.0;  // distance travelled so far
  bool idle = true;         // no plan, or the plan is finished
  bool responsive = true;   // pose updates arrive (false: stale, the loop stops and drops it)
  double speed = 0.3;       // m/s
  double radius = 0.18;     // m
  double wait_s = 0.0;      // time held by the reactive safety layer so far, s
  /// How far along its current plan the robot has got, in the plan's own time (a simulated
  /// robot lags its schedule while held); -1: the team cannot tell (the loop then takes the time
  /// since the plan was given).
  double plan_time_s = -1.0;
  /// Task views of its current plan it has taken so far; -1: the team cannot tell.
  int plan_views_reached = -1;
  /// Standing still for a look (RobotTeam::look) that has not ended.
  bool looking = false;
};

struct RobotEvent {
  // kBlocked: a range sensor saw an obstacle on the robot's planned path; it stopped, the loop
  // replans. kRobotContact: this robot touched another (`other`; `where` is the midpoint): a
  // physical team stops the robot there; a team that lets robots pass records where their discs
  // began to overlap.
  // kDeadlock: held by the safety layer for too long (head-on, a teammate parked in the way);
  // stopped so that the loop replans (`other`: the teammate it waited for).
  enum class Kind { kCollision, kStale, kRecovered, kWarning, kBlocked, kRobotContact, kDeadlock };
  Kind kind = Kind::kWarning;
  int robot = -1;
  double t = 0.0;
  Point2 where{};
  std::string what;
  /// Collisions: unit vector from the robot towards what it touched (its bumper side), if known.
  std::optional<Point2> contact_direction;
  /// kRobotContact: the other robot.
  int other = -1;
};
std::string to_string(RobotEvent::Kind k);

/// One sweep of a robot's range sensor (a lidar low on the robot): where its beams hit, in the
/// world frame. Beams without a return inside the sensor's range are left out.
struct RangeScan {
  int robot = -1;
  double t = 0.0;
  Vec3 origin{};
  std::vector<Vec3> hits;
};

struct TeamStep {
  std::vector<DepthFrame> frames;  // captured since the last step, in capture order
  std::vector<RangeScan> scans;    // range sweeps since the last step (none without a sensor)
  std::vector<RobotEvent> events;
};

class RobotTeam {
 public:
  virtual ~RobotTeam() = default;
  virtual int size() const = 0;
  virtual RobotState state(int i) const = 0;
  /// Simulated (or ROS) time now, s.
  virtual double now() const = 0;
  /// Replaces robot i's plan (the trajectory starts now).
  virtual void follow(int i, const TimedTrajectory& plan) = 0;
  virtual void stop(int i) = 0;
  /// Robot i stops where it is, turns its camera to `yaw`, takes a frame and goes on along its
  /// plan. False when the team cannot (the loop then does without).
  virtual bool look(int /*i*/, double /*yaw*/) { return false; }
  /// Lets `dt` seconds pass and returns what happened meanwhile.
  virtual TeamStep advance(double dt) = 0;
};

}  // namespace omtscan
