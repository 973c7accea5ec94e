// omtscan_fake_turtlebot: one simulated Turtlebot behind the topics a real one has, so the whole
// ROS path runs on one machine. Loads the scene like `omtscan scan` does (same seed: same start
// poses), drives a FakeBase from cmd_vel and the camera pan from camera_yaw/command, and publishes
// TF (map -> base -> camera link -> optical frame), odometry in the map frame, the bumper, and
// organised PointCloud2 depth clouds ray-cast with the simulator's depth camera (noise included),
// and (range_sensor.enabled, topics.range_cloud set) the simulated robots' lidar sweeps as
// unorganised clouds in {ns}/range_link, one at the start and per trigger distance driven.
// One fake (~publish_clock) publishes /clock at ~clock_rate times real time; every fake runs on
// that clock (use_sim_time). Topic and frame names come from the same deployment file as
// omtscan_ros, with {ns} = ~robot.
//
// Private parameters: ~robot (namespace, e.g. tb0), ~index (its start among ~robots placed by
// ~seed on ~scene, as the simulator places them; or ~start_x/~start_y/~start_yaw), ~method,
// ~config, ~config_dir, ~overrides (run config, as omtscan_ros's), ~publish_clock, ~clock_rate,
// ~clock_step, ~lockstep (the fakes the clock waits for, "tb0,tb1"), ~clock_lead_s,
// ~physics_rate_hz, ~cloud_rate_hz, ~max_range (raw camera range; omtscan_ros keeps up to
// sensor.max_range), ~stop_pose_after_s (fault injection: no TF/odometry from this sim time on, <
// 0: never), ~report (JSON written at exit: collisions, robot contacts, distance, counts), ~team
// (every fake's namespace, "tb0,tb1,tb2") and ~physical (default true): the fakes are physical to
// each other as the simulator's robots are. Each publishes where its body is on {robot}/fake/body
// (geometry_msgs/Pose2D, every physics step, faults or not: a robot whose pose is lost is still
// there); the others' bodies (robots.height tall) are in its depth clouds and lidar sweeps, and a
// move into one is refused, presses the bumper and counts as a robot contact.
#include <fmt/format.h>
#include <geometry_msgs/Pose2D.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float64.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/rng.hpp"
#include "core/text.hpp"
#include "io/atomic_file.hpp"
#include "robots/sim/depth_camera.hpp"
#include "robots/sim/range_sensor.hpp"
#include "robots/turtlebot/cloud_projection.hpp"
#include "robots/turtlebot/fake_base.hpp"
#include "robots/turtlebot/ros_params.hpp"
#include "robots/turtlebot/turtlebot_config.hpp"
#include "run/config_paths.hpp"
#include "run/episode.hpp"
#include "run/run_spec.hpp"
#include "scanner/loop/run_config.hpp"

#ifndef OMTSCAN_TURTLEBOT_CONFIG
#define OMTSCAN_TURTLEBOT_CONFIG ""
#endif

namespace {

using namespace omtscan;
using namespace omtscan::turtlebot;

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) {
  g_stop = true;
}

geometry_msgs::Quaternion yaw_q(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child,
                                          ros::Time t, double x, double y, double z,
                                          geometry_msgs::Quaternion q) {
  geometry_msgs::TransformStamped m;
  m.header.frame_id = parent;
  m.header.stamp = t;
  m.child_frame_id = child;
  m.transform.translation.x = x;
  m.transform.translation.y = y;
  m.transform.translation.z = z;
  m.transform.rotation = q;
  return m;
}

// An unorganised x, y, z cloud (FLOAT32) of `points` in `frame`.
sensor_msgs::PointCloud2 to_cloud(const std::vector<float>& xyz, std::uint32_t width,
                                  std::uint32_t height, const std::string& frame, ros::Time stamp) {
  sensor_msgs::PointCloud2 c;
  c.header.frame_id = frame;
  c.header.stamp = stamp;
  c.width = width;
  c.height = height;
  c.is_bigendian = false;
  c.is_dense = false;
  c.point_step = 12;
  c.row_step = c.point_step * c.width;
  for (int k = 0; k < 3; ++k) {
    sensor_msgs::PointField pf;
    pf.name = std::string(1, "xyz"[k]);
    pf.offset = static_cast<std::uint32_t>(4 * k);
    pf.datatype = sensor_msgs::PointField::FLOAT32;
    pf.count = 1;
    c.fields.push_back(pf);
  }
  c.data.resize(xyz.size() * sizeof(float));
  std::memcpy(c.data.data(), xyz.data(), c.data.size());
  return c;
}

// An organised cloud in the optical frame (x right, y down, z forward); NaN where nothing returned.
sensor_msgs::PointCloud2 to_cloud(const DepthFrame& f, const std::string& frame, ros::Time stamp) {
  return to_cloud(optical_points(f), static_cast<std::uint32_t>(f.width()),
                  static_cast<std::uint32_t>(f.height()), frame, stamp);
}

int run(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  const std::string robot = pnh.param<std::string>("robot", "tb0");
  const int index = pnh.param("index", 0);
  const int robots = pnh.param("robots", 1);
  const int seed = pnh.param("seed", 0);
  const std::string scene_spec = pnh.param<std::string>("scene", "builtin:empty_square");
  const std::string method = pnh.param<std::string>("method", "full");
  const std::string config_file = pnh.param<std::string>("config", OMTSCAN_TURTLEBOT_CONFIG);
  const bool publish_clock = pnh.param("publish_clock", false);
  const double clock_rate = pnh.param("clock_rate", 4.0);
  const double clock_step = pnh.param("clock_step", 0.02);
  const double physics_rate = pnh.param("physics_rate_hz", 25.0);
  const double cloud_rate = pnh.param("cloud_rate_hz", 4.0);
  const double max_range = pnh.param("max_range", 6.0);
  const double stop_pose_after = pnh.param("stop_pose_after_s", -1.0);
  const std::string report = pnh.param<std::string>("report", "");
  const bool physical = pnh.param("physical", true);
  const std::vector<std::string> team = split_names(pnh.param<std::string>("team", robot));
  if (clock_rate <= 0 || clock_step <= 0 || physics_rate <= 0 || cloud_rate <= 0) {
    throw InvalidArgument(
        "clock_rate, clock_step, physics_rate_hz and cloud_rate_hz must be positive");
  }

  // Topics and frames: the deployment file, with this robot as the only namespace.
  const TurtlebotConfig tc =
      load_turtlebot_config(config_file, {fmt::format("team.namespaces=[{}]", robot)});
  RunSpec spec;
  spec.method = method;
  spec.scene = scene_spec;
  spec.robots = std::max(1, robots);
  spec.seed = static_cast<std::uint64_t>(std::max(0, seed));
  spec.overrides = tc.run_config_overrides();
  spec.overrides.erase(
      spec.overrides.begin());  // robots.count is the team's, not this namespace list's
  // The run config omtscan_ros is given (start spread, robot height): the same starts and bodies.
  for (const std::string& o : list_param(pnh, "overrides")) spec.overrides.push_back(o);
  const ResolvedConfig cfg = resolve_run_config(
      spec, run_config_schema(), config_search_paths(pnh.param<std::string>("config_dir", "")));
  EpisodeWorld world = load_episode_world(cfg, scene_spec, false);
  Pose2 start = world.starts.at(static_cast<std::size_t>(std::clamp(index, 0, robots - 1)));
  start.x = pnh.param("start_x", start.x);
  start.y = pnh.param("start_y", start.y);
  start.theta = pnh.param("start_yaw", start.theta);

  sim::DepthCameraOptions co = world.camera;
  co.max_range = max_range;
  const sim::DepthCamera camera(world.caster, world.scene.floor_z, co);
  Rng noise = Rng(static_cast<std::uint64_t>(std::max(0, seed))).split("fake/" + robot + "/noise");
  FakeBaseOptions bo;
  bo.radius = tc.radius;
  bo.pan = tc.camera == CameraMount::kPan;
  FakeBase base(start, *world.collider, bo);
  std::mutex mu;
  const double body_height = cfg.params("robots").get_double("height");
  std::map<std::string, Point2> bodies;  // the teammates' bodies, last heard (under mu)
  // The teammates' bodies as the sensors see them: upright cylinders on the floor.
  const auto teammate_bodies = [&] {
    std::vector<TeammateBody> out;
    for (const auto& [name, c] : bodies) {
      out.push_back({static_cast<int>(out.size()) + 1, c, tc.radius, world.scene.floor_z,
                     world.scene.floor_z + body_height});
    }
    return out;
  };

  const std::string map_frame = tc.frame(tc.map_frame, 0), base_frame = tc.frame(tc.base_frame, 0);
  const std::string optical_frame = tc.frame(tc.camera_frame, 0);
  const std::string link_frame = optical_frame + "_link";  // the pan unit's body frame (x forward)
  const std::string range_frame = tc.frame("{ns}/range_link", 0);
  const sim::RangeSensorOptions range_options = range_sensor_options(cfg);
  const bool sweeps = range_options.enabled && !tc.topics.range_cloud.empty();
  if (sweeps) range_options.validate();
  ROS_INFO("fake %s: %s, start (%.2f, %.2f, %.2f), frames %s -> %s -> %s", robot.c_str(),
           world.scene.name.c_str(), start.x, start.y, start.theta, map_frame.c_str(),
           base_frame.c_str(), optical_frame.c_str());

  // The clock (one fake only), from a wall-paced thread, in lockstep: it never runs more than
  // clock_lead_s ahead of the slowest fake's physics (as Gazebo slows down when it cannot keep up),
  // so a loaded machine slows the simulation instead of making poses look stale. A fake silent
  // for 2 s of wall time (gone) is no longer waited for.
  struct Heartbeat {
    double sim = 0.0;
    ros::WallTime wall;
  };
  std::mutex hb_mu;
  std::map<std::string, Heartbeat> heartbeats;
  std::vector<ros::Subscriber> hb_subs;
  std::thread clock_thread;
  if (publish_clock) {
    for (const std::string& other : split_names(pnh.param<std::string>("lockstep", robot))) {
      hb_subs.push_back(nh.subscribe<std_msgs::Float64>(
          other + "/fake/heartbeat", 5, [&, other](const std_msgs::Float64::ConstPtr& m) {
            std::lock_guard<std::mutex> lock(hb_mu);
            heartbeats[other] = {m->data, ros::WallTime::now()};
          }));
    }
    const double lead = pnh.param("clock_lead_s", 0.1);
    clock_thread = std::thread([&, clock_rate, clock_step, lead] {
      ros::Publisher pub = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
      ros::WallTime next = ros::WallTime::now();
      for (long k = 0; !g_stop && ros::ok(); ++k) {
        const double t = 1.0 + k * clock_step;  // time 0 means "no time yet" to ROS
        for (bool ready = false; !ready && !g_stop && ros::ok();) {
          ready = true;
          std::lock_guard<std::mutex> lock(hb_mu);
          const ros::WallTime now = ros::WallTime::now();
          for (const auto& [name, h] : heartbeats) {
            if (h.sim < t - lead && (now - h.wall).toSec() < 2.0) ready = false;
          }
          if (!ready) ros::WallDuration(0.0005).sleep();
        }
        rosgraph_msgs::Clock c;
        c.clock = ros::Time(t);
        pub.publish(c);
        next += ros::WallDuration(clock_step / clock_rate);
        const ros::WallTime now = ros::WallTime::now();
        if (next < now) next = now;  // after a wait: no burst to catch up
        (next - now).sleep();
      }
    });
  }

  tf2_ros::TransformBroadcaster tf;
  tf2_ros::StaticTransformBroadcaster static_tf;
  static_tf.sendTransform(std::vector<geometry_msgs::TransformStamped>{
      transform(
          link_frame, optical_frame, ros::Time(0), 0, 0, 0,
          [] {
            geometry_msgs::Quaternion q;  // body (x forward, z up) -> optical (z forward, y down)
            q.x = -0.5, q.y = 0.5, q.z = -0.5, q.w = 0.5;
            return q;
          }()),
      transform(base_frame, range_frame, ros::Time(0), 0, 0, range_options.height, yaw_q(0.0))});
  ros::Publisher heartbeat_pub = nh.advertise<std_msgs::Float64>(robot + "/fake/heartbeat", 5);
  ros::Publisher body_pub = nh.advertise<geometry_msgs::Pose2D>(robot + "/fake/body", 5);
  std::vector<ros::Subscriber> body_subs;
  for (const std::string& other : team) {
    if (!physical || other == robot) continue;
    body_subs.push_back(nh.subscribe<geometry_msgs::Pose2D>(
        other + "/fake/body", 5,
        [&, other](const geometry_msgs::Pose2D::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mu);
          bodies[other] = {m->x, m->y};
          std::vector<Point2> centres;
          for (const auto& [name, c] : bodies) centres.push_back(c);
          base.set_teammates(std::move(centres));
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
  }
  ros::Publisher odom_pub = nh.advertise<nav_msgs::Odometry>(tc.resolve(tc.topics.odometry, 0), 5);
  ros::Publisher cloud_pub =
      nh.advertise<sensor_msgs::PointCloud2>(tc.resolve(tc.topics.cloud, 0), 1);
  ros::Publisher range_pub;
  if (sweeps)
    range_pub = nh.advertise<sensor_msgs::PointCloud2>(tc.resolve(tc.topics.range_cloud, 0), 2);
  ros::Publisher bumper_pub;
  if (!tc.topics.bumper.empty())
    bumper_pub = nh.advertise<std_msgs::Bool>(tc.resolve(tc.topics.bumper, 0), 5, true);
  ros::Subscriber cmd_sub = nh.subscribe<geometry_msgs::Twist>(
      tc.resolve(tc.topics.cmd_vel, 0), 5,
      [&](const geometry_msgs::Twist::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mu);
        base.command(m->linear.x, m->angular.z, ros::Time::now().toSec());
      },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  ros::Subscriber pan_sub = nh.subscribe<std_msgs::Float64>(
      tc.resolve(tc.topics.camera_yaw, 0), 5, [&](const std_msgs::Float64::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mu);
        if (std::isfinite(m->data)) base.pan_command(m->data);
      });

  // Wait for the clock (this fake's own, or another's).
  while (!g_stop && ros::ok() && (!ros::Time::isValid() || ros::Time::now().isZero())) {
    ros::WallDuration(0.01).sleep();
  }
  const double t_start = ros::Time::now().toSec();
  double last_physics = t_start, pose_until = t_start;
  long clouds = 0, poses = 0, range_scans = 0;
  std::optional<Point2> last_sweep;  // where the last range sweep was taken
  std::optional<Pose2> fault_pose;   // where the robot was when its pose stopped
  bool last_bumper = false;
  if (bumper_pub) {
    std_msgs::Bool b;
    b.data = false;
    bumper_pub.publish(b);
  }

  ros::Timer physics =
      nh.createTimer(ros::Duration(1.0 / physics_rate), [&](const ros::TimerEvent&) {
        const ros::Time now = ros::Time::now();
        Pose2 p;
        double pan = 0.0;
        bool bump = false;
        {
          std::lock_guard<std::mutex> lock(mu);
          // Two timer events within one clock tick (the clock comes in steps): one TF per stamp.
          if (now.toSec() <= last_physics) return;
          const double dt = std::clamp(now.toSec() - last_physics, 0.0, 0.1);
          last_physics = now.toSec();
          const int contacts = base.robot_contacts();
          if (base.step(dt, now.toSec())) {
            ROS_WARN("fake %s: %s at (%.2f, %.2f): move refused", robot.c_str(),
                     base.robot_contacts() > contacts ? "robot contact" : "collision",
                     base.pose().x, base.pose().y);
          }
          p = base.pose();
          pan = base.pan();
          bump = base.bumper();
        }
        const bool publish_pose = stop_pose_after < 0 || now.toSec() - t_start < stop_pose_after;
        std::vector<geometry_msgs::TransformStamped> ts;
        if (publish_pose)
          ts.push_back(transform(map_frame, base_frame, now, p.x, p.y, 0.0, yaw_q(p.theta)));
        ts.push_back(transform(base_frame, link_frame, now, 0.0, 0.0, tc.mount_height, yaw_q(pan)));
        tf.sendTransform(ts);
        if (publish_pose) {
          nav_msgs::Odometry o;
          o.header.frame_id = map_frame;
          o.header.stamp = now;
          o.child_frame_id = base_frame;
          o.pose.pose.position.x = p.x;
          o.pose.pose.position.y = p.y;
          o.pose.pose.orientation = yaw_q(p.theta);
          odom_pub.publish(o);
          ++poses;
          pose_until = now.toSec();
        } else if (!fault_pose) {
          fault_pose = p;
          ROS_WARN("fake %s: fault injection: no more poses from t = %.1f s", robot.c_str(),
                   pose_until - t_start);
        }
        geometry_msgs::Pose2D body;  // where the body is, whatever the pose topics say
        body.x = p.x;
        body.y = p.y;
        body.theta = p.theta;
        body_pub.publish(body);
        std_msgs::Float64 hb;  // this fake has simulated up to now (the clock's lockstep)
        hb.data = now.toSec();
        heartbeat_pub.publish(hb);
        if (bumper_pub && bump != last_bumper) {
          std_msgs::Bool b;
          b.data = bump;
          bumper_pub.publish(b);
          last_bumper = bump;
        }
      });

  ros::Timer capture = nh.createTimer(ros::Duration(1.0 / cloud_rate), [&](const ros::TimerEvent&) {
    if (cloud_pub.getNumSubscribers() == 0) return;
    Pose2 cam;
    ros::Time stamp;
    std::vector<TeammateBody> req_bodies;
    {
      std::lock_guard<std::mutex> lock(mu);
      cam = {base.pose().x, base.pose().y, base.camera_yaw()};
      stamp = ros::Time(last_physics);  // the pose of the last TF sent
      req_bodies = teammate_bodies();
    }
    sim::CaptureRequest req;
    req.pose = cam;
    req.robot = 0;  // the bodies are the teammates' (ids from 1)
    req.bodies = std::move(req_bodies);
    req.stamp_s = stamp.toSec();
    req.rng = &noise;
    const sim::DepthCapture c = camera.capture(req);
    cloud_pub.publish(to_cloud(c.frame, optical_frame, stamp));
    ++clouds;
  });

  // Range sweeps where the base stands at the last TF sent, as the simulated team takes them.
  ros::Timer sweep_timer;
  if (sweeps) {
    sweep_timer = nh.createTimer(ros::Duration(1.0 / physics_rate), [&](const ros::TimerEvent&) {
      Pose2 at;
      ros::Time stamp;
      std::vector<TeammateBody> sweep_bodies;
      {
        std::lock_guard<std::mutex> lock(mu);
        at = base.pose();
        stamp = ros::Time(last_physics);
        sweep_bodies = teammate_bodies();
      }
      if (last_sweep && distance(at.position(), *last_sweep) < range_options.trigger_distance)
        return;
      if (range_pub.getNumSubscribers() == 0) return;
      const std::vector<Vec3> hits =
          sim::range_sweep(*world.caster, world.scene.floor_z, at, range_options, sweep_bodies, 0);
      range_pub.publish(to_cloud(points_in_sensor_frame(hits, at, range_options.height),
                                 static_cast<std::uint32_t>(hits.size()), 1, range_frame, stamp));
      last_sweep = at.position();
      ++range_scans;
    });
  }

  while (!g_stop && ros::ok())
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
  physics.stop();
  sweep_timer.stop();
  capture.stop();
  if (clock_thread.joinable()) clock_thread.join();

  const Pose2 end = base.pose();
  ROS_INFO(
      "fake %s: %d collisions, %d robot contacts, %.1f m driven, %ld clouds, poses until "
      "t = %.1f s",
      robot.c_str(), base.collisions(), base.robot_contacts(), base.odometer(), clouds,
      pose_until - t_start);
  if (!report.empty()) {
    nlohmann::json j{{"robot", robot},
                     {"collisions", base.collisions()},
                     {"robot_contacts", base.robot_contacts()},
                     {"odometer_m", base.odometer()},
                     {"clouds", clouds},
                     {"range_scans", range_scans},
                     {"pose_messages", poses},
                     {"poses_until_s", pose_until - t_start},
                     {"sim_time_s", ros::Time::now().toSec() - t_start},
                     {"start", {start.x, start.y, start.theta}},
                     {"end", {end.x, end.y, end.theta}}};
    if (fault_pose) j["pose_at_fault"] = {fault_pose->x, fault_pose->y, fault_pose->theta};
    write_file_atomic(report, j.dump(2) + "\n");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "omtscan_fake_turtlebot", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  omtscan::init_logging(omtscan::Verbosity::kQuiet);
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  int code = 1;
  try {
    code = run(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL("omtscan_fake_turtlebot: %s", e.what());
  }
  ros::shutdown();
  return code;
}
