#include "robots/turtlebot/turtlebot_robot.hpp"

#include <fmt/format.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Path.h>
#include <ros/callback_queue.h>
#include <std_msgs/Float64.h>

#include <algorithm>
#include <cmath>

#include "robots/turtlebot/cloud_projection.hpp"
#include "robots/turtlebot/tracker_safety.hpp"

namespace omtscan::turtlebot {

namespace {

constexpr int kMaxRecordedWarnings = 20;  // per robot, in run.json; the log keeps the rest
// A bumper press with a teammate's disc this close (pose error, the bumper's travel) is a contact.
constexpr double kContactSlack = 0.08;

double yaw_of(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

RigidTransform rigid(const geometry_msgs::Transform& t) {
  return RigidTransform::from_quaternion(t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w,
                                         {t.translation.x, t.translation.y, t.translation.z});
}

bool finite(const geometry_msgs::Transform& t) {
  for (double v : {t.translation.x, t.translation.y, t.translation.z, t.rotation.x, t.rotation.y,
                   t.rotation.z, t.rotation.w}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

CloudLayout layout_of(const sensor_msgs::PointCloud2& m) {
  CloudLayout c;
  c.width = m.width;
  c.height = m.height;
  c.point_step = m.point_step;
  c.row_step = m.row_step;
  c.big_endian = m.is_bigendian;
  for (const sensor_msgs::PointField& f : m.fields) {
    int* off = f.name == "x"   ? &c.x_offset
               : f.name == "y" ? &c.y_offset
               : f.name == "z" ? &c.z_offset
                               : nullptr;
    int* type = f.name == "x"   ? &c.x_type
                : f.name == "y" ? &c.y_type
                : f.name == "z" ? &c.z_type
                                : nullptr;
    if (!off) continue;
    *off = static_cast<int>(f.offset);
    *type = f.datatype;
    if (f.count != 1) *type = -1;  // arrays are not points
  }
  c.data = std::span<const std::uint8_t>(m.data.data(), m.data.size());
  return c;
}

ProjectionOptions projection_options(const TeamOptions& o) {
  ProjectionOptions p;
  p.camera = o.camera;
  p.min_range = o.min_range;
  p.max_range = o.max_range;
  p.max_points = static_cast<std::size_t>(o.config.robustness.max_cloud_points);
  return p;
}

}  // namespace

TurtlebotRobot::TurtlebotRobot(int id, const TeamOptions& o, ros::NodeHandle& nh,
                               tf2_ros::Buffer& tf, ros::CallbackQueue* cloud_queue, double t0,
                               TeamSafety* safety)
    : id_(id),
      name_(o.config.namespaces.at(static_cast<std::size_t>(id))),
      options_(o),
      tf_(tf),
      t0_(t0),
      filter_({o.config.speed, o.config.robustness.max_pose_jump_m,
               o.config.robustness.recovery_samples, o.config.robustness.stale_after_s}),
      tracker_(tracker_options(o.config)),
      safety_(safety) {
  const TurtlebotConfig& c = o.config;
  map_frame_ = c.frame(c.map_frame, id);
  base_frame_ = c.frame(c.base_frame, id);
  camera_frame_ = c.frame(c.camera_frame, id);
  if (c.control == ControlMode::kPurePursuit)
    cmd_pub_ = nh.advertise<geometry_msgs::Twist>(c.resolve(c.topics.cmd_vel, id), 1);
  if (c.control == ControlMode::kMoveBase) {
    goal_pub_ = nh.advertise<geometry_msgs::PoseStamped>(c.resolve(c.topics.goal, id), 1, true);
  }
  if (c.camera == CameraMount::kPan)
    pan_pub_ = nh.advertise<std_msgs::Float64>(c.resolve(c.topics.camera_yaw, id), 1);
  path_pub_ = nh.advertise<nav_msgs::Path>(c.resolve(c.topics.path, id), 1, true);
  if (c.pose_source == PoseSource::kOdometry) {
    odom_sub_ = nh.subscribe(c.resolve(c.topics.odometry, id), 5, &TurtlebotRobot::on_odometry,
                             this, ros::TransportHints().tcpNoDelay());
  }
  if (!c.topics.bumper.empty()) {
    bumper_sub_ = nh.subscribe(c.resolve(c.topics.bumper, id), 5, &TurtlebotRobot::on_bumper, this);
  }
  if (!c.topics.range_cloud.empty()) {
    ros::SubscribeOptions ro = ros::SubscribeOptions::create<sensor_msgs::PointCloud2>(
        c.resolve(c.topics.range_cloud, id), 2,
        [this](const sensor_msgs::PointCloud2::ConstPtr& m) { on_range_cloud(m); },
        ros::VoidConstPtr(), cloud_queue);
    range_sub_ = nh.subscribe(ro);
  }
  ros::SubscribeOptions so = ros::SubscribeOptions::create<sensor_msgs::PointCloud2>(
      c.resolve(c.topics.cloud, id), 1,
      [this](const sensor_msgs::PointCloud2::ConstPtr& m) { on_cloud(m); }, ros::VoidConstPtr(),
      cloud_queue);
  so.transport_hints = ros::TransportHints().tcpNoDelay();
  cloud_sub_ = nh.subscribe(so);
  control_timer_ = nh.createTimer(ros::Duration(1.0 / c.follower.control_rate_hz),
                                  &TurtlebotRobot::on_control, this);
}

void TurtlebotRobot::warn(const std::string& what) {
  const double wall = ros::WallTime::now().toSec();
  if (what != last_warning_ || wall - last_warn_wall_ > 2.0) {
    ROS_WARN("%s", what.c_str());
    last_warn_wall_ = wall;
    last_warning_ = what;
  }
  if (warnings_recorded_ < kMaxRecordedWarnings) {
    ++warnings_recorded_;
    const Point2 at = filter_.has_pose() ? filter_.pose().position() : Point2{};
    events_.push_back(
        {RobotEvent::Kind::kWarning, id_, rel(ros::Time::now()), at, what, std::nullopt});
  }
}

void TurtlebotRobot::offer_pose(double stamp, Pose2 base, std::optional<double> camera_yaw) {
  const PoseVerdict v = filter_.offer(stamp, base, rel(ros::Time::now()));
  if (!accepted(v)) {
    ++counters_.poses_rejected;
    warn(fmt::format("{}: pose ({:.2f}, {:.2f}, {:.2f}) rejected: {}", name_, base.x, base.y,
                     base.theta, to_string(v)));
    return;
  }
  ++counters_.poses_accepted;
  if (camera_yaw && std::isfinite(*camera_yaw)) camera_rel_ = angle_diff(*camera_yaw, base.theta);
  camera_yaw_ = wrap_angle(base.theta + camera_rel_);
  if (v == PoseVerdict::kReanchored)
    warn(fmt::format("{}: pose re-anchored at ({:.2f}, {:.2f})", name_, base.x, base.y));
}

void TurtlebotRobot::publish_stop() {
  if (cmd_pub_) cmd_pub_.publish(geometry_msgs::Twist());
}

void TurtlebotRobot::poll_pose() {
  const TurtlebotConfig& c = options_.config;
  if (c.pose_source == PoseSource::kTf) {
    std::optional<geometry_msgs::TransformStamped> base;
    std::optional<double> cam;
    try {
      base = tf_.lookupTransform(map_frame_, base_frame_, ros::Time(0));
      const geometry_msgs::TransformStamped tc =
          tf_.lookupTransform(map_frame_, camera_frame_, ros::Time(0));
      if (finite(tc.transform)) cam = optical_heading(rigid(tc.transform));
    } catch (const tf2::TransformException&) {
      // No pose (yet, or any more): staleness takes care of it.
    }
    if (base) {
      const geometry_msgs::Transform& t = base->transform;
      std::lock_guard<std::mutex> lock(mu_);
      const double stamp = rel(base->header.stamp);
      if (stamp == last_tf_stamp_) return;  // the same TF sample again
      last_tf_stamp_ = stamp;
      offer_pose(rel(base->header.stamp), {t.translation.x, t.translation.y, yaw_of(t.rotation)},
                 cam);
    }
  } else {
    try {
      const geometry_msgs::TransformStamped tc =
          tf_.lookupTransform(base_frame_, camera_frame_, ros::Time(0));
      if (finite(tc.transform)) {
        std::lock_guard<std::mutex> lock(mu_);
        camera_rel_ = optical_heading(rigid(tc.transform));
      }
    } catch (const tf2::TransformException&) {
    }
  }
}

void TurtlebotRobot::on_control(const ros::TimerEvent&) {
  const double now = rel(ros::Time::now());
  const TurtlebotConfig& c = options_.config;
  poll_pose();
  std::lock_guard<std::mutex> lock(mu_);
  const bool stale = filter_.stale(now);
  if (stale != was_stale_) {
    if (stale)
      ROS_WARN("%s: no pose for %.1f s: stopped", name_.c_str(), c.robustness.stale_after_s);
    else
      ROS_INFO("%s: pose at (%.2f, %.2f)", name_.c_str(), filter_.pose().x, filter_.pose().y);
    was_stale_ = stale;
  }
  if (stale) {  // never drive blind
    if (filter_.has_pose()) {
      TrackerCommand none;
      apply_safety(none, now, false);  // teammates keep off where it was last seen
    }
    publish_stop();
    return;
  }
  TrackerCommand cmd = tracker_.command(filter_.pose(), camera_yaw_);
  apply_safety(cmd, now, true);
  if (cmd_pub_) {
    geometry_msgs::Twist tw;
    tw.linear.x = cmd.v;
    tw.angular.z = cmd.w;
    cmd_pub_.publish(tw);
  }
  if (pan_pub_) {
    std_msgs::Float64 pan;
    pan.data = cmd.pan;
    pan_pub_.publish(pan);
  }
  if (goal_pub_) {
    const std::optional<TrackerGoal> g = tracker_.goal();
    const bool changed = g.has_value() != last_goal_.has_value() ||
                         (g && (g->point != last_goal_->point ||
                                distance(g->pose.position(), last_goal_->pose.position()) > 1e-6));
    if (g && changed) {
      geometry_msgs::PoseStamped p;
      p.header.frame_id = map_frame_;
      p.header.stamp = ros::Time::now();
      p.pose.position.x = g->pose.x;
      p.pose.position.y = g->pose.y;
      p.pose.orientation.z = std::sin(0.5 * g->pose.theta);
      p.pose.orientation.w = std::cos(0.5 * g->pose.theta);
      goal_pub_.publish(p);
    }
    last_goal_ = g;
  }
}

void TurtlebotRobot::apply_safety(TrackerCommand& cmd, double now, bool responsive) {
  if (!safety_) return;
  const double dt = last_control_t_ < 0.0 ? 0.0 : std::clamp(now - last_control_t_, 0.0, 1.0);
  last_control_t_ = now;
  const Pose2 p = filter_.pose();
  std::lock_guard<std::mutex> lock(safety_->mu);
  const SafetyOutcome o = turtlebot::apply_safety(safety_->layer, static_cast<std::size_t>(id_), p,
                                                  tracker_, cmd, dt, responsive);
  if (o.blocker >= 0) ++counters_.safety_holds;
  if (!o.deadlock) return;
  ++counters_.deadlocks;
  const std::string what =
      fmt::format("{}: waited {:.1f} s for {}, which stands still; stopped to replan", name_,
                  safety_->layer.options().deadlock_s,
                  options_.config.namespaces.at(static_cast<std::size_t>(o.blocker)));
  ROS_WARN("%s", what.c_str());
  events_.push_back(
      {RobotEvent::Kind::kDeadlock, id_, now, p.position(), what, std::nullopt, o.blocker});
}

void TurtlebotRobot::on_odometry(const nav_msgs::Odometry::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(mu_);
  std::string frame = m->header.frame_id;
  while (!frame.empty() && frame.front() == '/') frame.erase(frame.begin());
  if (!frame.empty() && frame != map_frame_) {
    ++counters_.poses_rejected;
    warn(fmt::format("{}: odometry in frame '{}', expected the map frame '{}'", name_, frame,
                     map_frame_));
    return;
  }
  const geometry_msgs::Pose& p = m->pose.pose;
  offer_pose(rel(m->header.stamp), {p.position.x, p.position.y, yaw_of(p.orientation)},
             std::nullopt);
}

void TurtlebotRobot::on_bumper(const std_msgs::Bool::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(mu_);
  if (m->data && !bumper_) {
    const Point2 at = filter_.has_pose() ? filter_.pose().position() : Point2{};
    // Pressed with a teammate's disc against this one's: a robot contact, not the scene.
    int other = -1;
    if (safety_ && filter_.has_pose()) {
      std::lock_guard<std::mutex> safety_lock(safety_->mu);
      other = safety_->layer.touching(static_cast<std::size_t>(id_), kContactSlack);
    }
    if (other >= 0) {
      const std::string& o = options_.config.namespaces.at(static_cast<std::size_t>(other));
      events_.push_back({RobotEvent::Kind::kRobotContact, id_, rel(ros::Time::now()), at,
                         fmt::format("bumper pressed against {}", o), std::nullopt, other});
      ROS_WARN("%s: bumper pressed against %s at (%.2f, %.2f)", name_.c_str(), o.c_str(), at.x,
               at.y);
    } else {
      events_.push_back({RobotEvent::Kind::kCollision, id_, rel(ros::Time::now()), at,
                         "bumper pressed", std::nullopt});
      ROS_WARN("%s: bumper pressed at (%.2f, %.2f)", name_.c_str(), at.x, at.y);
    }
  }
  bumper_ = m->data;
}

std::optional<geometry_msgs::TransformStamped> TurtlebotRobot::transform_at(
    const std::string& frame, const ros::Time& stamp) {
  // Wait for the transform at the cloud's stamp (TF may arrive a little after the cloud), but
  // never longer than cloud_tf_timeout_s of ROS time after the stamp, nor 1 s of wall time (a
  // clock that stopped), nor past shutdown.
  const ros::WallTime w0 = ros::WallTime::now();
  while (!tf_.canTransform(map_frame_, frame, stamp) && !closing_ &&
         (ros::Time::now() - stamp).toSec() < options_.config.robustness.cloud_tf_timeout_s &&
         (ros::WallTime::now() - w0).toSec() < 1.0) {
    ros::WallDuration(0.002).sleep();
  }
  if (closing_) return std::nullopt;
  try {
    return tf_.lookupTransform(map_frame_, frame, stamp);
  } catch (const tf2::TransformException&) {
    return std::nullopt;
  }
}

void TurtlebotRobot::on_range_cloud(const sensor_msgs::PointCloud2::ConstPtr& m) {
  const CloudLayout layout = layout_of(*m);
  const std::optional<geometry_msgs::TransformStamped> T =
      transform_at(m->header.frame_id, m->header.stamp);
  if (closing_) return;
  std::string rejected;
  RangeHits r;
  if (!T || !finite(T->transform)) {
    rejected = fmt::format("no transform {} -> {} at its stamp", m->header.frame_id, map_frame_);
  } else {
    r = range_hits(layout, rigid(T->transform), options_.range_max_range,
                   static_cast<std::size_t>(options_.config.robustness.max_cloud_points));
    rejected = r.rejected;
  }
  std::lock_guard<std::mutex> lock(mu_);
  if (!rejected.empty()) {
    ++counters_.range_scans_rejected;
    warn(fmt::format("{}: range scan rejected: {}", name_, rejected));
    return;
  }
  // Like depth clouds: nothing from a robot whose pose is not trusted now.
  if (!filter_.has_pose() || filter_.stale(rel(ros::Time::now()))) return;
  ++counters_.range_scans;
  const geometry_msgs::Vector3& o = T->transform.translation;
  scans_.push_back({id_, rel(m->header.stamp), Vec3{o.x, o.y, o.z}, std::move(r.hits)});
}

void TurtlebotRobot::on_cloud(const sensor_msgs::PointCloud2::ConstPtr& m) {
  const ProjectionOptions po = projection_options(options_);
  const CloudLayout layout = layout_of(*m);
  {
    std::lock_guard<std::mutex> lock(mu_);
    ++counters_.clouds_received;
    if (std::string why = check_cloud_layout(layout, po); !why.empty()) {
      ++counters_.clouds_rejected;
      warn(fmt::format("{}: cloud rejected: {}", name_, why));
      return;
    }
  }
  const std::optional<geometry_msgs::TransformStamped> tf_at =
      transform_at(m->header.frame_id, m->header.stamp);
  if (closing_) return;
  if (!tf_at) {
    std::lock_guard<std::mutex> lock(mu_);
    ++counters_.clouds_rejected;
    warn(fmt::format("{}: cloud rejected: no transform {} -> {} at its stamp", name_,
                     m->header.frame_id, map_frame_));
    return;
  }
  const geometry_msgs::TransformStamped& T = *tf_at;
  const RigidTransform rt = rigid(T.transform);
  const Pose2 cam{rt.t.x, rt.t.y, optical_heading(rt)};
  const double stamp = rel(m->header.stamp);
  bool at_task = false, at_look = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    const double now = rel(ros::Time::now());
    if (!filter_.has_pose() || filter_.stale(now)) return;  // the robot is not trusted now
    // The cloud's TF pose must agree with the pose the loop acts on (no fusion at a rejected pose).
    const RobustnessOptions& rb = options_.config.robustness;
    const double slack = options_.config.radius + rb.max_pose_jump_m +
                         options_.config.speed * std::abs(stamp - filter_.stamp());
    if (!finite(T.transform) || distance(cam.position(), filter_.pose().position()) > slack) {
      ++counters_.clouds_rejected;
      warn(fmt::format("{}: cloud rejected: its camera pose disagrees with the accepted robot pose",
                       name_));
      return;
    }
    at_task = tracker_.wants_task_frame() && stamp >= tracker_.arrived_at();
    at_look = tracker_.wants_look_frame() && stamp >= tracker_.looked_at();
    const bool moved =
        !last_frame_ ||
        distance(cam.position(), last_frame_->position()) > options_.trigger_distance ||
        std::abs(angle_diff(cam.theta, last_frame_->theta)) > options_.trigger_angle;
    if (!at_task && !at_look && !moved) return;
  }
  ProjectionResult r = project_cloud(layout, rt, po);
  std::lock_guard<std::mutex> lock(mu_);
  if (!r.frame) {
    ++counters_.clouds_rejected;
    warn(fmt::format("{}: cloud rejected: {}", name_, r.rejected));
    return;
  }
  r.frame->robot = id_;
  r.frame->stamp_s = stamp;
  r.frame->at_task_view = at_task;
  if (at_task) tracker_.task_frame_taken();
  if (at_look) tracker_.look_frame_taken();
  last_frame_ = cam;
  ++counters_.frames;
  frames_.push_back(std::move(*r.frame));
}

RobotState TurtlebotRobot::state(double now) {
  poll_pose();  // what TF has now, however late the control timer is
  std::lock_guard<std::mutex> lock(mu_);
  RobotState s;
  s.id = id_;
  if (filter_.has_pose()) s.pose = {filter_.pose().x, filter_.pose().y, camera_yaw_};
  s.odometer_m = filter_.odometer();
  s.idle = tracker_.idle();
  s.looking = tracker_.looking();
  s.responsive = !filter_.stale(now);
  s.speed = options_.config.speed;
  s.radius = options_.config.radius;
  if (safety_) {
    std::lock_guard<std::mutex> safety_lock(safety_->mu);
    s.wait_s = safety_->layer.wait_s(static_cast<std::size_t>(id_));
  }
  return s;
}

bool TurtlebotRobot::has_pose() const {
  std::lock_guard<std::mutex> lock(mu_);
  return filter_.has_pose();
}

void TurtlebotRobot::follow(const TimedTrajectory& plan, double now) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    tracker_.follow(plan, now);
    last_goal_.reset();
  }
  nav_msgs::Path path;
  path.header.frame_id = map_frame_;
  path.header.stamp = ros::Time::now();
  for (const TrajectoryPoint& p : plan.points) {
    geometry_msgs::PoseStamped ps;
    ps.header.frame_id = map_frame_;
    ps.header.stamp = ros::Time(t0_ + now + p.t);
    ps.pose.position.x = p.x;
    ps.pose.position.y = p.y;
    ps.pose.orientation.z = std::sin(0.5 * p.yaw);  // the planned camera yaw
    ps.pose.orientation.w = std::cos(0.5 * p.yaw);
    path.poses.push_back(ps);
  }
  path_pub_.publish(path);
}

void TurtlebotRobot::close() {
  closing_ = true;
  stop();
}

bool TurtlebotRobot::look(double yaw, double now) {
  std::lock_guard<std::mutex> lock(mu_);
  if (tracker_.idle() || options_.config.control == ControlMode::kMoveBase) return false;
  tracker_.look(yaw, now);
  return true;
}

void TurtlebotRobot::stop() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    tracker_.stop();
  }
  publish_stop();
}

void TurtlebotRobot::advance_schedule(double dt, double now) {
  poll_pose();
  std::lock_guard<std::mutex> lock(mu_);
  if (!filter_.has_pose() || filter_.stale(now)) return;
  const int skipped = tracker_.task_views_skipped();
  tracker_.advance_schedule(dt, filter_.pose(), camera_yaw_, now);
  if (tracker_.task_views_skipped() > skipped) {
    warn(fmt::format("{}: no frame at a task view within {:.0f} s; moving on", name_,
                     options_.config.follower.task_view_timeout_s));
  }
  counters_.task_views_done = tracker_.task_views_done();
  counters_.task_views_skipped = tracker_.task_views_skipped();
}

void TurtlebotRobot::drain(TeamStep& out) {
  std::lock_guard<std::mutex> lock(mu_);
  for (DepthFrame& f : frames_) out.frames.push_back(std::move(f));
  for (RobotEvent& e : events_) out.events.push_back(std::move(e));
  for (RangeScan& s : scans_) out.scans.push_back(std::move(s));
  scans_.clear();
  frames_.clear();
  events_.clear();
}

RobotCounters TurtlebotRobot::counters() const {
  std::lock_guard<std::mutex> lock(mu_);
  return counters_;
}

}  // namespace omtscan::turtlebot
