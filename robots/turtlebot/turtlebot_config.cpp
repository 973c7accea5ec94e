#include "robots/turtlebot/turtlebot_config.hpp"

#include <fmt/format.h>

#include <set>

#include "core/error.hpp"

namespace omtscan::turtlebot {

namespace {

using P = ParamSpec;

ConfigSchema make_schema() {
  ConfigSchema s;
  s.add_section("team", "robots, frames and where poses come from",
                {P::text_list("namespaces", {"tb0", "tb1"}, {}, "one ROS namespace per robot"),
                 P::text("map_frame", "map", {}, "the common world frame of all robots"),
                 P::text("base_frame", "{ns}/base_link", {},
                         "robot base frame ({ns}: the robot's namespace)"),
                 P::text("camera_frame", "{ns}/camera_depth_optical_frame", {},
                         "optical frame of the depth camera (z forward, x right, y down)"),
                 P::text("pose_source", "tf", {"tf", "odometry"},
                         "tf: map -> base_frame; odometry: nav_msgs/Odometry in the map frame")});
  s.add_section(
      "topics", "topic names ({ns}: the robot's namespace)",
      {P::text("odometry", "{ns}/odom", {}, "nav_msgs/Odometry (pose_source odometry)"),
       P::text("cloud", "{ns}/camera/depth/points", {},
               "sensor_msgs/PointCloud2 in the camera frame"),
       P::text("cmd_vel", "{ns}/cmd_vel", {}, "geometry_msgs/Twist out (pure pursuit)"),
       P::text("path", "{ns}/omtscan/path", {}, "nav_msgs/Path out: the planned smooth path"),
       P::text("goal", "{ns}/move_base_simple/goal", {},
               "geometry_msgs/PoseStamped out (control move_base)"),
       P::text("camera_yaw", "{ns}/camera_yaw/command", {},
               "std_msgs/Float64 out: pan angle relative to the base, rad (camera pan)"),
       P::text("bumper", "{ns}/bumper", {}, "std_msgs/Bool in, true while pressed (empty: none)"),
       P::text("range_cloud", "{ns}/range/points", {},
               "sensor_msgs/PointCloud2 in: sweeps of a lidar low on the robot, any frame (empty: "
               "none)")});
  s.add_section(
      "robot", "the base and the camera mount (Turtlebot 2 defaults)",
      {P::real("speed", 0.3, 0.01, 2.0, "linear speed, m/s"),
       P::real("radius", 0.18, 0.05, 1.0, "footprint radius, m (Kobuki)"),
       P::real("mount_height", 1.1, 0.05, 3.0, "optical centre above the floor, m"),
       P::real("max_yaw_rate_deg", 90.0, 1.0, 720.0,
               "camera yaw rate the planner may ask for, deg/s"),
       P::text("camera", "pan", {"pan", "fixed"},
               "pan: camera turned by camera_yaw; fixed: camera yaw folded into the base heading"),
       P::text("control", "pure_pursuit", {"pure_pursuit", "move_base"},
               "pure_pursuit: built-in follower on cmd_vel; move_base: task views as goals")});
  s.add_section(
      "follower", "the built-in pure-pursuit follower",
      {P::real("lookahead_m", 0.3, 0.05, 5.0, "carrot distance, m"),
       P::real("control_rate_hz", 20.0, 1.0, 200.0, "command rate, Hz of ROS time"),
       P::real("position_tolerance_m", 0.08, 0.01, 1.0, "at a task view or the end, m"),
       P::real("yaw_tolerance_deg", 5.0, 0.1, 90.0, "camera yaw at a task view, deg"),
       P::real("max_lag_m", 0.3, 0.05, 5.0,
               "the schedule waits while the robot is farther behind, m"),
       P::real("rotate_in_place_deg", 50.0, 5.0, 180.0,
               "heading error beyond which the base turns on the spot"),
       P::real("task_view_timeout_s", 6.0, 0.5, 600.0,
               "stop waiting for a frame at a task view, s"),
       P::real("max_angular_speed_deg", 120.0, 1.0, 720.0, "base turn rate limit, deg/s")});
  s.add_section(
      "safety", "the reactive safety layer under the plans (teammates close ahead)",
      {P::boolean("enabled", true,
                  "hold while a teammate is within the stop distance ahead (robots.radius x 2 + "
                  "the run's robots.stop_gap)"),
       P::real("slow_gap", 0.3, 0.0, 5.0,
               "beyond the stop distance the speed falls over this band, m (0: stop only)"),
       P::real("deadlock_s", 3.0, 0.1, 600.0,
               "held this long by a teammate that stands still: stopped and replanned, s")});
  s.add_section("robustness", "what is rejected and when a robot counts as gone",
                {P::real("stale_after_s", 1.0, 0.05, 600.0,
                         "no accepted pose for this long: stopped and dropped, s"),
                 P::real("max_pose_jump_m", 0.5, 0.01, 100.0,
                         "a pose farther than speed * gap + this is rejected, m"),
                 P::integer("recovery_samples", 5, 1, 1000,
                            "consistent poses that re-anchor after rejections"),
                 P::integer("max_cloud_points", 1228800, 1, 1e9, "bigger clouds are rejected"),
                 P::real("cloud_tf_timeout_s", 0.2, 0.0, 10.0,
                         "wait for the transform at a cloud's stamp, s"),
                 P::real("startup_timeout_s", 30.0, 0.1, 3600.0,
                         "wall time to wait for the clock and first poses, s")});
  s.add_section("run", "the scan itself",
                {P::text_list("overrides", {}, {}, "extra section.key=value for the run config")});
  return s;
}

}  // namespace

const ConfigSchema& turtlebot_config_schema() {
  static const ConfigSchema schema = make_schema();
  return schema;
}

std::string TurtlebotConfig::resolve(const std::string& pattern, int robot) const {
  const std::string& ns = namespaces.at(static_cast<std::size_t>(robot));
  std::string out = pattern;
  for (std::size_t p = out.find("{ns}"); p != std::string::npos;
       p = out.find("{ns}", p + ns.size())) {
    out.replace(p, 4, ns);
  }
  return out;
}

std::string TurtlebotConfig::frame(const std::string& pattern, int robot) const {
  std::string f = resolve(pattern, robot);
  while (!f.empty() && f.front() == '/') f.erase(f.begin());  // tf2 frame ids have no leading slash
  return f;
}

std::vector<std::string> TurtlebotConfig::run_config_overrides() const {
  std::vector<std::string> o{fmt::format("robots.count={}", namespaces.size()),
                             fmt::format("robots.speed={}", speed),
                             fmt::format("robots.radius={}", radius),
                             fmt::format("robots.max_yaw_rate_deg={}", max_yaw_rate_deg),
                             fmt::format("sensor.mount_height={}", mount_height),
                             // Real robots see each other: teammates are filtered out of the maps.
                             std::string("robots.physical=true")};
  o.insert(o.end(), run_overrides.begin(), run_overrides.end());
  return o;
}

TurtlebotConfig turtlebot_config_from(const ResolvedConfig& r, const std::string& source) {
  TurtlebotConfig c;
  c.source = source;
  const ParamSet& team = r.params("team");
  c.namespaces = team.get_list("namespaces");
  if (c.namespaces.empty())
    throw ConfigError({source, 0, 0}, "team.namespaces", "needs at least one robot namespace");
  std::set<std::string> seen;
  for (const std::string& ns : c.namespaces) {
    if (ns.empty() || ns.find_first_of(" \t{}") != std::string::npos) {
      throw ConfigError({source, 0, 0}, "team.namespaces",
                        fmt::format("'{}' is not a usable namespace", ns));
    }
    if (!seen.insert(ns).second)
      throw ConfigError({source, 0, 0}, "team.namespaces", fmt::format("'{}' twice", ns));
  }
  c.map_frame = team.get_string("map_frame");
  c.base_frame = team.get_string("base_frame");
  c.camera_frame = team.get_string("camera_frame");
  c.pose_source =
      team.get_string("pose_source") == "odometry" ? PoseSource::kOdometry : PoseSource::kTf;
  const ParamSet& t = r.params("topics");
  c.topics = {t.get_string("odometry"), t.get_string("cloud"),      t.get_string("cmd_vel"),
              t.get_string("path"),     t.get_string("goal"),       t.get_string("camera_yaw"),
              t.get_string("bumper"),   t.get_string("range_cloud")};
  const ParamSet& robot = r.params("robot");
  c.speed = robot.get_double("speed");
  c.radius = robot.get_double("radius");
  c.mount_height = robot.get_double("mount_height");
  c.max_yaw_rate_deg = robot.get_double("max_yaw_rate_deg");
  c.camera = robot.get_string("camera") == "fixed" ? CameraMount::kFixed : CameraMount::kPan;
  c.control = robot.get_string("control") == "move_base" ? ControlMode::kMoveBase
                                                         : ControlMode::kPurePursuit;
  const ParamSet& f = r.params("follower");
  c.follower = {f.get_double("lookahead_m"),
                f.get_double("control_rate_hz"),
                f.get_double("position_tolerance_m"),
                f.get_double("yaw_tolerance_deg"),
                f.get_double("max_lag_m"),
                f.get_double("rotate_in_place_deg"),
                f.get_double("task_view_timeout_s"),
                f.get_double("max_angular_speed_deg")};
  const ParamSet& sf = r.params("safety");
  c.safety = {sf.get_bool("enabled"), sf.get_double("slow_gap"), sf.get_double("deadlock_s")};
  const ParamSet& rb = r.params("robustness");
  c.robustness = {rb.get_double("stale_after_s"),
                  rb.get_double("max_pose_jump_m"),
                  static_cast<int>(rb.get_int("recovery_samples")),
                  static_cast<int>(rb.get_int("max_cloud_points")),
                  rb.get_double("cloud_tf_timeout_s"),
                  rb.get_double("startup_timeout_s")};
  c.run_overrides = r.params("run").get_list("overrides");
  return c;
}

TurtlebotConfig load_turtlebot_config(const std::filesystem::path& file,
                                      const std::vector<std::string>& overrides) {
  ConfigLoadOptions o;
  o.overrides = overrides;
  return turtlebot_config_from(load_config(file, turtlebot_config_schema(), o), file.string());
}

}  // namespace omtscan::turtlebot
