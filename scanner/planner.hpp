// One planning interval, stage by stage (DESIGN section 2): task extraction, dispatch (assigner +
// sequencer, or a joint dispatcher), path smoothing and the camera trajectory of every robot.
// Back-ends come from the registries by the names in the run config; a solver that fails falls
// back to a simpler one (recorded). Stage times are measured here, around the solver calls.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "formulations/assignment/objective.hpp"
#include "formulations/grid/geodesic.hpp"
#include "scanner/planning_maps.hpp"
#include "scanner/task_source.hpp"
#include "solvers/smoothing/smoother.hpp"

namespace omtscan {

class Assigner;
class Sequencer;
class Dispatcher;

struct PlannerRobot {
  int id = 0;  // index in the team
  Pose2 pose{};
  double speed = 0.3;
};

struct RobotPlan {
  int robot = 0;
  std::vector<int> tasks;         // indices into IntervalPlan::tasks.tasks, in visiting order
  std::vector<Point2> raw_route;  // the sampled grid route before smoothing
  SmoothingResult smoothing;      // smoothed path and camera trajectory
};

struct StageTimes {
  double maps_ms = 0.0, tasks_ms = 0.0, assign_ms = 0.0, route_ms = 0.0, smooth_ms = 0.0;
  double total_ms() const { return maps_ms + tasks_ms + assign_ms + route_ms + smooth_ms; }
};

struct IntervalPlan {
  TaskSet tasks;                   // what the task source returned
  std::vector<int> robot_of_task;  // per task: robot index, -1 unassigned this interval
  std::vector<RobotPlan> plans;    // robots with work
  int unreachable_tasks = 0;       // tasks no active robot can reach (not dispatched)
  // The OMT objective of the interval's assignment (two-stage dispatch only; a joint dispatcher
  // has no assignment objective). Non-finite when a task went to a robot that cannot reach it.
  std::optional<ObjectiveTerms> objective;
  std::vector<std::string> fallbacks;  // "assignment: lloyd_capacity -> greedy (reason)", ...
  std::vector<std::string> notes;      // other things worth recording
  StageTimes times;
  bool no_tasks() const { return tasks.tasks.empty(); }
};

struct PlannerSettings {
  double path_spacing = 0.1;  // smoothing sample spacing, m
  double lambda = 10.0;       // task anchor weight
  double radius = 0.18;       // robot radius = required clearance, m
  double max_yaw_rate = kPi / 2;
  double threshold = 1.5;    // termination threshold, m^2
  double snap_radius = 0.5;  // points this close to free space are snapped onto it, m
};

/// Throws ConfigError unless the config has either a dispatch back-end, or assignment and routing
/// back-ends, but not both.
void check_dispatch_combination(const ResolvedConfig& config);

class Planner {
 public:
  /// Creates the back-ends named in the config. `seed` feeds every back-end that declares a
  /// `seed` parameter (a stream per interval, so runs with the same seed repeat exactly).
  Planner(const ResolvedConfig& config, std::uint64_t seed);
  ~Planner();

  const PlannerSettings& settings() const { return settings_; }
  bool joint() const { return dispatcher_ != nullptr; }

  /// Plans one interval for the active robots on the given maps. `reference` is the complete
  /// scene's maps for the known_scene source (UB), else null.
  IntervalPlan plan(const PlanningMaps& maps, const std::vector<PlannerRobot>& robots, int interval,
                    const PlanningMaps* reference = nullptr);

 private:
  void dispatch_joint(IntervalPlan& out, const std::vector<PlannerRobot>& robots,
                      const GeodesicOracle& oracle, const std::vector<int>& task_ids, int interval);
  void dispatch_two_stage(IntervalPlan& out, const std::vector<PlannerRobot>& robots,
                          const GeodesicOracle& oracle, const std::vector<int>& task_ids);

  PlannerSettings settings_;
  std::uint64_t seed_;
  const ResolvedConfig* config_;
  std::unique_ptr<TaskSource> tasks_;
  std::unique_ptr<Assigner> assigner_;
  std::unique_ptr<Assigner> assigner_fallback_;
  std::unique_ptr<Sequencer> sequencer_;
  std::unique_ptr<Sequencer> sequencer_fallback_;
  std::unique_ptr<Dispatcher> dispatcher_;
  std::unique_ptr<Smoother> smoother_;
  std::string assigner_name_, sequencer_name_, dispatcher_name_;
};

}  // namespace omtscan
