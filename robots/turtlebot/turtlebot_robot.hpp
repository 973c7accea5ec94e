// One Turtlebot behind ROS topics (see turtlebot_team.hpp). Pose: TF map -> base (latest) or
// nav_msgs/Odometry, through a PoseFilter (NaN and jumps rejected with a warning); the camera
// heading from TF map -> camera frame. Range-sensor clouds (a low lidar): every sweep transformed
// with TF at its stamp into world points for the loop's obstacle map. Depth clouds: transformed
// with TF at their stamp, kept when the fusion trigger fires (moved / turned since the last frame,
// or at a task view), re-projected into the camera model. Control: a timer at
// follower.control_rate_hz publishes the tracker's command, or zero while the pose is stale.
// Callbacks run on ROS spinner threads; every public method is thread-safe. Internal header:
// includes ROS.
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Bool.h>
#include <tf2_ros/buffer.h>

#include <atomic>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "robots/turtlebot/pose_filter.hpp"
#include "robots/turtlebot/trajectory_tracker.hpp"
#include "robots/turtlebot/turtlebot_team.hpp"

namespace omtscan::turtlebot {

/// The team's reactive safety layer, shared by every robot's control timer (one lock: a robot's
/// own lock is always taken first).
struct TeamSafety {
  TeamSafety(std::size_t robots, const SafetyOptions& options) : layer(robots, options) {}
  std::mutex mu;
  SafetyLayer layer;
};

class TurtlebotRobot {
 public:
  /// `t0`: ROS time (s) that team time 0 stands for. Cloud callbacks go to `cloud_queue`.
  /// `safety`: the team's safety layer (null: none); it must outlive the robot.
  TurtlebotRobot(int id, const TeamOptions& options, ros::NodeHandle& nh, tf2_ros::Buffer& tf,
                 ros::CallbackQueue* cloud_queue, double t0, TeamSafety* safety = nullptr);

  const std::string& name() const { return name_; }
  RobotState state(double now);  // team time; polls TF first
  bool has_pose() const;
  void follow(const TimedTrajectory& plan, double now);
  void stop();
  /// A look (RobotTeam::look) at team time `now`; false when idle or driven by move_base.
  bool look(double yaw, double now);
  /// Stops the robot and makes callbacks that wait return at once (before the spinners stop).
  void close();
  /// The loop let `dt` of the plan's schedule pass (team time `now`).
  void advance_schedule(double dt, double now);
  /// Moves the frames and events gathered since the last call into `out`.
  void drain(TeamStep& out);
  RobotCounters counters() const;

 private:
  void poll_pose();  // latest TF pose into the filter (TF source); camera offset (odometry source)
  void on_control(const ros::TimerEvent& e);
  void on_odometry(const nav_msgs::Odometry::ConstPtr& msg);
  void on_cloud(const sensor_msgs::PointCloud2::ConstPtr& msg);
  void on_bumper(const std_msgs::Bool::ConstPtr& msg);
  void on_range_cloud(const sensor_msgs::PointCloud2::ConstPtr& msg);
  /// map <- frame at `stamp`, waiting for it as on_cloud explains; empty when it did not come.
  std::optional<geometry_msgs::TransformStamped> transform_at(const std::string& frame,
                                                              const ros::Time& stamp);
  void offer_pose(double stamp, Pose2 base, std::optional<double> camera_yaw);  // holds mu_
  void publish_stop();
  /// The safety layer on this tick's command (holds mu_): held, slowed, or stopped on deadlock.
  void apply_safety(TrackerCommand& cmd, double now, bool responsive);
  void warn(const std::string& what);  // holds mu_: throttled log line and a recorded event
  double rel(const ros::Time& t) const { return t.toSec() - t0_; }

  int id_;
  std::string name_;
  TeamOptions options_;
  tf2_ros::Buffer& tf_;
  double t0_;
  std::string map_frame_, base_frame_, camera_frame_;
  ros::Publisher cmd_pub_, pan_pub_, path_pub_, goal_pub_;
  ros::Subscriber odom_sub_, cloud_sub_, bumper_sub_, range_sub_;
  ros::Timer control_timer_;

  std::atomic<bool> closing_{false};
  mutable std::mutex mu_;
  PoseFilter filter_;
  TrajectoryTracker tracker_;
  TeamSafety* safety_ = nullptr;
  double last_control_t_ = -1.0;  // team time of the last control tick (the layer's dt)
  double camera_yaw_ = 0.0;       // camera heading at the accepted pose
  double camera_rel_ = 0.0;       // camera heading relative to the base (last seen)
  double last_tf_stamp_ = -1e18;  // stamp of the last TF pose offered (polled again and again)
  bool was_stale_ = true;
  bool bumper_ = false;
  std::optional<Pose2> last_frame_;  // camera pose (x, y, yaw) of the last fused frame
  std::optional<TrackerGoal> last_goal_;
  std::vector<DepthFrame> frames_;
  std::vector<RangeScan> scans_;
  std::vector<RobotEvent> events_;
  RobotCounters counters_;
  int warnings_recorded_ = 0;
  double last_warn_wall_ = -1e18;
  std::string last_warning_;
};

}  // namespace omtscan::turtlebot
