#include "scanner/loop/planner.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <unordered_map>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/rng.hpp"
#include "formulations/assignment/assignment_problem.hpp"
#include "formulations/routing/multi_routing_problem.hpp"
#include "formulations/routing/routing_problem.hpp"
#include "formulations/smoothing/smoothing_problem.hpp"
#include "scanner/loop/scan_loop.hpp"  // planned_route
#include "scanner/tasks/importance.hpp"
#include "scanner/tasks/registries.hpp"
#include "scanner/tasks/task_sources.hpp"
#include "solvers/assignment/assigner.hpp"
#include "solvers/registries.hpp"
#include "solvers/routing/dispatcher.hpp"
#include "solvers/routing/sequencer.hpp"

namespace omtscan {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Unreachable pairs get a large finite cost: routing problems need finite distances, and the
// solvers then never choose such an edge when another exists.
constexpr double kBlocked = 1e6;

DistanceMatrix finite_matrix(const GeodesicOracle& oracle, const std::vector<Point2>& points) {
  const DistanceMatrix d = DistanceMatrix::geodesic(oracle, points);
  return DistanceMatrix::from_function(points.size(), [&](std::size_t i, std::size_t j) {
    const double v = d(i, j);
    return std::isfinite(v) ? v : kBlocked;
  });
}

// The section's parameters, with `seed` set from the run seed when the back-end declares one.
ParamSet seeded(const ResolvedSection& section, std::uint64_t seed) {
  ParamSet params = section.params;
  if (params.has("seed"))
    params.set("seed", static_cast<std::int64_t>(seed & 0x7fffffffffffffffULL));
  return params;
}

// The back-end with the fallback chain declared with it (register_*.cpp).
template <class Interface>
std::unique_ptr<Interface> create_seeded(const Registry<Interface>& registry,
                                         const ResolvedSection& section, std::uint64_t seed) {
  return registry.create_with_fallbacks(section.backend, seeded(section, seed));
}

// "<stage>: <chosen> -> <taken> (<why>)" when the result came from a fallback.
std::optional<std::string> fallback_record(const std::string& stage, const SolveSummary& s) {
  if (s.fallback_from.empty()) return std::nullopt;
  return fmt::format("{}: {} -> {} ({})", stage, s.fallback_from, s.backend, s.message);
}

// `grid` with the cells within `reach` of every robot but `self` blocked; within `touch` (two
// radii) of a teammate closer than `reach` (robots leaving a start cluster), so that the robot's
// own cell stays free.
TraversableGrid without_teammates(const TraversableGrid& grid,
                                  const std::vector<PlannerRobot>& robots, int self, double touch,
                                  double reach) {
  TraversableGrid out = grid;
  const GridGeometry& g = out.geometry();
  const auto me = std::find_if(robots.begin(), robots.end(),
                               [&](const PlannerRobot& r) { return r.id == self; });
  for (const PlannerRobot& other : robots) {
    if (other.id == self) continue;
    double keep = reach;
    if (me != robots.end()) {
      const double d = distance(me->pose.position(), other.pose.position());
      keep = std::min(reach, std::max(touch, d - g.resolution));
    }
    block_around(out, other.pose.position(), keep);
  }
  return out;
}

std::string config_file(const ResolvedConfig& config) {
  return config.sources.empty() ? std::string() : config.sources.back();
}

}  // namespace

PlannerOptions PlannerOptions::from_config(const ResolvedConfig& config) {
  const ParamSet& robots = config.params("robots");
  const ParamSet& loop = config.params("loop");
  const ParamSet& path = config.params("path");
  PlannerOptions o;
  o.radius = robots.get_double("radius");
  o.max_yaw_rate = robots.get_double("max_yaw_rate_deg") * kPi / 180.0;
  o.threshold = loop.get_double("termination_threshold");
  o.path_spacing = path.get_double("spacing");
  o.lambda = path.get_double("lambda");
  o.avoid_teammates = robots.get_bool("physical");
  o.teammate_gap = robots.get_double("stop_gap") + 0.1;
  // Reservations keep more than the safety layer's stop gap, so a plan kept does not make it hold;
  // they cover the loop's horizon and a margin for robots running late.
  o.coordination_margin = robots.get_double("stop_gap") + 0.05;
  o.coordination_horizon_s = loop.get_double("horizon_s") + 5.0;
  o.look_ahead = robots.get_bool("physical") ? path.get_double("look_ahead") : 0.0;
  o.keep_margin = loop.get_double("keep_margin");
  if (config.has("dispatch")) {
    const ParamSet& dp = config.params("dispatch");
    if (dp.has("objective"))
      o.dispatch_objective = multi_objective_names().parse(dp.get_string("objective"));
  }
  if (const std::string why = o.validate(); !why.empty())
    throw ConfigError({config_file(config)}, "planner", why);
  return o;
}

std::string PlannerOptions::validate() const {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(path_spacing)) return fmt::format("path_spacing must be > 0 (is {})", path_spacing);
  if (!(std::isfinite(lambda) && lambda >= 0.0))
    return fmt::format("lambda must be >= 0 (is {})", lambda);
  if (!positive(radius)) return fmt::format("radius must be > 0 (is {})", radius);
  if (!positive(max_yaw_rate)) return fmt::format("max_yaw_rate must be > 0 (is {})", max_yaw_rate);
  if (!(std::isfinite(threshold) && threshold >= 0.0))
    return fmt::format("threshold must be >= 0 (is {})", threshold);
  if (!(std::isfinite(teammate_gap) && teammate_gap >= 0.0))
    return fmt::format("teammate_gap must be >= 0 (is {})", teammate_gap);
  if (!(std::isfinite(snap_radius) && snap_radius >= 0.0))
    return fmt::format("snap_radius must be >= 0 (is {})", snap_radius);
  if (!(std::isfinite(coordination_margin) && coordination_margin >= 0.0))
    return fmt::format("coordination_margin must be >= 0 (is {})", coordination_margin);
  if (!(std::isfinite(look_ahead) && look_ahead >= 0.0))
    return fmt::format("look_ahead must be >= 0 (is {})", look_ahead);
  if (!positive(coordination_step))
    return fmt::format("coordination_step must be > 0 (is {})", coordination_step);
  if (!positive(coordination_horizon_s))
    return fmt::format("coordination_horizon_s must be > 0 (is {})", coordination_horizon_s);
  if (!std::isfinite(keep_margin))
    return fmt::format("keep_margin must be finite (is {})", keep_margin);
  return {};
}

double PlanWorth::per_metre() const {
  return gain / std::max(length, kWorthLengthFloor);
}

bool keep_previous_plan(const PlanWorth& previous, const PlanWorth& fresh, double margin) {
  if (margin < 0.0 || !(previous.gain > 0.0)) return false;
  return fresh.per_metre() <= (1.0 + margin) * previous.per_metre();
}

std::string PlannerBackends::validate() const {
  if (!tasks) return "no task source";
  if (!smoother) return "no smoother";
  const bool two_stage = assigner || sequencer;
  if (joint() && two_stage)
    return "a joint dispatcher cannot be combined with an assigner or a sequencer";
  if (!joint() && !(assigner && sequencer))
    return "either an assigner and a sequencer, or a joint dispatcher, is needed";
  return {};
}

void check_dispatch_combination(const ResolvedConfig& config) {
  const bool joint = config.has("dispatch");
  if (joint && (config.has("assignment") || config.has("routing"))) {
    throw ConfigError(
        {config_file(config)}, "dispatch",
        fmt::format("dispatch '{}' assigns and routes jointly: it cannot be combined with an "
                    "assignment or routing back-end (set their backend: null)",
                    config.section("dispatch").backend));
  }
  if (!joint && (!config.has("assignment") || !config.has("routing"))) {
    throw ConfigError({config_file(config)}, "assignment",
                      "choose assignment and routing back-ends, or one dispatch back-end");
  }
}

PlannerBackends planner_backends_from_config(
    const ResolvedConfig& config, std::uint64_t seed,
    std::shared_ptr<const PlanningMaps> known_scene,
    std::shared_ptr<const std::vector<TaskView>> oracle_views,
    std::shared_ptr<const OracleTruth> oracle_truth) {
  PlannerBackends b;
  if (!config.has("tasks")) throw ConfigError({}, "tasks.backend", "no task source chosen");
  const ResolvedSection& tasks = config.section("tasks");
  const std::uint64_t task_seed = Rng(seed).split("tasks").seed();
  if (tasks.backend == "known_scene") {
    if (!known_scene)
      throw InvalidArgument(
          "the known_scene task source (method ub) needs the maps of the complete scene");
    b.tasks = make_known_scene_task_source(seeded(tasks, task_seed), known_scene);
    b.navigation = std::make_unique<KnownSceneNavigation>(known_scene);
  } else if (tasks.backend == "oracle") {
    if (!known_scene || !oracle_views)
      throw InvalidArgument(
          "the oracle task source needs the maps of the complete scene and its chosen views");
    if (tasks.params.get_string("rescore") == "ground_truth" && !oracle_truth)
      throw InvalidArgument(
          "the oracle task source with rescore ground_truth needs what it knows of the ground "
          "truth (OracleTruth)");
    b.tasks = make_oracle_task_source(seeded(tasks, task_seed), std::move(oracle_views),
                                      std::move(oracle_truth));
    b.navigation = std::make_unique<KnownSceneNavigation>(known_scene);
  } else {
    b.tasks = create_seeded(task_source_registry(), tasks, task_seed);
  }
  check_dispatch_combination(config);
  if (config.has("dispatch")) {
    const ResolvedSection section = config.section("dispatch");
    // Fails now, not at the first interval, for a bad parameter.
    (void)create_seeded(dispatcher_registry(), section, seed);
    b.dispatcher = [section, seed](int interval) {
      // A fresh stream per interval keeps the genetic search reproducible and independent of
      // history.
      const std::uint64_t s = Rng(seed).split(fmt::format("dispatch/{}", interval)).seed();
      return create_seeded(dispatcher_registry(), section, s);
    };
  } else {
    b.assigner = create_seeded(assigner_registry(), config.section("assignment"), seed);
    b.sequencer = create_seeded(sequencer_registry(), config.section("routing"), seed);
  }
  if (!config.has("smoothing")) throw ConfigError({}, "smoothing.backend", "no smoother chosen");
  b.smoother = smoother_registry().create_with_fallbacks(config.section("smoothing").backend,
                                                         config.params("smoothing"));
  if (config.params("robots").get_bool("physical") && config.has("coordination"))
    b.coordinator = coordinator_registry().create_with_fallbacks(
        config.section("coordination").backend, config.params("coordination"));
  return b;
}

Planner::Planner(PlannerOptions options, PlannerBackends backends)
    : options_(options), backends_(std::move(backends)) {
  if (const std::string why = options_.validate(); !why.empty())
    throw InvalidArgument("planner options: " + why);
  if (const std::string why = backends_.validate(); !why.empty())
    throw InvalidArgument("planner back-ends: " + why);
  if (!backends_.navigation) backends_.navigation = std::make_unique<ScannedFloorNavigation>();
}

Planner::~Planner() = default;

namespace {

// A task view a busy teammate will take anyway (asynchronous replanning): within kCommitRadius of
// one of its remaining views and facing the same way within kCommitAngle.
constexpr double kCommitRadius = 1.0;   // m
constexpr double kCommitAngle = 1.047;  // rad (60 deg)

bool near_committed(const Pose2& view, const std::vector<Pose2>& committed) {
  return std::any_of(committed.begin(), committed.end(), [&](const Pose2& c) {
    return distance(view.position(), c.position()) < kCommitRadius &&
           std::abs(angle_diff(view.theta, c.theta)) < kCommitAngle;
  });
}

// A trajectory's task views re-scored on the scan so far (those above the threshold count) and
// its length.
PlanWorth plan_worth(const PlanningMaps& maps, const TimedTrajectory& t, double threshold) {
  const PlannedRoute route = planned_route(-1, t);
  PlanWorth w;
  w.length = route.length_m;
  if (!maps.state) return w;
  for (const Pose2& v : route.views) {
    const double g = view_importance(*maps.state, maps.options, v).importance;
    if (g > threshold) w.gain += g;
  }
  return w;
}

}  // namespace

std::unique_ptr<GeodesicOracle> Planner::route_oracle(const PlanningMaps& maps,
                                                      const std::vector<Pose2>& robots) const {
  // Opened around the robots as the task source's reachability is (reachable_cells), so that a
  // robot whose cell touches what it sees only at a corner can still get there; only where the
  // scanned floor is free and clear of obstacles (contacts included).
  return std::make_unique<GeodesicOracle>(
      open_around_robots(backends_.navigation->free_cells(maps, options_.radius), maps.floor,
                         robots, options_.radius, maps.floor.near_cost),
      options_.snap_radius);
}

IntervalPlan Planner::plan(const PlanningMaps& maps, const std::vector<PlannerRobot>& robots,
                           int interval) {
  const bool offered =
      options_.keep_margin >= 0.0 &&
      std::none_of(robots.begin(), robots.end(), [](const PlannerRobot& r) { return r.busy(); }) &&
      std::any_of(robots.begin(), robots.end(),
                  [](const PlannerRobot& r) { return r.previous.points.size() >= 2; });
  if (offered) return plan_keeping(maps, robots, interval);
  std::vector<PlannerRobot> free;
  std::vector<Pose2> committed_views;
  for (const PlannerRobot& r : robots) {
    if (!r.busy()) {
      free.push_back(r);
      continue;
    }
    for (const TrajectoryPoint& q : r.committed.points)
      if (q.is_task()) committed_views.push_back({q.x, q.y, wrap_angle(q.yaw)});
  }
  std::unique_ptr<GeodesicOracle> oracle;  // made by plan_tasks once it has tasks, else here
  if (free.size() == robots.size())
    return plan_tasks(maps, robots, free, {}, interval, true, oracle);
  // Asynchronous replanning: the robots without work get tasks that the busy ones will not take;
  // the busy ones keep the rest of their plans, and all are coordinated together.
  IntervalPlan out;
  if (!free.empty()) out = plan_tasks(maps, robots, free, committed_views, interval, false, oracle);
  for (const PlannerRobot& r : robots) {
    if (!r.busy()) continue;
    RobotPlan kept;
    kept.robot = r.id;
    kept.carried = true;
    kept.smoothing.trajectory = r.committed;
    for (const TrajectoryPoint& q : r.committed.points) kept.smoothing.path.push_back({q.x, q.y});
    kept.raw_route = kept.smoothing.path;
    out.plans.push_back(std::move(kept));
  }
  if (backends_.coordinator) {
    const auto t0 = Clock::now();
    if (!oracle) {
      std::vector<Pose2> poses;
      for (const PlannerRobot& r : robots) poses.push_back(r.pose);
      oracle = route_oracle(maps, poses);
    }
    coordinate(out, robots, *oracle);
    out.times.coordinate_ms = ms_since(t0);
  }
  return out;
}

IntervalPlan Planner::plan_keeping(const PlanningMaps& maps,
                                   const std::vector<PlannerRobot>& robots, int interval) {
  std::vector<PlannerRobot> next = robots;
  for (PlannerRobot& r : next) r.previous = {};
  std::unique_ptr<GeodesicOracle> oracle;
  IntervalPlan fresh = plan_tasks(maps, next, next, {}, interval, true, oracle);
  if (fresh.plans.empty()) return fresh;  // nothing worth scanning that a robot can reach
  const auto t0 = Clock::now();
  std::vector<int> kept;
  std::string why;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const PlannerRobot& r = robots[i];
    if (r.previous.points.size() < 2) continue;
    const PlanWorth old = plan_worth(maps, r.previous, options_.threshold);
    PlanWorth now;
    for (const RobotPlan& p : fresh.plans)
      if (p.robot == r.id) now = plan_worth(maps, p.smoothing.trajectory, options_.threshold);
    if (!keep_previous_plan(old, now, options_.keep_margin)) continue;
    next[i].committed = r.previous;
    kept.push_back(r.id);
    why += fmt::format("{}robot {} ({:.2f} against {:.2f} m^2/m)", why.empty() ? "" : ", ", r.id,
                       old.per_metre(), now.per_metre());
  }
  const double keep_ms = ms_since(t0);
  if (kept.empty()) {
    fresh.times.tasks_ms += keep_ms;
    return fresh;
  }
  // The kept plans are busy ones: the others get new tasks that the kept views do not cover.
  IntervalPlan out = plan(maps, next, interval);
  out.times += fresh.times;  // the fresh plan was work of this interval too
  out.times.tasks_ms += keep_ms;
  out.notes.push_back(fmt::format("kept the rest of the previous plan: {} (loop.keep_margin {})",
                                  why, options_.keep_margin));
  return out;
}

IntervalPlan Planner::plan_tasks(const PlanningMaps& maps, const std::vector<PlannerRobot>& robots,
                                 const std::vector<PlannerRobot>& free,
                                 const std::vector<Pose2>& committed_views, int interval,
                                 bool coordinate_here, std::unique_ptr<GeodesicOracle>& made) {
  IntervalPlan out;
  if (robots.empty()) return out;
  auto t0 = Clock::now();
  TaskContext ctx;
  for (const auto& r : robots) ctx.robots.push_back(r.pose);
  ctx.threshold = options_.threshold;
  out.tasks = backends_.tasks->extract(maps, ctx);
  out.times.tasks_ms = ms_since(t0);
  const std::size_t n = out.tasks.tasks.size();
  out.robot_of_task.assign(n, -1);
  if (n == 0) return out;

  t0 = Clock::now();
  const Traversability2D& nav = backends_.navigation->floor(maps);
  made = route_oracle(maps, ctx.robots);
  GeodesicOracle& oracle = *made;
  // The robots the tasks are shared among: every robot, a busy one where its plan will end (its
  // share stays unassigned for it: the free robots take only their own, as in a synchronous
  // replan, not the whole pool).
  std::vector<PlannerRobot> sharing = robots;
  for (PlannerRobot& r : sharing) {
    if (!r.busy()) continue;
    const TrajectoryPoint& end = r.committed.points.back();
    r.pose = {end.x, end.y, wrap_angle(end.yaw)};
  }
  {
    // Every stage below reads fields from the robots and the tasks: compute them all at once.
    std::vector<Point2> sites;
    for (const auto& r : sharing) sites.push_back(r.pose.position());
    for (const auto& t : out.tasks.tasks) sites.push_back(t.view.position());
    oracle.prefetch(sites);
  }
  std::vector<int> task_ids;
  int left_to_busy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (near_committed(out.tasks.tasks[k].view, committed_views)) {
      ++left_to_busy;
      continue;
    }
    const Point2 p = out.tasks.tasks[k].view.position();
    // A view must stand on a traversable cell itself: the oracle snaps points up to snap_radius
    // onto free space, but the path ends at the view, so a view inside space blocked since it was
    // chosen (UB's reference views next to furniture the robots' sensors found) would lead the
    // robot into it every interval.
    const bool reachable = oracle.grid().value_at(p, 0) != 0 &&
                           std::any_of(robots.begin(), robots.end(), [&](const PlannerRobot& r) {
                             return std::isfinite(oracle.distance(r.pose.position(), p));
                           });
    if (reachable) task_ids.push_back(static_cast<int>(k));
  }
  out.unreachable_tasks = static_cast<int>(n - task_ids.size()) - left_to_busy;
  if (left_to_busy > 0)
    out.notes.push_back(fmt::format("{} task views left to busy teammates", left_to_busy));
  out.times.maps_ms = ms_since(t0);
  if (task_ids.empty()) return out;

  if (backends_.joint()) {
    dispatch_joint(out, sharing, oracle, task_ids, interval);
  } else {
    dispatch_two_stage(out, sharing, oracle, task_ids);
  }
  // The busy robots' shares wait for them.
  std::erase_if(out.plans, [&](const RobotPlan& p) {
    const bool busy = std::none_of(free.begin(), free.end(),
                                   [&](const PlannerRobot& r) { return r.id == p.robot; });
    if (busy)
      for (int t : p.tasks) out.robot_of_task[static_cast<std::size_t>(t)] = -1;
    return busy;
  });

  // Smoothing and the camera trajectory, robot by robot.
  t0 = Clock::now();
  std::unordered_map<int, const PlannerRobot*> by_id;
  for (const PlannerRobot& r : robots) by_id[r.id] = &r;
  const auto eta = std::make_shared<const DistanceField>(nav.eta);
  // The scanned floor's unseen cells (UB navigates on the reference, but sees what it scanned).
  std::shared_ptr<const Grid2D<std::uint8_t>> unseen;
  if (options_.look_ahead > 0.0 && maps.floor.unseen.geometry() == nav.eta.grid().geometry())
    unseen = {std::shared_ptr<void>(), &maps.floor.unseen};  // not owned: maps outlive plan()
  SmoothingSettings ss;
  ss.spacing = options_.path_spacing;
  ss.lambda = options_.lambda;
  ss.clearance = nav_clearance(options_.radius, nav.eta.grid().resolution());
  ss.max_yaw_rate = options_.max_yaw_rate;
  const std::vector<RobotPlan> dispatched = out.plans;
  const std::vector<int> dispatched_to = out.robot_of_task;
  const auto smooth_all = [&](bool avoid) {
    // Each robot's route grid, reachable views, smoothing problem and its solve are independent
    // of the others': done on both cores (Ipopt's own solves take turns: MUMPS, its linear
    // solver, is not thread-safe), then taken in plan order, so the plan is the same whatever the
    // threads.
    struct Prepared {
      std::vector<int> kept, dropped;
      std::optional<SmoothingProblem> problem;
      std::string error;
      bool walled_in = false, through_teammates = false;
      std::optional<SmoothingResult> smoothed;
      std::string smoothing_error;  // the smoother rejected the problem
    };
    std::vector<Prepared> prepared(out.plans.size());
    tbb::parallel_for(std::size_t{0}, out.plans.size(), [&](std::size_t k) {
      const RobotPlan& plan = out.plans[k];
      const PlannerRobot& robot = *by_id.at(plan.robot);
      SmoothingSettings rs = ss;
      rs.speed = robot.speed;
      // The route's own grid: the interval's, or with the teammates' discs blocked.
      std::unique_ptr<GeodesicOracle> own;
      if (avoid && robots.size() > 1) {
        own = std::make_unique<GeodesicOracle>(
            without_teammates(oracle.grid(), robots, robot.id, 2.0 * options_.radius,
                              2.0 * options_.radius + options_.teammate_gap),
            options_.snap_radius);
      }
      const GeodesicOracle* route_oracle = own ? own.get() : &oracle;
      Prepared& p = prepared[k];
      std::vector<Pose2> views;
      const auto reachable = [&](const GeodesicOracle& o) {
        views.clear();
        p.kept.clear();
        p.dropped.clear();
        for (int t : plan.tasks) {
          const Pose2 v = out.tasks.tasks[static_cast<std::size_t>(t)].view;
          if (std::isfinite(o.distance(robot.pose.position(), v.position()))) {
            views.push_back(v);
            p.kept.push_back(t);
          } else {
            p.dropped.push_back(t);
          }
        }
      };
      reachable(*route_oracle);
      if (views.empty() && own) {
        // Teammates wall it in. For an interval or a few that is usual (they drive off): it
        // waits. For kWalledInIntervals in a row (a start cluster in a corridor, where it would
        // lose its tasks every interval while the others stand): planned through them; the
        // coordination stage and the safety layer sequence the team. (plan_keeping plans an
        // interval twice: the intervals before this one are what count.)
        p.walled_in = true;
        const auto w = walled_in_.find(robot.id);
        int before = 0;  // intervals in a row walled in, up to the one before this
        if (w != walled_in_.end()) {
          const auto [last, run] = w->second;
          before = last == interval ? run - 1 : last == interval - 1 ? run : 0;
        }
        if (before + 1 >= kWalledInIntervals) {
          route_oracle = &oracle;
          reachable(oracle);
          p.through_teammates = !views.empty();
        }
      }
      if (views.empty()) return;
      try {
        p.problem = build_smoothing_problem(robot.pose, views, *route_oracle, eta, rs);
      } catch (const InvalidArgument& e) {
        p.error = e.what();
        return;
      }
      try {
        p.problem->unseen = unseen;
        p.problem->look_ahead = options_.look_ahead;
        p.smoothed = backends_.smoother->smooth(*p.problem);
      } catch (const InvalidArgument& e) {
        p.smoothing_error = e.what();
      }
    });
    for (std::size_t k = 0; k < out.plans.size(); ++k) {
      RobotPlan& plan = out.plans[k];
      Prepared& p = prepared[k];
      if (p.walled_in) {
        auto& [last, run] = walled_in_.try_emplace(plan.robot, -2, 0).first->second;
        if (last != interval) {
          run = (last == interval - 1 ? run : 0) + 1;
          last = interval;
        }
      }
      for (int t : p.dropped) {
        out.robot_of_task[static_cast<std::size_t>(t)] = -1;
        out.notes.push_back(
            fmt::format("robot {}: task {} unreachable from it, dropped", plan.robot, t));
      }
      plan.tasks = p.kept;
      if (plan.tasks.empty()) continue;
      if (p.through_teammates)
        out.notes.push_back(fmt::format(
            "robot {}: teammates stand in its every route: planned through them", plan.robot));
      if (!p.problem) {
        out.notes.push_back(fmt::format("robot {}: no path to its tasks: {}", plan.robot, p.error));
        plan.tasks.clear();
        continue;
      }
      if (!p.smoothed) {
        out.notes.push_back(
            fmt::format("robot {}: no path to its tasks: {}", plan.robot, p.smoothing_error));
        plan.tasks.clear();
        continue;
      }
      plan.raw_route = p.problem->polyline;
      plan.smoothing = std::move(*p.smoothed);
      if (auto f = fallback_record(fmt::format("smoothing robot {}", plan.robot),
                                   plan.smoothing.summary))
        out.fallbacks.push_back(*f);
    }
    std::erase_if(out.plans, [](const RobotPlan& p) {
      return p.tasks.empty() || p.smoothing.trajectory.points.empty();
    });
  };
  smooth_all(options_.avoid_teammates);
  if (options_.avoid_teammates && out.plans.empty() && !dispatched.empty()) {
    // Teammates stand in every route: an empty plan would end the scan with work left, so plan
    // through them and let the safety layer hold.
    out.plans = dispatched;
    out.robot_of_task = dispatched_to;
    out.notes.push_back("teammates stand in every route: planned through them");
    smooth_all(false);
  }
  out.times.smooth_ms = ms_since(t0);
  if (coordinate_here && backends_.coordinator && !out.plans.empty()) {
    t0 = Clock::now();
    coordinate(out, robots, oracle);
    out.times.coordinate_ms = ms_since(t0);
  }
  return out;
}

// Every active robot's trajectory (the ones without a plan stand still) made safe to execute
// together; tasks a robot no longer reaches this interval go back to the pool.
void Planner::coordinate(IntervalPlan& out, const std::vector<PlannerRobot>& robots,
                         const GeodesicOracle& oracle) {
  CoordinationProblem problem;
  problem.safety_margin = options_.coordination_margin;
  problem.time_step = options_.coordination_step;
  problem.horizon_s = options_.coordination_horizon_s;
  problem.free = &oracle.grid();
  std::unordered_map<int, std::size_t> plan_of;
  for (std::size_t k = 0; k < out.plans.size(); ++k) plan_of[out.plans[k].robot] = k;
  for (const PlannerRobot& r : robots) {
    CoordinationRobot c{r.id, r.pose.position(), options_.radius, r.speed, {}};
    c.movable = true;  // active robots without work may make way
    if (auto it = plan_of.find(r.id); it != plan_of.end()) {
      c.trajectory = out.plans[it->second].smoothing.trajectory;
      // The trajectory starts at the robot (path[0] = robot); pin it exactly.
      if (!c.trajectory.points.empty()) {
        c.trajectory.points.front().x = c.position.x;
        c.trajectory.points.front().y = c.position.y;
      }
    }
    problem.robots.push_back(std::move(c));
  }
  const CoordinationResult result = backends_.coordinator->coordinate(problem);
  CoordinationRecord rec;
  rec.summary = result.summary.brief();
  if (auto f = fallback_record("coordination", result.summary)) out.fallbacks.push_back(*f);
  if (!result.summary.usable() || result.trajectories.size() != problem.robots.size()) {
    out.notes.push_back("coordination: " + rec.summary + "; the plans as smoothed");
    out.coordination = rec;
    return;
  }
  rec.conflicts_before = result.conflicts_before;
  rec.conflicts = result.conflicts;
  rec.replans = result.replans;
  rec.wait_s = result.wait_s;
  rec.order = result.order;
  for (std::size_t i = 0; i < problem.robots.size(); ++i) {
    const auto it = plan_of.find(problem.robots[i].id);
    if (it == plan_of.end()) {
      // A robot without work that is sent out of another's way.
      if (result.trajectories[i].points.empty()) continue;
      RobotPlan way;
      way.robot = problem.robots[i].id;
      way.smoothing.trajectory = result.trajectories[i];
      for (const TrajectoryPoint& q : way.smoothing.trajectory.points)
        way.smoothing.path.push_back({q.x, q.y});
      way.raw_route = way.smoothing.path;
      out.notes.push_back(fmt::format("robot {}: makes way for a teammate", way.robot));
      out.plans.push_back(std::move(way));
      continue;
    }
    RobotPlan& plan = out.plans[it->second];
    const TimedTrajectory& t = result.trajectories[i];
    // Task views are a prefix of the plan's (checked by the coordinator): the rest are returned.
    std::size_t reached = 0;
    for (const TrajectoryPoint& p : t.points)
      if (p.is_task()) reached = static_cast<std::size_t>(p.task) + 1;
    for (std::size_t k = reached; k < plan.tasks.size(); ++k)
      out.robot_of_task[static_cast<std::size_t>(plan.tasks[k])] = -1;
    if (reached < plan.tasks.size()) {
      out.notes.push_back(fmt::format("robot {}: {} of its {} task views left for later ({})",
                                      plan.robot, plan.tasks.size() - reached, plan.tasks.size(),
                                      reached == 0 ? "out of a teammate's way" : "cut short"));
      plan.tasks.resize(reached);
    }
    plan.smoothing.trajectory = t;
    // Waiting out the whole horizon where it stands (a teammate in its way that cannot make way)
    // is no plan: its tasks go back, so that the same wait is not planned interval after interval.
    // (A task view where the robot stands, reached by turning, is not that: it is reached.)
    const auto first_task_by = [&](const TimedTrajectory& tr) {
      for (const TrajectoryPoint& q : tr.points)
        if (q.is_task()) return q.t <= problem.horizon_s;
      return false;
    };
    const TrajectoryPoint end = t.at(problem.horizon_s);
    if (!plan.tasks.empty() && first_task_by(problem.robots[i].trajectory) && !first_task_by(t) &&
        distance({end.x, end.y}, problem.robots[i].position) < 0.01) {
      for (int k : plan.tasks) out.robot_of_task[static_cast<std::size_t>(k)] = -1;
      out.notes.push_back(fmt::format(
          "robot {}: a teammate that cannot make way stands in its way; its {} task views are left "
          "for later",
          plan.robot, plan.tasks.size()));
      plan.tasks.clear();
      plan.smoothing.trajectory.points.clear();
      continue;
    }
    for (const CoordinationWait& w : result.waits)
      if (w.robot == plan.robot) plan.waits.push_back(w);
  }
  std::erase_if(out.plans,
                [](const RobotPlan& p) { return p.smoothing.trajectory.points.empty(); });
  out.coordination = rec;
}

void Planner::dispatch_two_stage(IntervalPlan& out, const std::vector<PlannerRobot>& robots,
                                 const GeodesicOracle& oracle, const std::vector<int>& task_ids) {
  auto t0 = Clock::now();
  // The assignment problem numbers robots 0..R-1 in `robots` order and tasks 0..|task_ids|-1.
  AssignmentProblem problem;
  for (const auto& r : robots) problem.robots.push_back({r.pose, r.speed});
  for (int k : task_ids) {
    const TaskView& t = out.tasks.tasks[static_cast<std::size_t>(k)];
    problem.tasks.push_back({t.view, t.importance});
  }
  problem.geodesic = &oracle;
  // A result that is not usable, or that assigns nothing of a problem with tasks, passes to the
  // assigner's declared fallback (greedy): the scan must not end with work left.
  const AssignmentResult a = backends_.assigner->assign(problem);
  if (auto f = fallback_record("assignment", a.summary)) out.fallbacks.push_back(*f);
  out.times.assign_ms = ms_since(t0);
  if (a.summary.usable()) out.objective = a.objective;
  t0 = Clock::now();
  for (std::size_t r = 0; r < robots.size() && r < a.assignment.tasks_of_robot.size(); ++r) {
    const std::vector<int>& mine = a.assignment.tasks_of_robot[r];
    if (mine.empty()) continue;
    // The routing problem's node 0 is the robot, node i its i-th task.
    std::vector<Point2> points{robots[r].pose.position()};
    for (int local : mine)
      points.push_back(problem.tasks[static_cast<std::size_t>(local)].view.position());
    RoutingProblem rp;
    rp.start = 0;
    for (std::size_t i = 1; i < points.size(); ++i) rp.tasks.push_back(static_cast<int>(i));
    rp.end_rule = EndRule::kFree;
    rp.distances = finite_matrix(oracle, points);
    const RoutingResult route = backends_.sequencer->sequence(rp);
    if (auto f = fallback_record(fmt::format("routing robot {}", robots[r].id), route.summary))
      out.fallbacks.push_back(*f);
    if (!route.summary.usable()) continue;
    RobotPlan plan;
    plan.robot = robots[r].id;
    for (std::size_t j = 1; j < route.order.size(); ++j) {
      const int local = mine[static_cast<std::size_t>(route.order[j] - 1)];
      const int task = task_ids[static_cast<std::size_t>(local)];
      plan.tasks.push_back(task);
      out.robot_of_task[static_cast<std::size_t>(task)] = plan.robot;
    }
    out.plans.push_back(std::move(plan));
  }
  out.times.route_ms = ms_since(t0);
}

void Planner::dispatch_joint(IntervalPlan& out, const std::vector<PlannerRobot>& robots,
                             const GeodesicOracle& oracle, const std::vector<int>& task_ids,
                             int interval) {
  auto t0 = Clock::now();
  // Nodes 0..R-1 are the robots in `robots` order, then the tasks of task_ids.
  MultiRoutingProblem mp;
  std::vector<Point2> points;
  for (std::size_t r = 0; r < robots.size(); ++r) {
    mp.robot_starts.push_back(static_cast<int>(r));
    points.push_back(robots[r].pose.position());
  }
  for (int k : task_ids) {
    mp.tasks.push_back(static_cast<int>(points.size()));
    const Point2 p = out.tasks.tasks[static_cast<std::size_t>(k)].view.position();
    points.push_back(p);
    mp.task_positions.push_back(p);
  }
  mp.distances = finite_matrix(oracle, points);
  // The objective is the problem's, not the solver's: the planner poses it.
  mp.objective = options_.dispatch_objective;
  const std::unique_ptr<Dispatcher> dispatcher = backends_.dispatcher(interval);
  const DispatchResult d = dispatcher->dispatch(mp);
  out.times.assign_ms = ms_since(t0);
  if (!d.summary.usable()) {
    out.fallbacks.push_back(fmt::format("dispatch: {} failed ({}); no plan this interval",
                                        dispatcher->name(), d.summary.brief()));
    return;
  }
  for (std::size_t r = 0; r < d.routes.size() && r < robots.size(); ++r) {
    RobotPlan plan;
    plan.robot = robots[r].id;
    for (std::size_t j = 1; j < d.routes[r].size(); ++j) {
      const int task =
          task_ids[static_cast<std::size_t>(d.routes[r][j] - static_cast<int>(robots.size()))];
      plan.tasks.push_back(task);
      out.robot_of_task[static_cast<std::size_t>(task)] = plan.robot;
    }
    if (!plan.tasks.empty()) out.plans.push_back(std::move(plan));
  }
}

}  // namespace omtscan
