#include "scanner/planner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/rng.hpp"
#include "formulations/assignment/assignment_problem.hpp"
#include "formulations/routing/multi_routing_problem.hpp"
#include "formulations/routing/routing_problem.hpp"
#include "formulations/smoothing/smoothing_problem.hpp"
#include "scanner/registries.hpp"
#include "scanner/voxel_grid.hpp"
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
template <class Interface>
std::unique_ptr<Interface> create_seeded(const Registry<Interface>& registry,
                                         const ResolvedSection& section, std::uint64_t seed) {
  ParamSet params = section.params;
  if (params.has("seed"))
    params.set("seed", static_cast<std::int64_t>(seed & 0x7fffffffffffffffULL));
  return registry.create(section.backend, params);
}

}  // namespace

void check_dispatch_combination(const ResolvedConfig& config) {
  const bool joint = config.has("dispatch");
  if (joint && (config.has("assignment") || config.has("routing"))) {
    throw ConfigError(
        {config.sources.empty() ? std::string() : config.sources.back()}, "dispatch",
        fmt::format("dispatch '{}' assigns and routes jointly: it cannot be combined with an "
                    "assignment or routing back-end (set their backend: null)",
                    config.section("dispatch").backend));
  }
  if (!joint && (!config.has("assignment") || !config.has("routing"))) {
    throw ConfigError({config.sources.empty() ? std::string() : config.sources.back()},
                      "assignment",
                      "choose assignment and routing back-ends, or one dispatch back-end");
  }
}

Planner::Planner(const ResolvedConfig& config, std::uint64_t seed) : seed_(seed), config_(&config) {
  const ParamSet& robots = config.params("robots");
  const ParamSet& loop = config.params("loop");
  const ParamSet& path = config.params("path");
  settings_.radius = robots.get_double("radius");
  settings_.max_yaw_rate = robots.get_double("max_yaw_rate_deg") * kPi / 180.0;
  settings_.threshold = loop.get_double("termination_threshold");
  settings_.path_spacing = path.get_double("spacing");
  settings_.lambda = path.get_double("lambda");

  if (!config.has("tasks")) throw ConfigError({}, "tasks.backend", "no task source chosen");
  tasks_ = create_seeded(task_source_registry(), config.section("tasks"),
                         Rng(seed).split("tasks").seed());
  check_dispatch_combination(config);
  if (config.has("dispatch")) {
    dispatcher_name_ = config.section("dispatch").backend;
    dispatcher_ = create_seeded(dispatcher_registry(), config.section("dispatch"), seed);
  } else {
    assigner_name_ = config.section("assignment").backend;
    sequencer_name_ = config.section("routing").backend;
    assigner_ = create_seeded(assigner_registry(), config.section("assignment"), seed);
    sequencer_ = create_seeded(sequencer_registry(), config.section("routing"), seed);
    if (assigner_name_ != "greedy") assigner_fallback_ = assigner_registry().create("greedy");
    if (sequencer_name_ != "nearest") sequencer_fallback_ = sequencer_registry().create("nearest");
  }
  if (!config.has("smoothing")) throw ConfigError({}, "smoothing.backend", "no smoother chosen");
  smoother_ =
      smoother_registry().create(config.section("smoothing").backend, config.params("smoothing"));
}

Planner::~Planner() = default;

IntervalPlan Planner::plan(const PlanningMaps& maps, const std::vector<PlannerRobot>& robots,
                           int interval, const PlanningMaps* reference) {
  IntervalPlan out;
  if (robots.empty()) return out;
  auto t0 = Clock::now();
  TaskContext ctx;
  for (const auto& r : robots) ctx.robots.push_back(r.pose);
  ctx.threshold = settings_.threshold;
  ctx.reference = reference;
  out.tasks = tasks_->extract(maps, ctx);
  out.times.tasks_ms = ms_since(t0);
  const std::size_t n = out.tasks.tasks.size();
  out.robot_of_task.assign(n, -1);
  if (n == 0) return out;

  t0 = Clock::now();
  // Robots navigate on what is known; with the scene known up front (UB) that is the complete map,
  // less what the robots bumped into or their range sensors hit since (the reference map, made
  // at camera height, misses low furniture; a robot stuck at a contact would replan into it).
  const Traversability2D& nav = reference ? reference->floor : maps.floor;
  TraversableGrid nav_free = nav.traversable;
  if (reference && maps.state) {
    const GridGeometry& g = nav_free.geometry();
    const double res = maps.state->resolution();
    // Cells whose centres are within `reach` of a marked cell's centre are blocked: one cell more
    // than the radius around contacts (the robot touched it), the radius itself around range hits
    // (the traversability rule; more would close doorways, whose walls the sensor hits too).
    const auto block = [&](const std::vector<std::pair<int, int>>& cells, double reach) {
      const int r = static_cast<int>(std::ceil(reach / g.resolution));
      for (const auto& [x, y] : cells) {
        const Vec3 centre = voxel_center({x, y, 0}, res);
        const Cell c = g.world_to_cell({centre.x, centre.y});
        for (int dy = -r; dy <= r; ++dy)
          for (int dx = -r; dx <= r; ++dx) {
            const Cell q{c.ix + dx, c.iy + dy};
            const double d = std::hypot(dx, dy) * g.resolution;
            if (g.in_bounds(q) && d <= reach) nav_free[q] = 0;
          }
      }
    };
    block(maps.state->contact_cells(), settings_.radius + res);
    block(maps.state->obstacle_cells(), settings_.radius);
  }
  GeodesicOracle oracle(std::move(nav_free), settings_.snap_radius);
  {
    // Every stage below reads fields from the robots and the tasks: compute them all at once.
    std::vector<Point2> sites;
    for (const auto& r : robots) sites.push_back(r.pose.position());
    for (const auto& t : out.tasks.tasks) sites.push_back(t.view.position());
    oracle.prefetch(sites);
  }
  std::vector<int> task_ids;
  for (std::size_t k = 0; k < n; ++k) {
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
  out.unreachable_tasks = static_cast<int>(n - task_ids.size());
  out.times.maps_ms = ms_since(t0);
  if (task_ids.empty()) return out;

  if (dispatcher_) {
    dispatch_joint(out, robots, oracle, task_ids, interval);
  } else {
    dispatch_two_stage(out, robots, oracle, task_ids);
  }

  // Smoothing and the camera trajectory, robot by robot.
  t0 = Clock::now();
  const auto eta = std::make_shared<const DistanceField>(nav.eta);
  SmoothingSettings ss;
  ss.spacing = settings_.path_spacing;
  ss.lambda = settings_.lambda;
  ss.clearance = nav_clearance(settings_.radius, nav.eta.grid().resolution());
  ss.max_yaw_rate = settings_.max_yaw_rate;
  for (RobotPlan& plan : out.plans) {
    const PlannerRobot& robot = robots[static_cast<std::size_t>(plan.robot)];
    ss.speed = robot.speed;
    std::vector<Pose2> views;
    std::vector<int> kept;
    for (int t : plan.tasks) {
      const Pose2 v = out.tasks.tasks[static_cast<std::size_t>(t)].view;
      if (std::isfinite(oracle.distance(robot.pose.position(), v.position()))) {
        views.push_back(v);
        kept.push_back(t);
      } else {
        out.robot_of_task[static_cast<std::size_t>(t)] = -1;
        out.notes.push_back(
            fmt::format("robot {}: task {} unreachable from it, dropped", robot.id, t));
      }
    }
    plan.tasks = kept;
    if (views.empty()) continue;
    try {
      SmoothingProblem problem = build_smoothing_problem(robot.pose, views, oracle, eta, ss);
      plan.raw_route = problem.polyline;
      plan.smoothing = smoother_->smooth(problem);
      if (!plan.smoothing.summary.fallback_from.empty()) {
        out.fallbacks.push_back(fmt::format(
            "smoothing robot {}: {} -> {} ({})", robot.id, plan.smoothing.summary.fallback_from,
            plan.smoothing.summary.backend, plan.smoothing.summary.message));
      }
    } catch (const InvalidArgument& e) {
      out.notes.push_back(fmt::format("robot {}: no path to its tasks: {}", robot.id, e.what()));
      plan.tasks.clear();
    }
  }
  std::erase_if(out.plans, [](const RobotPlan& p) {
    return p.tasks.empty() || p.smoothing.trajectory.points.empty();
  });
  out.times.smooth_ms = ms_since(t0);
  return out;
}

void Planner::dispatch_two_stage(IntervalPlan& out, const std::vector<PlannerRobot>& robots,
                                 const GeodesicOracle& oracle, const std::vector<int>& task_ids) {
  auto t0 = Clock::now();
  AssignmentProblem problem;
  for (const auto& r : robots) problem.robots.push_back({r.pose, r.speed});
  for (int k : task_ids) {
    const TaskView& t = out.tasks.tasks[static_cast<std::size_t>(k)];
    problem.tasks.push_back({t.view, t.importance});
  }
  problem.geodesic = &oracle;
  AssignmentResult a = assigner_->assign(problem);
  // Reachable tasks but nobody got one (e.g. refinement left every scattered task out): that would
  // end the scan with work left, so the simpler back-end takes over for this interval.
  const bool nothing_assigned = a.summary.usable() && a.assignment.assigned_count() == 0;
  if ((!a.summary.usable() || nothing_assigned) && assigner_fallback_) {
    out.fallbacks.push_back(
        fmt::format("assignment: {} -> greedy ({})", assigner_name_,
                    nothing_assigned ? std::string("assigned no task") : a.summary.brief()));
    a = assigner_fallback_->assign(problem);
  }
  out.times.assign_ms = ms_since(t0);
  if (a.summary.usable()) out.objective = a.objective;
  t0 = Clock::now();
  for (std::size_t r = 0; r < robots.size() && r < a.assignment.tasks_of_robot.size(); ++r) {
    const std::vector<int>& mine = a.assignment.tasks_of_robot[r];
    if (mine.empty()) continue;
    std::vector<Point2> points{robots[r].pose.position()};
    for (int local : mine)
      points.push_back(problem.tasks[static_cast<std::size_t>(local)].view.position());
    RoutingProblem rp;
    rp.start = 0;
    for (std::size_t i = 1; i < points.size(); ++i) rp.tasks.push_back(static_cast<int>(i));
    rp.end_rule = EndRule::kFree;
    rp.distances = finite_matrix(oracle, points);
    RoutingResult route = sequencer_->sequence(rp);
    if (!route.summary.usable() && sequencer_fallback_) {
      out.fallbacks.push_back(fmt::format("routing robot {}: {} -> nearest ({})", robots[r].id,
                                          sequencer_name_, route.summary.brief()));
      route = sequencer_fallback_->sequence(rp);
    }
    if (!route.summary.usable()) continue;
    RobotPlan plan;
    plan.robot = static_cast<int>(r);
    for (std::size_t j = 1; j < route.order.size(); ++j) {
      const int local = mine[static_cast<std::size_t>(route.order[j] - 1)];
      const int task = task_ids[static_cast<std::size_t>(local)];
      plan.tasks.push_back(task);
      out.robot_of_task[static_cast<std::size_t>(task)] = static_cast<int>(r);
    }
    out.plans.push_back(std::move(plan));
  }
  out.times.route_ms = ms_since(t0);
}

void Planner::dispatch_joint(IntervalPlan& out, const std::vector<PlannerRobot>& robots,
                             const GeodesicOracle& oracle, const std::vector<int>& task_ids,
                             int interval) {
  auto t0 = Clock::now();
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
  // The objective is the problem's, not the solver's: the planner poses it from the config.
  const ParamSet& dp = config_->params("dispatch");
  if (dp.has("objective")) mp.objective = multi_objective_names().parse(dp.get_string("objective"));
  // A fresh stream per interval keeps the genetic search reproducible and independent of history.
  const std::uint64_t seed = Rng(seed_).split(fmt::format("dispatch/{}", interval)).seed();
  const auto dispatcher = create_seeded(dispatcher_registry(), config_->section("dispatch"), seed);
  const DispatchResult d = dispatcher->dispatch(mp);
  out.times.assign_ms = ms_since(t0);
  if (!d.summary.usable()) {
    out.fallbacks.push_back(fmt::format("dispatch: {} failed ({}); no plan this interval",
                                        dispatcher_name_, d.summary.brief()));
    return;
  }
  for (std::size_t r = 0; r < d.routes.size(); ++r) {
    RobotPlan plan;
    plan.robot = static_cast<int>(r);
    for (std::size_t j = 1; j < d.routes[r].size(); ++j) {
      const int task =
          task_ids[static_cast<std::size_t>(d.routes[r][j] - static_cast<int>(robots.size()))];
      plan.tasks.push_back(task);
      out.robot_of_task[static_cast<std::size_t>(task)] = static_cast<int>(r);
    }
    if (!plan.tasks.empty()) out.plans.push_back(std::move(plan));
  }
}

}  // namespace omtscan
