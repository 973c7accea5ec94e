// One planning interval, stage by stage (DESIGN section 2): task extraction, dispatch (assigner +
// sequencer, or a joint dispatcher), path smoothing and the camera trajectory of every robot.
// The planner is given its back-ends and typed options (planner_backends_from_config() and
// PlannerOptions::from_config() make them from a run config); it never reads the config itself.
// Stage times are measured here, around the solver calls.
//
// One index space at its boundary: robots are named by their team ids (PlannerRobot::id) and
// tasks by their index in IntervalPlan::tasks, in and out; the solvers' local numbering is
// translated here, once.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/config.hpp"
#include "formulations/assignment/objective.hpp"
#include "formulations/grid/geodesic.hpp"
#include "formulations/routing/multi_routing_problem.hpp"
#include "scanner/mapping/navigation.hpp"
#include "scanner/mapping/planning_maps.hpp"
#include "scanner/tasks/task_source.hpp"
#include "scanner/tasks/task_sources.hpp"
#include "solvers/assignment/assigner.hpp"
#include "solvers/coordination/coordinator.hpp"
#include "solvers/routing/dispatcher.hpp"
#include "solvers/routing/sequencer.hpp"
#include "solvers/smoothing/smoother.hpp"

namespace omtscan {

struct PlannerRobot {
  int id = 0;  // team id (RobotTeam index)
  Pose2 pose{};
  double speed = 0.3;
  /// Asynchronous replanning (loop.interval_end: each_finished): the rest of a busy robot's plan
  /// (from its pose now, t = 0), which it keeps; the task views on it are its own. Empty: the
  /// robot is free for new tasks.
  TimedTrajectory committed{};
  bool busy() const { return !committed.points.empty(); }
  /// The paper's loop with loop.keep_margin >= 0: the rest of the robot's plan when the interval
  /// ended (same form as `committed`), which it keeps unless its new plan is better by the margin
  /// (keep_previous_plan). Empty: nothing to keep.
  TimedTrajectory previous{};
};

/// What a robot's plan would bring per metre: the importance of its task views (re-estimated on
/// the scan so far, m^2) and the length of its path (m).
struct PlanWorth {
  double gain = 0.0;    // m^2
  double length = 0.0;  // m
  /// m^2 per m; the length has a floor of kWorthLengthFloor so that a view next to the robot
  /// (a turn in place) does not count as infinitely worth it.
  double per_metre() const;
};
inline constexpr double kWorthLengthFloor = 0.5;  // m

/// The transition rule between intervals (loop.keep_margin): a robot keeps the rest of its
/// previous plan unless the new one brings more than (1 + margin) times as much per metre. A
/// previous plan with nothing left worth scanning is never kept, nor any when margin < 0.
bool keep_previous_plan(const PlanWorth& previous, const PlanWorth& fresh, double margin);

struct RobotPlan {
  int robot = 0;                        // team id
  std::vector<int> tasks;               // indices into IntervalPlan::tasks.tasks, in visiting order
  std::vector<Point2> raw_route;        // the sampled grid route before smoothing
  SmoothingResult smoothing;            // smoothed path and camera trajectory (after coordination)
  std::vector<CoordinationWait> waits;  // planned waits (times from the plan's start)
  bool carried = false;  // the rest of the robot's previous plan (PlannerRobot::committed)
};

/// What the coordination stage did this interval.
struct CoordinationRecord {
  int conflicts_before = 0;  // robot pairs whose footprints would overlap as smoothed
  int conflicts = 0;         // ... left to the reactive safety layer
  int replans = 0;           // space-time detours
  double wait_s = 0.0;       // planned waiting within the horizon, robot-seconds
  std::vector<int> order;    // team ids in priority order
  std::string summary;       // SolveSummary::brief()
};

struct StageTimes {
  double maps_ms = 0.0, tasks_ms = 0.0, assign_ms = 0.0, route_ms = 0.0, smooth_ms = 0.0;
  double coordinate_ms = 0.0;
  double total_ms() const {
    return maps_ms + tasks_ms + assign_ms + route_ms + smooth_ms + coordinate_ms;
  }
  StageTimes& operator+=(const StageTimes& o) {
    maps_ms += o.maps_ms;
    tasks_ms += o.tasks_ms;
    assign_ms += o.assign_ms;
    route_ms += o.route_ms;
    smooth_ms += o.smooth_ms;
    coordinate_ms += o.coordinate_ms;
    return *this;
  }
};

struct IntervalPlan {
  TaskSet tasks;                   // what the task source returned
  std::vector<int> robot_of_task;  // per task: team id of its robot, -1 unassigned this interval
  std::vector<RobotPlan> plans;    // robots with work
  int unreachable_tasks = 0;       // tasks no active robot can reach (not dispatched)
  // The OMT objective of the interval's assignment (two-stage dispatch only; a joint dispatcher
  // has no assignment objective). Non-finite when a task went to a robot that cannot reach it.
  std::optional<ObjectiveTerms> objective;
  std::vector<std::string> fallbacks;  // "assignment: lloyd_capacity -> greedy (reason)", ...
  std::vector<std::string> notes;      // other things worth recording
  std::optional<CoordinationRecord> coordination;  // when the coordination stage ran
  StageTimes times;
  bool no_tasks() const { return tasks.tasks.empty(); }
};

/// The planner's own settings (the solvers' parameters belong to their back-ends).
struct PlannerOptions {
  double path_spacing = 0.1;      // path.spacing: smoothing sample spacing, m
  double lambda = 10.0;           // path.lambda: task anchor weight
  double radius = 0.18;           // robots.radius: required clearance, m
  double max_yaw_rate = kPi / 2;  // robots.max_yaw_rate_deg, in rad/s
  double threshold = 1.5;         // loop.termination_threshold, m^2
  double snap_radius = 0.5;       // points this close to free space are snapped onto it, m
  /// The joint dispatchers' objective (dispatch.objective), posed into their problem.
  MultiObjective dispatch_objective = MultiObjective::kMinSum;
  /// Physical teams (robots.physical): each robot's route keeps its disc off the teammates where
  /// they stand when it is planned (a task that only leads through one is dropped this interval),
  /// so that a robot stopped by a deadlock is not sent the same way again.
  bool avoid_teammates = true;
  /// How far beyond touching (two radii) routes keep off the teammates, m: more than the safety
  /// layer's stop gap, so that passing one does not make the robot hold.
  double teammate_gap = 0.2;
  /// The coordination stage's footprints (physical teams): discs this far apart beyond touching,
  /// checked every coordination_step over coordination_horizon_s.
  double coordination_margin = 0.15;
  /// Physical teams: where a path enters floor not yet seen at every height, the camera looks
  /// along it from this far before (path.look_ahead; 0: off), m.
  double look_ahead = 1.5;
  double coordination_step = 0.1;
  double coordination_horizon_s = 20.0;
  /// loop.keep_margin: robots that offer PlannerRobot::previous keep it unless their new plan is
  /// better by this share (keep_previous_plan); < 0: every robot takes its new plan (the paper).
  double keep_margin = -1.0;

  static PlannerOptions from_config(const ResolvedConfig& config);
  /// "" when valid, else the first violated constraint, naming the field.
  std::string validate() const;
};

/// Makes a fresh dispatcher for an interval (the genetic searches are seeded per interval).
using DispatcherFactory = std::function<std::unique_ptr<Dispatcher>(int interval)>;

/// The back-ends of one planner: a task source, either an assigner and a sequencer or a joint
/// dispatcher, a smoother, and what the robots navigate on. Fallbacks are the back-ends' own
/// (the chains declared in register_*.cpp, attached by Registry::create_with_fallbacks); the
/// planner records each one taken from SolveSummary::fallback_from.
struct PlannerBackends {
  std::unique_ptr<TaskSource> tasks;
  std::unique_ptr<Assigner> assigner;    // two-stage dispatch ...
  std::unique_ptr<Sequencer> sequencer;  // ...
  DispatcherFactory dispatcher;          // ... or joint dispatch
  std::unique_ptr<Smoother> smoother;
  std::unique_ptr<NavigationSource> navigation;  // null: the scanned floor
  std::unique_ptr<Coordinator> coordinator;      // null: no coordination stage

  bool joint() const { return static_cast<bool>(dispatcher); }
  /// "" when complete and consistent, else what is missing or combined wrongly.
  std::string validate() const;
};

/// Throws ConfigError unless the config has either a dispatch back-end, or assignment and routing
/// back-ends, but not both.
void check_dispatch_combination(const ResolvedConfig& config);

/// The back-ends named in the config, created from the registries (the coordinator for
/// physical teams only: robots that pass through each other need none). `seed` feeds every back-end
/// that declares a `seed` parameter (the dispatcher's a stream per interval, so runs with the
/// same seed repeat exactly). `known_scene`: the complete scene's maps, required by (and only
/// used for) the known_scene and oracle task sources, which then also navigate on them.
/// `oracle_views`: the oracle's views (run/oracle.hpp), required by the oracle task source;
/// `oracle_truth`: what it knows of the ground truth, required with its `rescore: ground_truth`.
/// Throws ConfigError for a bad combination, InvalidArgument for either without its inputs.
PlannerBackends planner_backends_from_config(
    const ResolvedConfig& config, std::uint64_t seed,
    std::shared_ptr<const PlanningMaps> known_scene = nullptr,
    std::shared_ptr<const std::vector<TaskView>> oracle_views = nullptr,
    std::shared_ptr<const OracleTruth> oracle_truth = nullptr);

/// What the scan loop asks for each interval (the Planner; stubs in tests).
class IntervalPlanner {
 public:
  virtual ~IntervalPlanner() = default;
  /// Plans one interval for the active robots (team ids in PlannerRobot::id) on the given maps.
  virtual IntervalPlan plan(const PlanningMaps& maps, const std::vector<PlannerRobot>& robots,
                            int interval) = 0;
};

class Planner final : public IntervalPlanner {
 public:
  /// Throws InvalidArgument naming the violated constraint for bad options or back-ends.
  Planner(PlannerOptions options, PlannerBackends backends);
  ~Planner() override;

  const PlannerOptions& options() const { return options_; }
  bool joint() const { return backends_.joint(); }

  IntervalPlan plan(const PlanningMaps& maps, const std::vector<PlannerRobot>& robots,
                    int interval) override;

 private:
  /// One interval for `free` (the robots without work; all of `robots` unless some are busy):
  /// tasks extracted for every robot, those near `committed_views` left out, dispatched among the
  /// free robots and smoothed (routes keep off every robot); coordinated when coordinate_here.
  /// The route oracle it makes (once there are tasks) is left in `made` for the caller.
  IntervalPlan plan_tasks(const PlanningMaps& maps, const std::vector<PlannerRobot>& robots,
                          const std::vector<PlannerRobot>& free,
                          const std::vector<Pose2>& committed_views, int interval,
                          bool coordinate_here, std::unique_ptr<GeodesicOracle>& made);
  std::unique_ptr<GeodesicOracle> route_oracle(const PlanningMaps& maps,
                                               const std::vector<Pose2>& robots) const;
  void dispatch_joint(IntervalPlan& out, const std::vector<PlannerRobot>& robots,
                      const GeodesicOracle& oracle, const std::vector<int>& task_ids, int interval);
  void coordinate(IntervalPlan& out, const std::vector<PlannerRobot>& robots,
                  const GeodesicOracle& oracle);
  /// The paper's loop with loop.keep_margin: plans everyone afresh, then replans with the robots
  /// whose previous plans are worth keeping as busy ones.
  IntervalPlan plan_keeping(const PlanningMaps& maps, const std::vector<PlannerRobot>& robots,
                            int interval);
  void dispatch_two_stage(IntervalPlan& out, const std::vector<PlannerRobot>& robots,
                          const GeodesicOracle& oracle, const std::vector<int>& task_ids);

  PlannerOptions options_;
  PlannerBackends backends_;
  /// A robot walled in by teammates (no task reachable around them) this many intervals in a
  /// row is planned through them.
  static constexpr int kWalledInIntervals = 5;
  /// Per robot: the last interval it was walled in and how many intervals in a row up to it.
  std::map<int, std::pair<int, int>> walled_in_;
};

}  // namespace omtscan
