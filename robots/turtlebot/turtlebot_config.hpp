// The deployment description of a Turtlebot team (robots/turtlebot/config/turtlebot2.yaml): robot
// namespaces, frames and topics ("{ns}" stands for a robot's namespace), how poses arrive, how the
// robot is driven, the camera mount, and the robustness limits. Loaded with the project's config
// loader, so a bad key or value is an error naming the file, line and key. Knows no ROS.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/config.hpp"

namespace omtscan::turtlebot {

enum class PoseSource { kTf, kOdometry };
enum class ControlMode { kPurePursuit, kMoveBase };
enum class CameraMount {
  kPan,
  kFixed
};  // pan unit turned by camera_yaw, or yaw folded into the heading

struct TopicNames {
  std::string odometry = "{ns}/odom";
  std::string cloud = "{ns}/camera/depth/points";
  std::string cmd_vel = "{ns}/cmd_vel";
  std::string path = "{ns}/omtscan/path";
  std::string goal = "{ns}/move_base_simple/goal";
  std::string camera_yaw = "{ns}/camera_yaw/command";
  std::string bumper = "{ns}/bumper";  // std_msgs/Bool, true while pressed; empty: none
  /// sensor_msgs/PointCloud2 sweeps of a lidar low on the robot (any frame; hits in the obstacle
  /// band become occupied floor, as the simulated robots' range sensor); empty: none.
  std::string range_cloud = "{ns}/range/points";
};

struct FollowerOptions {
  double lookahead_m = 0.3;            // pure-pursuit carrot distance
  double control_rate_hz = 20.0;       // cmd_vel and camera commands, ROS time
  double position_tolerance_m = 0.08;  // at a task view / the end
  double yaw_tolerance_deg = 5.0;      // camera yaw at a task view
  double max_lag_m = 0.3;              // the schedule waits while the robot is farther behind
  double rotate_in_place_deg = 50.0;   // heading error beyond which the base turns on the spot
  double task_view_timeout_s = 6.0;    // give up waiting for a frame at a task view after this
  double max_angular_speed_deg = 120.0;
};

struct SafetyConfig {  // the reactive layer (scanner/loop/safety_layer.hpp)
  bool enabled = true;
  double slow_gap = 0.3;    // m beyond the stop distance over which the speed falls
  double deadlock_s = 3.0;  // held by a teammate that stands still: stopped, the loop replans
};

struct RobustnessOptions {
  double stale_after_s = 1.0;       // no accepted pose for this long: stopped and dropped
  double max_pose_jump_m = 0.5;     // beyond speed * gap + this between poses: rejected
  int recovery_samples = 5;         // consistent poses needed to re-anchor after rejections
  int max_cloud_points = 1228800;   // bigger clouds are rejected (4 x 640 x 480)
  double cloud_tf_timeout_s = 0.2;  // wait for the transform at a cloud's stamp
  double startup_timeout_s = 30.0;  // wall time to wait for the clock and every robot's first pose
};

struct TurtlebotConfig {
  std::string source;                   // file it was read from
  std::vector<std::string> namespaces;  // one per robot: tb0, tb1, ...
  std::string map_frame = "map";
  std::string base_frame = "{ns}/base_link";
  std::string camera_frame =
      "{ns}/camera_depth_optical_frame";  // optical: z forward, x right, y down
  PoseSource pose_source = PoseSource::kTf;
  ControlMode control = ControlMode::kPurePursuit;
  CameraMount camera = CameraMount::kPan;
  TopicNames topics;
  double speed = 0.3;              // m/s
  double radius = 0.18;            // m
  double mount_height = 1.1;       // m, optical centre above the floor
  double max_yaw_rate_deg = 90.0;  // camera yaw rate the planner may ask for
  FollowerOptions follower;
  SafetyConfig safety;
  RobustnessOptions robustness;
  std::vector<std::string> run_overrides;  // extra "section.key=value" for the run config

  /// "{ns}" in `pattern` replaced by robot i's namespace; a leading '/' is dropped for TF frames.
  std::string resolve(const std::string& pattern, int robot) const;
  std::string frame(const std::string& pattern, int robot) const;
  /// Overrides that carry the team into the run config: robots.count, speed, radius, yaw rate,
  /// sensor.mount_height, then run_overrides.
  std::vector<std::string> run_config_overrides() const;
};

/// The schema of turtlebot2.yaml (sections team, topics, robot, follower, safety, robustness, run).
const ConfigSchema& turtlebot_config_schema();

/// Loads and checks a deployment file. Throws ConfigError / InputError naming file, line and key.
TurtlebotConfig load_turtlebot_config(const std::filesystem::path& file,
                                      const std::vector<std::string>& overrides = {});
TurtlebotConfig turtlebot_config_from(const ResolvedConfig& resolved, const std::string& source);

}  // namespace omtscan::turtlebot
