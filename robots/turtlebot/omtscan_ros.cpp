// omtscan_ros: the scan loop over ROS. Loads a method preset and a deployment file
// (config/turtlebot2.yaml), drives the robots of the team through TurtlebotTeam, shows markers and
// the floor map, and writes map.bt, reconstruction.ply, paths.csv, paths.png and run.json into
// ~out at the end (run.interrupted.json when stopped early). Honours /use_sim_time.
//
// Private parameters: ~config (deployment YAML), ~config_overrides (section.key=value list for
// it), ~namespaces ("tb0,tb1": replaces team.namespaces), ~method (preset name or YAML path),
// ~seed, ~overrides (section.key=value list for the run config), ~out, ~evaluation_scene (a scene
// spec: measure completeness against its ground truth, for simulation), ~autostart (else wait
// for the ~start service), ~config_dir (extra method search folder).
// Services: /omtscan/start, /omtscan/stop (std_srvs/Trigger). SIGINT or SIGTERM stop the scan
// cleanly: the loop ends at the next step, the robots are stopped, and what was scanned is written.
#include <fmt/format.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <optional>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/text.hpp"
#include "robots/turtlebot/ros_params.hpp"
#include "robots/turtlebot/ros_publishers.hpp"
#include "robots/turtlebot/turtlebot_config.hpp"
#include "robots/turtlebot/turtlebot_team.hpp"
#include "run/config_paths.hpp"
#include "run/episode.hpp"
#include "run/run_spec.hpp"
#include "scanner/loop/run_config.hpp"

#ifndef OMTSCAN_TURTLEBOT_CONFIG
#define OMTSCAN_TURTLEBOT_CONFIG ""
#endif

namespace {

std::atomic<bool> g_stop{false};
std::atomic<bool> g_start{false};
extern "C" void on_signal(int) {
  g_stop = true;
}

bool on_start(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  res.success = !g_start.exchange(true);
  res.message = res.success ? "scan started" : "already started";
  return true;
}

bool on_stop(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  g_stop = true;
  res.success = true;
  res.message = "stopping: the scan ends at the next step and writes what it has";
  return true;
}

int run(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  using namespace omtscan;
  using namespace omtscan::turtlebot;
  const std::string config_file = pnh.param<std::string>("config", OMTSCAN_TURTLEBOT_CONFIG);
  const std::string method = pnh.param<std::string>("method", "full");
  const int seed = pnh.param("seed", 0);
  const std::string out = pnh.param<std::string>("out", "omtscan_out");
  const std::string scene = pnh.param<std::string>("evaluation_scene", "");
  const bool autostart = pnh.param("autostart", true);
  const std::string config_dir = pnh.param<std::string>("config_dir", "");

  std::vector<std::string> tb_overrides = list_param(pnh, "config_overrides");
  if (const std::string ns = pnh.param<std::string>("namespaces", ""); !ns.empty()) {
    const std::vector<std::string> names = split_names(ns);
    tb_overrides.push_back(fmt::format("team.namespaces=[{}]", fmt::join(names, ", ")));
  }
  const TurtlebotConfig tc = load_turtlebot_config(config_file, tb_overrides);
  RunSpec spec;
  spec.method = method;
  spec.scene = scene;
  spec.robots = static_cast<int>(tc.namespaces.size());
  spec.seed = static_cast<std::uint64_t>(std::max(0, seed));
  spec.overrides = tc.run_config_overrides();
  for (const std::string& o : list_param(pnh, "overrides")) spec.overrides.push_back(o);
  const ResolvedConfig cfg =
      resolve_run_config(spec, run_config_schema(), config_search_paths(config_dir));
  ROS_INFO("omtscan_ros: method %s, seed %d, robots %s, config %s (run config %s)", method.c_str(),
           seed, fmt::format("{}", fmt::join(tc.namespaces, ",")).c_str(), config_file.c_str(),
           cfg.hash().c_str());

  // Services and the stop flag on the global queue, served by their own thread.
  ros::AsyncSpinner spinner(1);
  spinner.start();
  ros::ServiceServer start_srv = nh.advertiseService("omtscan/start", &on_start);
  ros::ServiceServer stop_srv = nh.advertiseService("omtscan/stop", &on_stop);
  const TurtlebotTeam* team_ptr = nullptr;  // set once the team exists
  const auto should_stop = [&team_ptr] {
    return g_stop.load() || !ros::ok() || (team_ptr && team_ptr->clock_lost());
  };

  std::optional<EpisodeWorld> world;
  if (!scene.empty()) {
    ROS_INFO("omtscan_ros: measuring against the ground truth of %s", scene.c_str());
    world = load_episode_world(cfg, scene);
  }
  TurtlebotTeam team(team_options(tc, cfg), should_stop);
  team_ptr = &team;
  RosPublishers pubs(nh, "omtscan", tc.map_frame, team, tc.mount_height, should_stop);
  if (!autostart) {
    pubs.status("waiting for /omtscan/start");
    ROS_INFO("omtscan_ros: waiting for a call of /omtscan/start");
    while (!g_start && !should_stop()) ros::WallDuration(0.05).sleep();
  }
  const std::vector<int> missing = team.wait_for_poses();
  for (int i : missing)
    ROS_WARN("omtscan_ros: %s has no pose yet; it is left out until one arrives",
             team.name(i).c_str());
  if (static_cast<int>(missing.size()) == team.size())
    throw Error("no robot reports a pose; nothing to scan with");

  EpisodeOptions opt;
  opt.scene = scene;
  opt.method = std::filesystem::path(method).extension() == ".yaml"
                   ? std::filesystem::path(method).stem().string()
                   : method;
  opt.out_dir = out;
  opt.progress = true;
  opt.should_stop = should_stop;
  opt.observer = &pubs;
  pubs.status("scanning");
  const EpisodeReport rep = run_episode_with_team(cfg, opt, team, world ? &*world : nullptr);
  team.shutdown();

  const EpisodeMetrics& m = rep.metrics;
  pubs.status("done: " + m.termination_reason);
  const std::string quality =
      world ? fmt::format(", completeness {:.1f} %", m.completeness_pct) : std::string();
  ROS_INFO(
      "omtscan_ros: %s after %.1f s, %d intervals, %d frames, %.1f m driven, %d collisions, %d "
      "robot contacts, %d stale events, %.1f robot-s held or waiting, %d teammate pixels "
      "dropped%s",
      m.termination_reason.c_str(), m.sim_time_s, m.intervals, m.frames, m.energy_m, m.collisions,
      m.robot_contacts, m.stale_events, m.coordination_wait_s, m.teammate_pixels_dropped,
      quality.c_str());
  for (int i = 0; i < team.size(); ++i) {
    const RobotCounters c = team.counters(i);
    ROS_INFO(
        "omtscan_ros: %s: poses %ld accepted %ld rejected, clouds %ld (%ld rejected), %ld frames, "
        "range scans %ld (%ld rejected), task views %d (%d skipped), safety holds %ld, "
        "deadlocks %d",
        team.name(i).c_str(), c.poses_accepted, c.poses_rejected, c.clouds_received,
        c.clouds_rejected, c.frames, c.range_scans, c.range_scans_rejected, c.task_views_done,
        c.task_views_skipped, c.safety_holds, c.deadlocks);
  }
  ROS_INFO("omtscan_ros: results in %s", out.c_str());
  return rep.result.termination == omtscan::Termination::kStopped ? 130 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "omtscan_ros", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  omtscan::init_logging(omtscan::Verbosity::kNormal);
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  int code = 1;
  try {
    code = run(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL("omtscan_ros: %s", e.what());
  }
  ros::shutdown();
  return code;
}
