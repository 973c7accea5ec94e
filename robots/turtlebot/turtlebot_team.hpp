// The scan loop's RobotTeam over ROS 1: one TurtlebotRobot per namespace (pose from TF or
// odometry, depth clouds, bumper in; planned path, cmd_vel from the built-in follower or
// move_base goals, camera pan out). Time is ROS time (so /use_sim_time and /clock are honoured),
// counted from when the team was made; advance(dt) waits until that much ROS time has passed.
// ROS types stay behind a pimpl: ros::init must have been called before a team is made.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "robots/turtlebot/turtlebot_config.hpp"
#include "scanner/loop/robot.hpp"
#include "scanner/loop/safety_layer.hpp"
#include "scanner/mapping/camera_model.hpp"

namespace omtscan::turtlebot {

struct TeamOptions {
  TurtlebotConfig config;
  CameraModel camera{};    // the image clouds are re-projected into
  double min_range = 0.2;  // fusion range, m
  double max_range = 3.0;
  double trigger_distance = 0.2;   // fuse a frame after moving this far, m
  double trigger_angle = kPi / 3;  // ... or turning this far, rad (always at a task view)
  double range_max_range = 5.0;    // range-sensor points this far from the sensor are dropped, m
  /// The reactive safety layer every robot's control loop applies (as the simulator's team
  /// does): off for a single robot or with safety.enabled false.
  bool safety_enabled = true;
  SafetyOptions safety{};
};

/// The team options of a deployment and a resolved run config (sensor and loop sections).
TeamOptions team_options(const TurtlebotConfig& config, const ResolvedConfig& run_config);

/// Per-robot counters for the log and run records.
struct RobotCounters {
  long poses_accepted = 0, poses_rejected = 0;
  long clouds_received = 0, clouds_rejected = 0, frames = 0;
  long range_scans = 0, range_scans_rejected = 0;
  int task_views_done = 0, task_views_skipped = 0;
  long safety_holds = 0;  // control ticks the safety layer held the robot
  int deadlocks = 0;      // times it was stopped for a teammate that stood still
};

class TurtlebotTeam : public RobotTeam {
 public:
  /// Subscribes and advertises every robot's topics and starts the callback threads. Waits (wall
  /// time, robustness.startup_timeout_s) for a valid ROS clock. `should_stop` cuts waits short.
  explicit TurtlebotTeam(const TeamOptions& options, std::function<bool()> should_stop = {});
  ~TurtlebotTeam() override;
  TurtlebotTeam(const TurtlebotTeam&) = delete;
  TurtlebotTeam& operator=(const TurtlebotTeam&) = delete;

  /// Waits (wall time, startup_timeout_s) until every robot has a pose; returns those without.
  std::vector<int> wait_for_poses();

  int size() const override;
  RobotState state(int i) const override;
  double now() const override;
  void follow(int i, const TimedTrajectory& plan) override;
  void stop(int i) override;
  bool look(int i, double yaw) override;
  TeamStep advance(double dt) override;

  /// Stops every robot (zero velocity) and the callback threads.
  void shutdown();
  /// ROS time stood still for robustness.startup_timeout_s of wall time (the /clock publisher is
  /// gone): the caller should end the scan.
  bool clock_lost() const;
  RobotCounters counters(int i) const;
  const std::string& name(int i) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace omtscan::turtlebot
