#include "scanner/loop/run_config.hpp"

#include <fmt/format.h>

#include <optional>

#include "core/error.hpp"
#include "scanner/loop/planner.hpp"
#include "scanner/loop/scan_loop.hpp"
#include "scanner/mapping/map_options.hpp"
#include "scanner/tasks/registries.hpp"
#include "solvers/registries.hpp"

namespace omtscan {

namespace {

std::string default_if_registered(const FamilyInfo& f, const std::string& name) {
  return f.find(name) ? name : std::string();
}

// "section.key" of a resolved config, or nothing when this config has no such value (a family
// switched off, a back-end without that parameter).
std::optional<double> number(const ResolvedConfig& c, const std::string& key) {
  const auto dot = key.find('.');
  const std::string section = key.substr(0, dot), name = key.substr(dot + 1);
  if (!c.has(section) || !c.params(section).has(name)) return std::nullopt;
  return c.params(section).get_double(name);
}

// a < b (strict) or a <= b between two parameters.
ConfigConstraint ordered(std::string a, std::string b, bool strict) {
  return {{a, b}, [a, b, strict](const ResolvedConfig& c) -> std::string {
            const auto x = number(c, a), y = number(c, b);
            if (!x || !y || (strict ? *x < *y : *x <= *y)) return {};
            return fmt::format("{} ({}) must be {} {} ({})", a, format_value(*x),
                               strict ? "<" : "<=", b, format_value(*y));
          }};
}

// What the typed options and the back-ends' own checks refuse, so that a config the schema passes
// is one that the planner, the loop and the maps accept (rules not stated above land here).
std::string options_refuse(const ResolvedConfig& c) {
  try {
    (void)map_options_from_config(c);
    (void)scan_state_options_from_config(c);
    (void)PlannerOptions::from_config(c);
    (void)ScanLoopOptions::from_config(c);
    for (const char* family : {"assignment", "routing", "dispatch", "smoothing", "coordination"}) {
      if (!c.has(family)) continue;
      const ResolvedSection& s = c.section(family);
      const std::string f = family;
      if (f == "assignment") (void)assigner_registry().create(s.backend, s.params);
      if (f == "routing") (void)sequencer_registry().create(s.backend, s.params);
      if (f == "dispatch") (void)dispatcher_registry().create(s.backend, s.params);
      if (f == "smoothing") (void)smoother_registry().create(s.backend, s.params);
      if (f == "coordination") (void)coordinator_registry().create(s.backend, s.params);
    }
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

}  // namespace

std::vector<FamilyInfo> all_families() {
  return {task_source_registry().info(), assigner_registry().info(), sequencer_registry().info(),
          dispatcher_registry().info(),  smoother_registry().info(), coordinator_registry().info()};
}

ConfigSchema run_config_schema() {
  using P = ParamSpec;
  ConfigSchema s;
  s.add_section("run", "bookkeeping of one run",
                {P::integer("seed", 0, 0, std::nullopt, "seed of every random stream of the run")});
  s.add_section(
      "robots", "the team",
      {P::integer("count", 3, 1, 1000, "number of robots R"),
       P::real("speed", 0.3, 1e-3, 10.0, "linear speed in m/s (all robots)"),
       P::real_list("speeds", {}, 1e-3, 10.0,
                    "per-robot speeds in m/s, one per robot (a heterogeneous team; empty: speed "
                    "for all)"),
       P::real("radius", 0.18, 0.01, 2.0, "footprint radius in m (Turtlebot 2)"),
       P::real("height", 0.5, 0.01, 5.0,
               "body height in m: what other robots' sensors see of this one (physical teams)"),
       P::boolean("physical", true,
                  "robots see each other (bodies in every camera and lidar, filtered out of "
                  "the maps) and cannot drive through each other; false: they pass through and "
                  "are invisible to each other (the paper's simulation, for ablation)"),
       P::real("stop_gap", 0.1, 0.0, 5.0,
               "physical teams: a robot holds while a teammate's disc is this close ahead, m "
               "(routes keep 0.1 m more off teammates standing still)"),
       P::real("start_spread", 1.0, 1e-3, 100.0,
               "robots start within this distance of the start point, m"),
       P::real("start_clearance", 0.6, 0.0, 10.0,
               "no obstacle this near a start (the camera cannot see low furniture beside it), m"),
       P::real("max_yaw_rate_deg", 90.0, 1.0, 3600.0, "camera yaw rate limit, deg/s")});
  s.add_section(
      "sensor", "depth camera (Xtion / Kinect v1)",
      {P::integer("width", 640, 8, 4096, "native image width, px"),
       P::integer("height", 480, 8, 4096, "native image height, px"),
       P::real("fx", 570.3, 1.0, 1e5, "focal length x at native size, px"),
       P::real("fy", 570.3, 1.0, 1e5, "focal length y at native size, px"),
       P::integer("downsample", 4, 1, 64, "simulate at width/downsample x height/downsample"),
       P::real("mount_height", 1.1, 0.05, 5.0, "scanner height h_s above the floor, m"),
       P::real("min_range", 0.2, 0.0, 100.0, "depth kept for fusion from, m"),
       P::real("max_range", 3.0, 0.01, 100.0, "depth kept for fusion up to, m"),
       P::boolean("noise", true, "ICL-NUIM depth noise (Handa et al. 2014)"),
       P::real("edge_filter", 0.1, 0.0, 10.0,
               "drop pixels between a nearer and a farther neighbour, both off by more than this "
               "fraction (mixed pixels at edges; 0: off)")});
  s.add_section(
      "range_sensor",
      "lidar low on each simulated robot (VLP-16 style); hits in the obstacle band are occupied "
      "floor",
      {P::boolean("enabled", true,
                  "sweep it (the camera at h_s misses low furniture and table tops close by)"),
       P::real("height", 0.35, 0.0, 5.0, "sensor centre above the floor, m"),
       P::integer("rings", 16, 1, 1024, "beam elevations, evenly over the vertical field of view"),
       P::real("vertical_fov_deg", 30.0, 0.0, 179.0, "vertical field of view, deg"),
       P::integer("beams", 360, 1, 100000, "azimuths per ring, evenly over 360 deg"),
       P::real("max_range", 5.0, 0.01, 100.0, "beams without a return this near report nothing, m"),
       P::real("trigger_distance", 0.2, 0.0, 100.0, "sweep after moving this far, m")});
  s.add_section(
      "maps", "occupancy, TSDF, 2D projection, validness",
      {P::real("occupancy_resolution", 0.1, 0.01, 1.0, "OctoMap voxel size, m"),
       P::real("tsdf_voxel", 0.05, 0.005, 1.0, "TSDF voxel size, m"),
       P::real("tsdf_truncation", 0.15, 0.01, 5.0, "TSDF truncation distance, m"),
       P::real("band_min", 0.1, 0.0, 5.0, "lower edge of the obstacle height band, m"),
       P::real("band_max", 1.5, 0.0, 10.0, "upper edge of the obstacle height band, m"),
       P::real("seen_min", 0.5, 0.0, 10.0,
               "a free cell counts as seen once its column is known from this height to "
               "band_max (physical teams look ahead where a path enters unseen cells), m"),
       P::real("overhang_reach", 0.5, 0.0, 5.0,
               "physical teams: unseen free cells this close to an overhang (a table top seen "
               "above the lidar, nothing below seen_min) are not driven through until seen, m"),
       P::integer(
           "near_obstacle_cost", 3, 1, 255,
           "route cost factor of cells within robot radius + one cell of an obstacle (1: off)"),
       P::integer("yaw_bins", 72, 4, 720, "view-angle discretisation of the validness map"),
       P::real("validness_sigma", 0.6, 0.01, 10.0, "angle falloff sigma of validness, rad"),
       P::real("d_min", 0.5, 0.0, 100.0, "valid scanning range from, m"),
       P::real("d_max", 3.0, 0.0, 100.0, "valid scanning range up to, m"),
       P::real("d_inf", 6.0, 0.0, 100.0, "validness falls to 0 at this distance, m"),
       P::text("scene_region", "box", {"box", "floor"},
               "simulated scenes: what confines the scan: box (the box around the scene's "
               "walls) or floor (the scene's floor and 0.3 m around it, so that a yard inside the "
               "box of an L-shaped building is not driven into through an open door)")});
  s.add_section(
      "loop", "the scan-and-plan loop",
      {P::real("horizon_s", 15.0, 0.1, 3600.0, "planning horizon: execute at most this long, s"),
       P::real("termination_threshold", 1.5, 0.0, 1e6,
               "stop when no reachable task has more importance, m^2"),
       P::integer("max_intervals", 200, 1, 100000, "safety cap on planning intervals"),
       P::real("max_sim_time_s", 3600.0, 1.0, 1e7, "safety cap on simulated time, s"),
       P::real("trigger_distance", 0.2, 1e-3, 100.0, "capture a frame after moving this far, m"),
       P::real("trigger_angle_deg", 60.0, 0.01, 360.0,
               "capture a frame after turning this far, deg"),
       P::real("dt", 0.05, 1e-3, 1.0, "simulation step, s"),
       P::boolean("initial_scan", true,
                  "every robot turns 360 deg at its start before the first plan"),
       P::text("interval_end", "first_finished", interval_end_choices(),
               "when an interval ends before its horizon: first_finished (the paper: as soon as "
               "one robot has done its tasks, every robot replans), all_finished (once every "
               "robot has), each_finished (as soon as one has, but only robots without work get "
               "new plans; the others keep theirs)"),
       P::real("keep_margin", -1.0, -1.0, 100.0,
               "first_finished: a robot keeps the rest of its plan at a replan unless the new "
               "one brings more than (1 + margin) times the importance per metre (< 0: off, the "
               "paper)"),
       P::real("recheck_views_s", 0.0, 0.0, 3600.0,
               "this often each driving robot's next task view is re-scored on the scan so far; "
               "one no longer above the termination threshold ends the robot's plan there (0: "
               "off, the paper)"),
       P::real("unseen_look_m", 1.5, 0.0, 100.0,
               "physical teams: a driving robot whose disc would within this many metres of its "
               "path cover floor not yet seen at every height, its camera turned away, stops "
               "and looks there first (0: off), m"),
       P::boolean("voxel_cell_reach", true,
                  "physical teams: a band voxel a frame newly finds occupied blocks a path that "
                  "comes within the radius plus half its cell's diagonal of its centre (a surface "
                  "anywhere in the cell; the clearance routes keep), and the look before unseen "
                  "floor tests the columns within that of the path; false: within the radius, "
                  "and the radius plus half a cell (the rule before session 16)")});
  s.add_section(
      "faults",
      "fault injection for tests (omtscan scan --stale-robot/--stale-after): recorded "
      "and hashed like every other setting",
      {P::integer("stale_robot", -1, -1, 999, "this robot's pose stops updating (-1: none)"),
       P::real("stale_after_s", 0.0, 0.0, 1e7, "... from this simulated time on, s")});
  s.add_section(
      "path", "route sampling and smoothing energy",
      {P::real("spacing", 0.1, 0.01, 2.0, "distance between route samples, m"),
       P::real("lambda", 10.0, 0.0, 1e6, "weight of the task anchors in the smoothing energy"),
       P::real("look_ahead", 1.5, 0.0, 100.0,
               "physical teams: where a path enters floor not yet seen at every height, the "
               "camera looks along it from this far before (0: off), m")});
  const FamilyInfo tasks = task_source_registry().info();
  const FamilyInfo assign = assigner_registry().info();
  const FamilyInfo route = sequencer_registry().info();
  const FamilyInfo dispatch = dispatcher_registry().info();
  const FamilyInfo smooth = smoother_registry().info();
  s.add_family("tasks", "task extraction", tasks, default_if_registered(tasks, "views"));
  // No defaults here: a method names either assignment + routing or one joint dispatcher.
  s.add_family("assignment", "assignment of tasks to robots", assign, "");
  s.add_family("routing", "order of each robot's tasks", route, "");
  s.add_family("dispatch", "joint assignment and routing (replaces assignment + routing)", dispatch,
               "");
  s.add_family("smoothing", "path optimisation", smooth, default_if_registered(smooth, "ipopt"));
  const FamilyInfo coordinate = coordinator_registry().info();
  s.add_family("coordination",
               "the team's timed paths made safe to execute together (physical teams only)",
               coordinate, default_if_registered(coordinate, "priority_reservations"));

  // Rules between values. Each is checked when a config loads, so that `config check`, `scan`,
  // sweeps and omtscan_ros refuse the same configs with the same message.
  for (const ConfigConstraint& c :
       {ordered("sensor.min_range", "sensor.max_range", true),
        ordered("maps.band_min", "maps.band_max", true), ordered("maps.d_min", "maps.d_max", false),
        ordered("maps.d_max", "maps.d_inf", true),
        ordered("maps.tsdf_voxel", "maps.tsdf_truncation", false),
        ordered("tasks.z_min", "tasks.z_max", true), ordered("loop.dt", "loop.horizon_s", false)})
    s.add_constraint(c.keys, c.check);
  s.add_constraint({"maps.d_min"}, [](const ResolvedConfig& c) -> std::string {
    const auto d = number(c, "maps.d_min");
    return d && !(*d > 0.0) ? "maps.d_min must be > 0" : "";
  });
  s.add_constraint({"robots.count", "robots.speeds"}, [](const ResolvedConfig& c) -> std::string {
    const auto& speeds = c.params("robots").get_reals("speeds");
    const auto count = c.params("robots").get_int("count");
    if (speeds.empty() || static_cast<std::int64_t>(speeds.size()) == count) return {};
    return fmt::format("{} speeds given for {} robots (robots.count); give one per robot",
                       speeds.size(), count);
  });
  s.add_constraint({"assignment.backend", "routing.backend", "dispatch.backend"},
                   [](const ResolvedConfig& c) -> std::string {
                     if (c.has("dispatch") && (c.has("assignment") || c.has("routing")))
                       return fmt::format(
                           "dispatch '{}' assigns and routes jointly: it cannot be combined with "
                           "an assignment or routing back-end (set their backend: null)",
                           c.section("dispatch").backend);
                     return {};
                   });
  s.add_constraint(
      {"assignment.backend", "routing.backend", "dispatch.backend"},
      [](const ResolvedConfig& c) -> std::string {
        if (!c.has("dispatch") && (!c.has("assignment") || !c.has("routing")))
          return "no planner back-ends: choose assignment and routing back-ends, or one dispatch "
                 "back-end";
        return {};
      },
      /*runnable_only=*/true);
  s.add_constraint({"tasks.backend", "smoothing.backend"},
                   [](const ResolvedConfig& c) -> std::string {
                     if (!c.has("tasks")) return "no task source chosen (tasks.backend)";
                     if (!c.has("smoothing")) return "no smoother chosen (smoothing.backend)";
                     return {};
                   });
  s.add_constraint({"robots.count", "faults.stale_robot"},
                   [](const ResolvedConfig& c) -> std::string {
                     const auto robot = c.params("faults").get_int("stale_robot");
                     const auto count = c.params("robots").get_int("count");
                     if (robot < count) return {};
                     return fmt::format(
                         "faults.stale_robot ({}) must be < robots.count ({}): the "
                         "team has robots 0..{}",
                         robot, count, count - 1);
                   });
  // Without the first turn the robots have seen nothing when the first plan is made: no floor, no
  // task, a run of 0 frames that looked like a success.
  s.add_constraint({"loop.initial_scan"}, [](const ResolvedConfig& c) -> std::string {
    return c.params("loop").get_bool("initial_scan")
               ? ""
               : "false is not supported: the loop plans on what the first 360-degree turn saw "
                 "(without it there is no known floor and nothing is scanned)";
  });
  s.add_constraint({}, options_refuse);
  return s;
}

}  // namespace omtscan
