#include "robots/turtlebot/turtlebot_team.hpp"

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>

#include "core/error.hpp"
#include "robots/turtlebot/turtlebot_robot.hpp"

namespace omtscan::turtlebot {

TeamOptions team_options(const TurtlebotConfig& config, const ResolvedConfig& run) {
  TeamOptions o;
  o.config = config;
  const ParamSet& s = run.params("sensor");
  o.camera.width = static_cast<int>(s.get_int("width"));
  o.camera.height = static_cast<int>(s.get_int("height"));
  o.camera.fx = s.get_double("fx");
  o.camera.fy = s.get_double("fy");
  o.camera.downsample = static_cast<int>(s.get_int("downsample"));
  o.camera.validate();
  o.min_range = s.get_double("min_range");
  o.max_range = s.get_double("max_range");
  const ParamSet& l = run.params("loop");
  o.trigger_distance = l.get_double("trigger_distance");
  o.trigger_angle = l.get_double("trigger_angle_deg") * kPi / 180.0;
  o.range_max_range = run.params("range_sensor").get_double("max_range");
  // The simulator's rule (run/episode.cpp): a moving teammate gets a second of its travel more
  // unless the coordination stage keeps robots apart in time.
  const bool coordinated = run.has("coordination") && run.section("coordination").backend != "none";
  o.safety_enabled = config.safety.enabled && config.namespaces.size() > 1;
  o.safety.radius = config.radius;
  o.safety.stop_gap = run.params("robots").get_double("stop_gap");
  o.safety.moving_lead_m = coordinated ? 0.0 : config.speed * 1.0;
  o.safety.slow_gap = config.safety.slow_gap;
  o.safety.deadlock_s = config.safety.deadlock_s;
  o.safety.validate();
  return o;
}

struct TurtlebotTeam::Impl {
  TeamOptions options;
  std::function<bool()> should_stop;
  ros::CallbackQueue control_queue;  // pose polling and commands
  ros::CallbackQueue cloud_queue;    // clouds (TF waits and re-projection)
  ros::NodeHandle nh;
  tf2_ros::Buffer tf{ros::Duration(30.0)};
  std::unique_ptr<tf2_ros::TransformListener> listener;
  std::unique_ptr<ros::AsyncSpinner> control_spinner, cloud_spinner;
  double t0 = 0.0;
  std::unique_ptr<TeamSafety> safety;  // shared by the robots' control timers
  std::vector<std::unique_ptr<TurtlebotRobot>> robots;
  bool stall_warned = false;
  ros::WallTime last_progress = ros::WallTime::now();  // wall time when ROS time last moved
  double last_now = 0.0;
  bool clock_lost = false;
  bool shut_down = false;

  bool stopping() const { return !ros::ok() || (should_stop && should_stop()); }
};

TurtlebotTeam::TurtlebotTeam(const TeamOptions& options, std::function<bool()> should_stop)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = options;
  m.should_stop = std::move(should_stop);
  m.nh.setCallbackQueue(&m.control_queue);
  m.listener = std::make_unique<tf2_ros::TransformListener>(m.tf, true);
  m.tf.setUsingDedicatedThread(true);
  // With /use_sim_time the clock is 0 until the first /clock message.
  const ros::WallTime w0 = ros::WallTime::now();
  while (!ros::Time::isValid() || ros::Time::now().isZero()) {
    if (m.stopping()) throw Error("stopped while waiting for the ROS clock");
    if ((ros::WallTime::now() - w0).toSec() > options.config.robustness.startup_timeout_s) {
      throw Error("no ROS clock after " +
                  std::to_string(options.config.robustness.startup_timeout_s) +
                  " s (use_sim_time is set: is anything publishing /clock?)");
    }
    ros::WallDuration(0.01).sleep();
  }
  m.t0 = ros::Time::now().toSec();
  const std::size_t n = options.config.namespaces.size();
  if (options.safety_enabled) m.safety = std::make_unique<TeamSafety>(n, options.safety);
  for (int i = 0; i < static_cast<int>(n); ++i) {
    m.robots.push_back(std::make_unique<TurtlebotRobot>(i, m.options, m.nh, m.tf, &m.cloud_queue,
                                                        m.t0, m.safety.get()));
  }
  m.control_spinner = std::make_unique<ros::AsyncSpinner>(1, &m.control_queue);
  m.cloud_spinner = std::make_unique<ros::AsyncSpinner>(2, &m.cloud_queue);
  m.control_spinner->start();
  m.cloud_spinner->start();
}

TurtlebotTeam::~TurtlebotTeam() {
  shutdown();
}

void TurtlebotTeam::shutdown() {
  Impl& m = *impl_;
  if (m.shut_down) return;
  m.shut_down = true;
  for (auto& r : m.robots) r->close();
  if (m.control_spinner) m.control_spinner->stop();
  if (m.cloud_spinner) m.cloud_spinner->stop();
  for (auto& r : m.robots) r->stop();  // after the timers: the last word is "stand still"
}

std::vector<int> TurtlebotTeam::wait_for_poses() {
  Impl& m = *impl_;
  const ros::WallTime w0 = ros::WallTime::now();
  std::vector<int> missing;
  while (true) {
    missing.clear();
    for (int i = 0; i < size(); ++i) {
      if (!m.robots[static_cast<std::size_t>(i)]->has_pose()) missing.push_back(i);
    }
    if (missing.empty() || m.stopping() ||
        (ros::WallTime::now() - w0).toSec() > m.options.config.robustness.startup_timeout_s) {
      return missing;
    }
    ros::WallDuration(0.02).sleep();
  }
}

int TurtlebotTeam::size() const {
  return static_cast<int>(impl_->robots.size());
}

RobotState TurtlebotTeam::state(int i) const {
  return impl_->robots.at(static_cast<std::size_t>(i))->state(now());
}

double TurtlebotTeam::now() const {
  return ros::Time::now().toSec() - impl_->t0;
}

void TurtlebotTeam::follow(int i, const TimedTrajectory& plan) {
  impl_->robots.at(static_cast<std::size_t>(i))->follow(plan, now());
}

void TurtlebotTeam::stop(int i) {
  impl_->robots.at(static_cast<std::size_t>(i))->stop();
}

bool TurtlebotTeam::look(int i, double yaw) {
  return impl_->robots.at(static_cast<std::size_t>(i))->look(yaw, now());
}

TeamStep TurtlebotTeam::advance(double dt) {
  Impl& m = *impl_;
  const double start = now();
  const ros::WallTime w0 = ros::WallTime::now();
  // Wait for dt of ROS time; a clock that does not move (publisher gone) must not hang the loop.
  while (now() < start + dt) {
    if (m.stopping()) break;
    if ((ros::WallTime::now() - w0).toSec() > 2.0 + 4.0 * dt) {
      if (!m.stall_warned) ROS_WARN("ROS time is not advancing (is /clock still published?)");
      m.stall_warned = true;
      break;
    }
    ros::WallDuration(0.0005).sleep();
  }
  const double t = now();
  if (t > m.last_now) {
    m.last_now = t;
    m.last_progress = ros::WallTime::now();
  } else if ((ros::WallTime::now() - m.last_progress).toSec() >
                 m.options.config.robustness.startup_timeout_s &&
             !m.clock_lost) {
    ROS_ERROR("ROS time has not moved for %.0f s: giving up",
              m.options.config.robustness.startup_timeout_s);
    m.clock_lost = true;
  }
  // The plan's schedule moves only inside advance(): while the loop plans, the robots hold.
  const double elapsed = std::clamp(t - start, 0.0, 2.0 * dt);
  TeamStep out;
  for (auto& r : m.robots) {
    r->advance_schedule(elapsed, t);
    r->drain(out);
  }
  std::stable_sort(out.frames.begin(), out.frames.end(),
                   [](const DepthFrame& a, const DepthFrame& b) { return a.stamp_s < b.stamp_s; });
  return out;
}

bool TurtlebotTeam::clock_lost() const {
  return impl_->clock_lost;
}

RobotCounters TurtlebotTeam::counters(int i) const {
  return impl_->robots.at(static_cast<std::size_t>(i))->counters();
}

const std::string& TurtlebotTeam::name(int i) const {
  return impl_->robots.at(static_cast<std::size_t>(i))->name();
}

}  // namespace omtscan::turtlebot
