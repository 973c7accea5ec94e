// The scan-and-plan loop (DESIGN section 2): an initial 360-degree turn of every robot, then
// planning intervals — maps, tasks, dispatch, smoothing — each executed for at most the horizon or
// until a robot finishes its tasks, frames fused as they arrive, until no reachable task is above
// the threshold (or a safety cap ends the run with its reason). Works through RobotTeam only.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "core/config.hpp"
#include "core/geometry.hpp"
#include "scanner/loop/planner.hpp"
#include "scanner/loop/robot.hpp"
#include "scanner/mapping/teammate_filter.hpp"

namespace omtscan {

enum class Termination {
  kNoTaskAboveThreshold,  // the normal end: nothing worth scanning that a robot can reach
  kIntervalCap,
  kTimeCap,
  kNoActiveRobot,
  kStopped,  // the observer asked to stop (SIGINT, ROS shutdown)
};
std::string to_string(Termination t);

/// A robot's plan for an interval as handed to it: what the waste accounting compares the drive
/// with (scanner/loop/waste_accounting.hpp).
struct PlannedRoute {
  int robot = 0;
  double length_m = 0.0;     // the planned path's length
  std::vector<Pose2> views;  // the task views on it, in visiting order
  /// The rest of the robot's previous plan, kept (asynchronous replanning): its views were
  /// handed out before and are counted there.
  bool carried = false;
};

struct IntervalRecord {
  int index = 0;
  double t_start = 0.0;
  double t_end = 0.0;
  int active_robots = 0;
  std::vector<PlannerRobot> robots;  // the active robots as planned for (poses at t_start)
  int tasks = 0;                     // extracted
  int assigned = 0;                  // dispatched to a robot this interval
  int unreachable = 0;
  double importance_sum = 0.0;  // of the extracted tasks, m^2
  std::vector<int> tasks_per_robot;
  StageTimes times;                         // planning time by stage (PT = times.total_ms())
  std::optional<ObjectiveTerms> objective;  // OMT objective of the assignment (two-stage only)
  int frames_total = 0;  // frames fused before planning; after execution, up to its end
  std::vector<std::string> fallbacks;
  std::vector<std::string> notes;
  std::optional<CoordinationRecord> coordination;  // physical teams: what the stage did
  std::vector<PlannedRoute> routes;                // every plan handed to a robot
};

struct PathSample {
  double t = 0.0;
  int robot = 0;
  double x = 0.0, y = 0.0, yaw = 0.0;
};

struct DispatchedView {
  int interval = 0;
  int robot = 0;
  TaskView view;
};

struct EpisodeResult {
  Termination termination = Termination::kNoTaskAboveThreshold;
  std::string termination_detail;
  std::vector<IntervalRecord> intervals;
  std::vector<RobotEvent> events;
  std::vector<PathSample> driven;  // every robot's pose at every step it moved or turned
  std::vector<int> frames_per_robot;
  int frames = 0;
  int teammate_pixels_dropped = 0;  // depth pixels on a teammate's body, not fused
  int teammate_hits_dropped = 0;    // range hits on a teammate's body, not used
  /// The coordination stage's planned waits as executed (absolute start time; the part of each
  /// that fell before its interval ended), and its space-time detours.
  std::vector<CoordinationWait> waits;
  double planned_wait_s = 0.0;
  int coordination_replans = 0;
  /// loop.recheck_views_s: robots stopped because the next view on their plan had nothing left
  /// worth scanning (teammates' or their own frames on the way covered it).
  int covered_view_stops = 0;
  /// loop.unseen_look_m: looks a robot stopped for, at floor ahead not yet seen at every height.
  int unseen_looks = 0;
  double sim_time_s = 0.0;
  double planning_time_ms = 0.0;           // summed over intervals
  IntervalPlan last_plan;                  // the last non-empty plan (for pictures)
  std::vector<DispatchedView> dispatched;  // every task view handed to a robot, by interval
  int count(RobotEvent::Kind kind) const;
  int collisions() const { return count(RobotEvent::Kind::kCollision); }
  /// Intervals cut short by an obstacle seen on a planned path.
  int blocked_replans() const { return count(RobotEvent::Kind::kBlocked); }
  /// Times two robots' discs began to overlap (the simulator lets them pass).
  int robot_contacts() const { return count(RobotEvent::Kind::kRobotContact); }
};

/// Hooks for progress display, per-interval metrics, interval dumps and stopping.
class LoopObserver {
 public:
  virtual ~LoopObserver() = default;
  /// After planning interval `record.index` (before it is executed).
  virtual void on_plan(const IntervalRecord& record, const IntervalPlan& plan,
                       const PlanningMaps& maps) {
    (void)record;
    (void)plan;
    (void)maps;
  }
  /// After the interval was executed (frames fused).
  virtual void on_interval(const IntervalRecord& record) { (void)record; }
  virtual bool should_stop() { return false; }
};

class ScanMaps;

/// When an interval ends before its horizon (loop.interval_end).
enum class IntervalEnd {
  kFirstFinished,  // the paper: as soon as one robot has done its tasks, every robot replans
  kAllFinished,    // once every robot has done its tasks
  /// As soon as one robot has done its tasks, but only the robots without work get new plans:
  /// the others keep the rest of theirs (asynchronous replanning; the planner leaves their
  /// remaining task views to them).
  kEachFinished,
};
IntervalEnd parse_interval_end(const std::string& name);  // throws UnknownNameError
std::vector<std::string> interval_end_choices();          // the valid names
std::string to_string(IntervalEnd e);

/// The loop's own settings (DESIGN defaults; the `loop` and `robots` sections of a run config).
struct ScanLoopOptions {
  double horizon_s = 15.0;         // loop.horizon_s: execute each plan at most this long, s
  double max_sim_time_s = 3600.0;  // loop.max_sim_time_s: safety cap, s
  int max_intervals = 200;         // loop.max_intervals: safety cap
  double dt = 0.05;                // loop.dt: team step, s
  bool initial_scan = true;        // loop.initial_scan: every robot turns 360 degrees first
  IntervalEnd interval_end = IntervalEnd::kFirstFinished;  // loop.interval_end
  /// loop.keep_margin >= 0 (first_finished): at a replan every robot offers the rest of its plan
  /// (PlannerRobot::previous) for the planner to keep unless a new one is better by the margin.
  double keep_margin = -1.0;
  /// loop.recheck_views_s > 0: this often, each driving robot's next task view is re-scored on the
  /// scan so far; one with no more importance than `view_threshold` (loop.termination_threshold)
  /// ends the robot's plan there, so the interval ends as if it had finished. 0: off (the paper).
  double recheck_views_s = 0.0;
  double view_threshold = 1.5;
  double radius = 0.18;       // robots.radius, m
  double yaw_rate = kPi / 2;  // robots.max_yaw_rate_deg, in rad/s
  /// Depth pixels and range hits on a teammate's body (its disc up to body_height, grown by
  /// teammate_margin, at its pose at the frame's stamp) are dropped before fusion. On for
  /// physical robots (robots.physical; always on real robots).
  bool teammate_filter = true;
  double body_height = 0.5;  // robots.height, m
  /// Band voxels a depth frame newly finds occupied count like range hits: one on a robot's
  /// remaining path stops it and replans (a table top seen only when the camera looks ahead).
  /// On for physical robots.
  bool camera_replan = true;
  /// loop.unseen_look_m > 0 (physical teams): a driving robot whose disc would within this many
  /// metres of its path cover floor not yet seen at every height (Traversability2D::unseen,
  /// not driven over), with the camera turned away from it, stops and looks there first; what
  /// the look finds occupied stops it (camera_replan). Each column is looked at once. As
  /// path.look_ahead, 1.5 m by default: from there the camera at 1.1 m sees a column from 0.5 m
  /// up. 0: off (the paper).
  double unseen_look_m = 0.0;
  /// A camera voxel stands for a surface anywhere in its cell: it blocks a path within the radius
  /// plus half the cell's diagonal of its centre (the clearance routes keep from cell centres),
  /// and the look tests the columns within that of the path. false: the radius, and the radius
  /// plus half a cell (loop.voxel_cell_reach; the rule before, kept for the blind-spot controls).
  bool voxel_cell_reach = true;
  double teammate_margin = 0.1;  // m

  static ScanLoopOptions from_config(const ResolvedConfig& config);
  /// "" when valid, else the first violated constraint, naming the field.
  std::string validate() const;
};

class ScanLoop {
 public:
  // Intervals in a row in which no robot drove a centimetre and no frame was fused: the tasks left
  // are out of reach (behind a robot that stopped responding, say) and nothing will change.
  static constexpr int kStillIntervals = 10;
  /// Runs `planner`'s plans on `team`, fusing into `maps`. Throws InvalidArgument naming the
  /// violated constraint for bad options.
  ScanLoop(ScanLoopOptions options, IntervalPlanner& planner, RobotTeam& team, ScanMaps& maps,
           LoopObserver* observer = nullptr);
  ~ScanLoop();
  EpisodeResult run();

 private:
  void execute(double horizon, const std::vector<bool>& planned, EpisodeResult& result);
  void fuse(TeamStep& step, EpisodeResult& result);
  void initial_scan(EpisodeResult& result);
  void mark_bumper(const RobotState& robot, const RobotEvent& collision);
  /// A range hit that robot i's remaining planned path would touch (within its radius of a path
  /// segment): one in a cell first marked during execution, or one of its own latest sweep.
  struct PathConflict {
    Point2 hit, from, to;  // the hit and the path segment
    bool mapped = false;   // a camera voxel (in the occupancy map already), not a range hit
  };
  static constexpr double kOwnSweepLookahead =
      1.0;                                       // m of path checked against the robot's own sweep
  static constexpr double kLookCheck_s = 0.2;    // s between unseen_look_m checks
  static constexpr double kContactInset = 0.05;  // m from the hit towards the path, marked occupied
  std::optional<PathConflict> blocking_hit(int i) const;
  /// loop.unseen_look_m: the first point within unseen_look_m along robot i's remaining plan
  /// where its disc would cover an unseen column not looked at before; none if there is none. The
  /// unseen columns of the whole stretch are then remembered as looked at.
  std::optional<Point2> unseen_ahead(int i, const RobotState& s);
  void look_before_unseen(const std::vector<bool>& planned, EpisodeResult& result);
  /// The rest of robot i's plan from where it has got, starting at its pose now (t = 0), with the
  /// task views it has not taken; empty when it is idle or nearly done.
  TimedTrajectory rest_of_plan(int i) const;
  /// The next task view on robot i's plan that it has not reached, if any.
  std::optional<Pose2> next_view(int i) const;

  ScanLoopOptions options_;
  IntervalPlanner& planner_;
  RobotTeam& team_;
  ScanMaps& maps_;
  LoopObserver* observer_;
  std::vector<Point2> last_footprint_;
  std::vector<bool> stale_;
  std::vector<TimedTrajectory> plans_;  // per robot: what it follows now ...
  std::vector<double> plan_t0_;         // ... since this time
  std::vector<Point2> fresh_hits_;      // range hits in newly marked cells since the plan
  std::vector<Point2> fresh_voxels_;    // band voxels a frame newly found occupied (camera_replan)
  std::unordered_set<std::uint64_t> looked_at_;  // unseen columns a look was for (unseen_look_m)
  std::vector<std::vector<Point2>> sweep_hits_;  // per robot: its sweep's in-band hits this step
  /// Every robot's recent poses (time, position), for the teammate filter at a frame's stamp.
  std::vector<std::vector<std::pair<double, Point2>>> pose_history_;
  void record_poses();
  std::vector<TeammateBody> bodies_at(double t) const;
};

/// A turn in place through 2 pi at the yaw-rate limit (the initial scan).
TimedTrajectory turn_in_place(Pose2 at, double yaw_rate);
/// What robot `robot` is handed when it follows `trajectory`: its length and its task views.
PlannedRoute planned_route(int robot, const TimedTrajectory& trajectory);

}  // namespace omtscan
