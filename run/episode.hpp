// One complete simulated scan: scene and ground truth, robots placed by seed, the scan loop, the
// metrics of DESIGN section 7 (with a timeline against frames), and the run's files:
// run.json (written last, atomically), paths.csv, map.bt, reconstruction.ply, paths.png and, on
// request, per-interval dumps. `omtscan scan` and the experiment runner both come through here.
#pragma once

#include <filesystem>
#include <functional>
#include <limits>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "robots/sim/depth_camera.hpp"
#include "robots/sim/ground_truth.hpp"
#include "robots/sim/range_sensor.hpp"
#include "robots/sim/scene.hpp"
#include "run/oracle.hpp"
#include "scanner/loop/scan_loop.hpp"
#include "scanner/loop/waste_accounting.hpp"

namespace omtscan {

struct EpisodeOptions {
  std::string scene;                  // scene spec (robots/sim/scene_spec.hpp)
  std::string method;                 // recorded in run.json
  std::filesystem::path out_dir;      // empty: write nothing
  bool dump_intervals = false;        // per-interval data files for the figure scripts
  bool progress = true;               // one line per interval on stderr
  std::function<bool()> should_stop;  // polled between steps (SIGINT)
  LoopObserver* observer = nullptr;   // also told of every plan and interval (ROS markers)
};

struct TimelinePoint {
  int interval = 0;
  double t = 0.0;
  int frames = 0;
  double completeness_pct = 0.0;
  double accuracy_m = 0.0;
  double accuracy_rms_m = 0.0;
};

struct EpisodeMetrics {
  double completeness_pct = 0.0, completeness_all_pct = 0.0, accuracy_m = 0.0, accuracy_rms_m = 0.0;
  double energy_m = 0.0, energy_per_m2 = 0.0, load_balance_cov = 0.0;
  int frames = 0, intervals = 0, collisions = 0, blocked_replans = 0, fallbacks = 0,
      stale_events = 0, robot_contacts = 0;
  // Physical teams: robot-seconds spent waiting (planned waits of the coordination stage as
  // executed, plus holds of the reactive safety layer, also apart), space-time detours, deadlocks
  // stopped to replan, and teammate returns the filter kept out of the maps.
  double coordination_wait_s = 0.0, planned_wait_s = 0.0, safety_hold_s = 0.0;
  int coordination_replans = 0, planned_waits = 0;
  int covered_view_stops = 0;  // loop.recheck_views_s
  int unseen_looks = 0;        // loop.unseen_look_m
  int deadlocks_resolved = 0, teammate_pixels_dropped = 0, teammate_hits_dropped = 0;
  double sim_time_s = 0.0, wall_time_s = 0.0;
  double planning_ms_mean = 0.0, planning_ms_max = 0.0, interval_s_mean = 0.0;
  // Mean OMT objective (compactness + approach + balance) over the intervals whose assignment has a
  // finite one; NaN (null in run.json) when none has (joint dispatchers, or no assignment at all).
  double omt_objective_mean = std::numeric_limits<double>::quiet_NaN();
  int omt_objective_intervals = 0;
  double area_m2 = 0.0;
  // Where the metres went (scanner/loop/waste_accounting.hpp): driven towards task views taken,
  // towards views abandoned, over floor driven before, and with no view ahead; task views handed
  // out, taken and abandoned; robot-seconds neither driving nor turning.
  // The observable surface (run/oracle.hpp; NaN, null in run.json, unless computed: the oracle
  // method): its share of the scannable surface and the completeness against it, %.
  double observable_pct = std::numeric_limits<double>::quiet_NaN();
  double completeness_observable_pct = std::numeric_limits<double>::quiet_NaN();
  double waste_taken_m = 0.0, waste_abandoned_m = 0.0, waste_revisit_m = 0.0, waste_other_m = 0.0;
  int views_planned = 0, views_taken = 0, views_abandoned = 0;
  double idle_robot_s = 0.0;
  /// Metres driven with the robot's centre off the scene's floor (cells of the ground-truth map
  /// outside the area reachable from the start: a yard through an open door, say), where no
  /// surface the metrics count lies; NaN (null) without a simulated world.
  double driven_off_floor_m = std::numeric_limits<double>::quiet_NaN();
  std::string termination_reason;
};

struct EpisodeReport {
  EpisodeResult result;
  EpisodeMetrics metrics;
  std::vector<TimelinePoint> timeline;
  WasteReport waste;
  std::optional<OracleCover> oracle;  // the oracle method: its views and the observable surface
  std::vector<double> path_lengths;   // per robot, m
  std::vector<Pose2> starts;
  std::string config_hash;
};

/// The simulated world of an episode: the scene with its floor at z = 0, its ray caster, the
/// camera options from the config, the ground-truth map, the area reachable from the start, the
/// collider, the seeded start poses and (on request) the surface samples the metrics use.
struct EpisodeWorld {
  Scene scene;
  std::shared_ptr<const sim::RayCaster> caster;
  sim::DepthCameraOptions camera;
  sim::GroundTruthMap gt_map;
  sim::ReachableArea reach;
  std::shared_ptr<const sim::MeshDiscCollider> collider;
  std::vector<Pose2> starts;      // robots.count poses placed by the run seed
  sim::SurfaceSamples scannable;  // floor and ceiling left out (completeness)
  sim::SurfaceSamples all;        // everything (completeness with floor and ceiling)
};

/// The `range_sensor` section of a run config (the simulated robots' lidar; the fake Turtlebot's).
sim::RangeSensorOptions range_sensor_options(const ResolvedConfig& config);

/// Loads the scene and derives the world. Throws Error subclasses for a bad scene or config.
EpisodeWorld load_episode_world(const ResolvedConfig& config, const std::string& scene_spec,
                                bool with_samples = true);

/// Runs the episode in simulation (SimTeam on load_episode_world) and (with out_dir) writes its
/// files. Throws Error subclasses for bad input (scene, config); ordinary trouble during the run
/// (collisions, unreachable tasks, solver fallbacks, a stale robot) is recorded and the run goes
/// on.
EpisodeReport run_episode(const ResolvedConfig& config, const EpisodeOptions& options);

/// The scan loop with any team (simulated or ROS), then metrics and files. With `world` the
/// reconstruction is measured against its ground truth; without (real robots) completeness and
/// accuracy stay 0, the area is the scanned free floor and paths.png draws the scanned floor.
/// Starts are the team's poses when the loop begins.
EpisodeReport run_episode_with_team(const ResolvedConfig& config, const EpisodeOptions& options,
                                    RobotTeam& team, const EpisodeWorld* world);

/// The metrics object of run.json.
nlohmann::json metrics_json(const EpisodeMetrics& m);

}  // namespace omtscan
