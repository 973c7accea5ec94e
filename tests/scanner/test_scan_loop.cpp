// The scan loop on its own: a scripted team (tests/scanner/fake_team.hpp) and a stub planner, so
// that staleness, blocking, caps, termination and the ids observers see are checked directly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "core/error.hpp"
#include "scanner/loop/run_config.hpp"
#include "scanner/loop/scan_loop.hpp"
#include "scanner/mapping/planning_maps.hpp"
#include "tests/scanner/fake_team.hpp"

namespace omtscan {
namespace {

using test::FakeTeam;
using test::straight;

// Every robot drives metres(its team id) along +x to one task view (team ids throughout).
IntervalPlan drive_each(const std::vector<PlannerRobot>& robots,
                        const std::function<double(int)>& metres) {
  IntervalPlan p;
  for (const PlannerRobot& r : robots) {
    TaskView t;
    t.view = {r.pose.x + metres(r.id), r.pose.y, 0.0};
    t.importance = 2.0;
    p.tasks.tasks.push_back(t);
    p.robot_of_task.push_back(r.id);
    RobotPlan rp;
    rp.robot = r.id;
    rp.tasks = {static_cast<int>(p.tasks.tasks.size()) - 1};
    rp.smoothing.trajectory = straight(r.pose.position(), t.view.position(), r.speed);
    p.plans.push_back(rp);
  }
  return p;
}
IntervalPlan drive_each(const std::vector<PlannerRobot>& robots, double metres) {
  return drive_each(robots, [metres](int) { return metres; });
}

class StubPlanner final : public IntervalPlanner {
 public:
  std::function<IntervalPlan(const std::vector<PlannerRobot>&, int)> script;
  std::vector<std::vector<int>> seen;  // the robot ids asked for, per interval
  std::vector<double> at;              // the team time of each call
  const RobotTeam* team = nullptr;

  IntervalPlan plan(const PlanningMaps&, const std::vector<PlannerRobot>& robots,
                    int interval) override {
    std::vector<int> ids;
    for (const PlannerRobot& r : robots) ids.push_back(r.id);
    seen.push_back(ids);
    if (team) at.push_back(team->now());
    return script ? script(robots, interval) : drive_each(robots, 1.0);
  }
};

class Recorder final : public LoopObserver {
 public:
  std::vector<std::set<int>> plan_robots;  // RobotPlan::robot per interval
  std::vector<std::set<int>> task_robots;  // robot_of_task values per interval
  std::vector<int> intervals;
  std::function<bool()> stop;
  void on_plan(const IntervalRecord&, const IntervalPlan& plan, const PlanningMaps&) override {
    std::set<int> a, b;
    for (const RobotPlan& p : plan.plans) a.insert(p.robot);
    for (int r : plan.robot_of_task) b.insert(r);
    plan_robots.push_back(a);
    task_robots.push_back(b);
  }
  void on_interval(const IntervalRecord& rec) override { intervals.push_back(rec.index); }
  bool should_stop() override { return stop && stop(); }
};

ScanLoopOptions quick_options() {
  ScanLoopOptions o;
  o.initial_scan = false;
  o.horizon_s = 5.0;
  o.max_intervals = 20;
  return o;
}

std::vector<Pose2> row(int n) {
  std::vector<Pose2> p;
  for (int i = 0; i < n; ++i) p.push_back({0.0, 1.0 * i, 0.0});
  return p;
}

int count_events(const EpisodeResult& r, RobotEvent::Kind kind, int robot) {
  return static_cast<int>(std::count_if(r.events.begin(), r.events.end(), [&](const RobotEvent& e) {
    return e.kind == kind && e.robot == robot;
  }));
}

TEST(ScanLoop, EndsWhenThePlannerHasNoTaskLeft) {
  FakeTeam team(row(2));
  StubPlanner planner;
  planner.script = [](const std::vector<PlannerRobot>& robots, int interval) {
    return interval < 2 ? drive_each(robots, 1.0) : IntervalPlan{};
  };
  ScanMaps maps;
  const EpisodeResult r = ScanLoop(quick_options(), planner, team, maps).run();
  EXPECT_EQ(r.termination, Termination::kNoTaskAboveThreshold);
  ASSERT_EQ(r.intervals.size(), 3u);
  EXPECT_EQ(r.intervals.back().t_end, r.intervals.back().t_start);  // nothing executed
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(team.state(i).odometer_m, 2.0, 1e-9);
  EXPECT_EQ(r.dispatched.size(), 4u);
}

// loop.interval_end: the paper's loop replans for everyone as soon as one robot is done
// (robot 0 drives 0.5 m, robot 1 2 m: the first interval ends after about 1.7 s); all_finished
// waits for the last (about 6.7 s), and every plan handed out is recorded as a route.
TEST(ScanLoop, AnIntervalEndsWhenTheFirstOrTheLastRobotIsDone) {
  for (const IntervalEnd end : {IntervalEnd::kFirstFinished, IntervalEnd::kAllFinished}) {
    SCOPED_TRACE(to_string(end));
    FakeTeam team(row(2));
    StubPlanner planner;
    planner.script = [](const std::vector<PlannerRobot>& robots, int interval) {
      if (interval > 0) return IntervalPlan{};
      return drive_each(robots, [](int id) { return id == 0 ? 0.5 : 2.0; });
    };
    ScanLoopOptions o = quick_options();
    o.horizon_s = 20.0;
    o.interval_end = end;
    ScanMaps maps;
    const EpisodeResult r = ScanLoop(o, planner, team, maps).run();
    ASSERT_GE(r.intervals.size(), 2u);
    const double first = r.intervals[0].t_end - r.intervals[0].t_start;
    if (end == IntervalEnd::kFirstFinished)
      EXPECT_NEAR(first, 0.5 / 0.3, 0.1);
    else
      EXPECT_NEAR(first, 2.0 / 0.3, 0.1);
    ASSERT_EQ(r.intervals[0].routes.size(), 2u);
    EXPECT_NEAR(r.intervals[0].routes[1].length_m, 2.0, 1e-9);
  }
  EXPECT_EQ(parse_interval_end("all_finished"), IntervalEnd::kAllFinished);
  EXPECT_THROW(parse_interval_end("whenever"), UnknownNameError);
}

// loop.interval_end each_finished: when robot 0 is done, robot 1 (halfway along its 2 m) is
// handed to the planner as busy, with the rest of its plan from where it stands to its task view.
TEST(ScanLoop, EachFinishedHandsTheBusyRobotsRestOfPlanToThePlanner) {
  FakeTeam team(row(2));
  StubPlanner planner;
  std::vector<std::vector<PlannerRobot>> asked;
  planner.script = [&](const std::vector<PlannerRobot>& robots, int interval) {
    asked.push_back(robots);
    if (interval > 0) return IntervalPlan{};
    return drive_each(robots, [](int id) { return id == 0 ? 0.5 : 2.0; });
  };
  ScanLoopOptions o = quick_options();
  o.horizon_s = 20.0;
  o.interval_end = IntervalEnd::kEachFinished;
  ScanMaps maps;
  ScanLoop(o, planner, team, maps).run();
  ASSERT_GE(asked.size(), 2u);
  ASSERT_EQ(asked[1].size(), 2u);
  EXPECT_FALSE(asked[1][0].busy());  // done: free for new tasks
  ASSERT_TRUE(asked[1][1].busy());
  const TimedTrajectory& rest = asked[1][1].committed;
  EXPECT_NEAR(rest.points.front().x, asked[1][1].pose.x, 1e-9);
  EXPECT_NEAR(rest.points.front().t, 0.0, 1e-12);
  EXPECT_NEAR(rest.points.back().x, 2.0, 1e-9);
  EXPECT_TRUE(rest.points.back().is_task());
  EXPECT_NEAR(rest.duration(), (2.0 - asked[1][1].pose.x) / 0.3, 0.06);
}

// loop.recheck_views_s: a robot whose next view has nothing left worth scanning (here: every
// view, with the threshold above anything a view can bring) stops at the next check, and the
// interval ends; with a threshold of 0 the view on unscanned space is worth it and the robot
// drives its 2 m.
TEST(ScanLoop, ARobotWhoseNextViewWasCoveredOnTheWayStopsThere) {
  for (const double threshold : {1e6, 0.0}) {
    SCOPED_TRACE(threshold);
    FakeTeam team(row(1));
    StubPlanner planner;
    planner.script = [](const std::vector<PlannerRobot>& robots, int interval) {
      return interval > 0 ? IntervalPlan{} : drive_each(robots, 2.0);
    };
    ScanLoopOptions o = quick_options();
    o.horizon_s = 20.0;
    o.recheck_views_s = 0.5;
    o.view_threshold = threshold;
    ScanMaps maps;
    const EpisodeResult r = ScanLoop(o, planner, team, maps).run();
    if (threshold > 0.0) {
      EXPECT_EQ(r.covered_view_stops, 1);
      EXPECT_NEAR(team.state(0).odometer_m, 0.5 * 0.3, 0.02);
      EXPECT_NEAR(r.intervals[0].t_end - r.intervals[0].t_start, 0.5, 0.06);
    } else {
      EXPECT_EQ(r.covered_view_stops, 0);
      EXPECT_NEAR(team.state(0).odometer_m, 2.0, 1e-9);
    }
  }
}

// A planner that keeps handing out task views where the robots stand (hidden behind a teammate,
// say): nothing will change, so the second such interval ends the run instead of a cap. With
// all_finished the robot that has to move ends the interval when it is done, not the horizon.
TEST(ScanLoop, PlansThatNeverMoveARobotEndTheRun) {
  for (const IntervalEnd end : {IntervalEnd::kFirstFinished, IntervalEnd::kAllFinished}) {
    SCOPED_TRACE(to_string(end));
    FakeTeam team(row(2));
    StubPlanner planner;
    planner.script = [](const std::vector<PlannerRobot>& robots, int interval) {
      return drive_each(robots,
                        [interval](int id) { return interval == 0 && id == 1 ? 1.5 : 0.0; });
    };
    ScanLoopOptions o = quick_options();
    o.horizon_s = 120.0;
    o.interval_end = end;
    ScanMaps maps;
    const EpisodeResult r = ScanLoop(o, planner, team, maps).run();
    EXPECT_EQ(r.termination, Termination::kNoTaskAboveThreshold);
    ASSERT_EQ(r.intervals.size(), 3u);
    EXPECT_NEAR(r.intervals[0].t_end - r.intervals[0].t_start, 1.5 / 0.3, 0.1);
    EXPECT_NEAR(team.state(1).odometer_m, 1.5, 1e-9);
  }
}

// One robot planned 0.3 m every interval, driving at `speed`, for at most `max_intervals`; the
// record and how often the planner was asked.
std::pair<EpisodeResult, std::size_t> run_never_finishing(int max_intervals, double speed = 0.3) {
  FakeTeam team(row(1), speed);
  StubPlanner planner;
  planner.script = [](const std::vector<PlannerRobot>& robots, int) {
    return drive_each(robots, 0.3);
  };
  ScanLoopOptions o = quick_options();
  o.max_intervals = max_intervals;
  ScanMaps maps;
  EpisodeResult r = ScanLoop(o, planner, team, maps).run();
  return {std::move(r), planner.seen.size()};
}

// Plans that the team cannot carry out (robots held for ever, as behind a teammate that stopped
// responding: ros_end_to_end_fault once ran into the interval cap this way, 178 intervals without
// a metre or a frame): kStillIntervals such intervals in a row end the run; a robot that
// drives its 0.3 m every interval runs to the cap.
TEST(ScanLoop, IntervalsInWhichNoRobotMovesAndNothingIsFusedEndTheRun) {
  for (const double speed : {1e-6, 0.3}) {
    const EpisodeResult r = run_never_finishing(30, speed).first;
    if (speed < 1e-3) {
      EXPECT_EQ(r.termination, Termination::kNoTaskAboveThreshold);
      EXPECT_EQ(static_cast<int>(r.intervals.size()), ScanLoop::kStillIntervals);
      EXPECT_NE(r.termination_detail.find("out of reach"), std::string::npos);
    } else {
      EXPECT_EQ(r.termination, Termination::kIntervalCap);  // it drives 0.3 m every interval
    }
  }
}

TEST(ScanLoop, TheIntervalCapEndsARunThatNeverFinishes) {
  const auto [r, plans] = run_never_finishing(4);
  EXPECT_EQ(r.termination, Termination::kIntervalCap);
  EXPECT_EQ(r.intervals.size(), 4u);
  EXPECT_EQ(plans, 4u);
}

TEST(ScanLoop, TheTimeCapEndsARunThatNeverFinishes) {
  FakeTeam team(row(1));
  StubPlanner planner;
  planner.script = [](const std::vector<PlannerRobot>& robots, int) {
    return drive_each(robots, 100.0);  // never done within a horizon
  };
  ScanLoopOptions o = quick_options();
  o.horizon_s = 2.0;
  o.max_sim_time_s = 5.0;
  ScanMaps maps;
  const EpisodeResult r = ScanLoop(o, planner, team, maps).run();
  EXPECT_EQ(r.termination, Termination::kTimeCap);
  EXPECT_EQ(r.intervals.size(), 3u);  // planned at t = 0, 2, 4
  EXPECT_GE(r.sim_time_s, 5.0);
}

TEST(ScanLoop, ARobotWhosePoseStopsIsLeftOutUntilItReturns) {
  FakeTeam team(row(3));
  team.unresponsive = [](int i, double t) { return i == 1 && t >= 1.0 && t < 4.0; };
  StubPlanner planner;
  planner.team = &team;
  planner.script = [](const std::vector<PlannerRobot>& robots, int) {
    return drive_each(robots, 100.0);
  };
  ScanLoopOptions o = quick_options();
  o.horizon_s = 2.0;
  o.max_intervals = 5;
  ScanMaps maps;
  const EpisodeResult r = ScanLoop(o, planner, team, maps).run();
  ASSERT_EQ(planner.seen.size(), 5u);
  EXPECT_EQ(planner.seen[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(planner.seen[1], (std::vector<int>{0, 2}));  // t = 2: stale
  EXPECT_EQ(planner.seen[2], (std::vector<int>{0, 2}));  // t = 4: back, noticed while executing
  EXPECT_EQ(planner.seen[3], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(count_events(r, RobotEvent::Kind::kStale, 1), 1);
  EXPECT_EQ(count_events(r, RobotEvent::Kind::kRecovered, 1), 1);
  EXPECT_EQ(count_events(r, RobotEvent::Kind::kStale, 0), 0);
  // It was stopped when it went stale, and robots 0 and 2 were never stopped mid-plan by it.
  EXPECT_NE(std::find(team.stopped.begin(), team.stopped.end(), 1), team.stopped.end());
}

TEST(ScanLoop, NoRespondingRobotEndsTheScan) {
  FakeTeam team(row(2));
  team.unresponsive = [](int, double) { return true; };
  StubPlanner planner;
  ScanMaps maps;
  const EpisodeResult r = ScanLoop(quick_options(), planner, team, maps).run();
  EXPECT_EQ(r.termination, Termination::kNoActiveRobot);
  EXPECT_TRUE(planner.seen.empty());
}

TEST(ScanLoop, ObserversAndTheTeamSeeTeamIds) {
  // Robot 0 never responds: the planner is asked for robots 1 and 2 and answers with those ids.
  FakeTeam team(row(3));
  team.unresponsive = [](int i, double) { return i == 0; };
  StubPlanner planner;
  planner.script = [](const std::vector<PlannerRobot>& robots, int interval) {
    return interval < 1 ? drive_each(robots, 1.0) : IntervalPlan{};
  };
  Recorder rec;
  ScanMaps maps;
  const EpisodeResult r = ScanLoop(quick_options(), planner, team, maps, &rec).run();
  ASSERT_EQ(planner.seen.size(), 2u);
  EXPECT_EQ(planner.seen[0], (std::vector<int>{1, 2}));
  ASSERT_FALSE(rec.plan_robots.empty());
  EXPECT_EQ(rec.plan_robots[0], (std::set<int>{1, 2}));
  EXPECT_EQ(rec.task_robots[0], (std::set<int>{1, 2}));
  EXPECT_EQ(team.followed, (std::vector<int>{1, 2}));
  for (const DispatchedView& d : r.dispatched) EXPECT_TRUE(d.robot == 1 || d.robot == 2);
  EXPECT_NEAR(team.state(1).odometer_m, 1.0, 1e-9);
  EXPECT_NEAR(team.state(0).odometer_m, 0.0, 1e-12);
  EXPECT_EQ(r.intervals[0].tasks_per_robot, (std::vector<int>{0, 1, 1}));
  EXPECT_EQ(rec.intervals, (std::vector<int>{0, 1}));
}

TEST(ScanLoop, APlanForARobotNotAskedForIsDropped) {
  FakeTeam team(row(2));
  StubPlanner planner;
  planner.script = [](const std::vector<PlannerRobot>& robots, int) {
    IntervalPlan p = drive_each(robots, 1.0);
    for (RobotPlan& rp : p.plans) rp.robot += 7;  // ids that are not in the team
    return p;
  };
  ScanMaps maps;
  const EpisodeResult r = ScanLoop(quick_options(), planner, team, maps).run();
  EXPECT_TRUE(team.followed.empty());
  ASSERT_EQ(r.intervals.size(), 1u);
  EXPECT_EQ(r.termination, Termination::kNoTaskAboveThreshold);
  EXPECT_EQ(r.intervals[0].notes.size(), 2u);
}

TEST(ScanLoop, AnObstacleOnTheRouteStopsTheRobotAndReplans) {
  FakeTeam team(row(1));
  bool sent = false;
  team.on_step = [&](FakeTeam& t, TeamStep& step) {
    if (sent || t.now() < 1.0) return;
    sent = true;  // a lidar return 5 cm beside the route, 1.4 m ahead, in the obstacle band
    const Pose2 p = t.state(0).pose;
    step.scans.push_back({0, t.now(), {p.x, p.y, 0.35}, {{p.x + 1.4, p.y + 0.05, 0.5}}});
  };
  StubPlanner planner;
  planner.team = &team;
  planner.script = [](const std::vector<PlannerRobot>& robots, int interval) {
    return interval < 2 ? drive_each(robots, 3.0) : IntervalPlan{};
  };
  ScanMaps maps;
  const EpisodeResult r = ScanLoop(quick_options(), planner, team, maps).run();
  EXPECT_EQ(r.blocked_replans(), 1);
  EXPECT_EQ(count_events(r, RobotEvent::Kind::kBlocked, 0), 1);
  ASSERT_GE(planner.at.size(), 2u);
  EXPECT_NEAR(planner.at[1], 1.0, 0.06);  // replanned at once, not at the horizon or the goal
  EXPECT_NE(std::find(team.stopped.begin(), team.stopped.end(), 0), team.stopped.end());
  EXPECT_FALSE(maps.state().contact_cells().empty());  // the floor just off the hit is occupied
}

// A depth frame from a camera at (x, y, 1.1) looking along +x whose only returns are a patch
// `ahead` m in front at height z (a table edge), `left` m to the left of the camera's axis; every
// other pixel is dropped.
DepthFrame table_edge_frame(Pose2 at, double ahead, double z, double t, double left = 0.0) {
  DepthFrame f;
  f.robot = 0;
  f.stamp_s = t;
  f.origin = {at.x, at.y, 1.1};
  f.yaw = 0.0;
  f.depth.assign(static_cast<std::size_t>(f.width()) * f.height(), kDroppedDepth);
  const int u0 = static_cast<int>(f.camera.sim_cx() - left / ahead * f.camera.sim_fx());
  const int v0 = static_cast<int>(f.camera.sim_cy() + (1.1 - z) / ahead * f.camera.sim_fy());
  for (int v = v0 - 2; v <= v0 + 2; ++v)
    for (int u = u0 - 2; u <= u0 + 2; ++u)
      f.depth[static_cast<std::size_t>(v) * f.width() + u] = static_cast<float>(ahead);
  return f;
}

// One robot drives 3 m along +x (y = 0); at t = 1 s a frame shows a table edge 1.4 m ahead, `left`
// m to the left of the route. The episode, the team times of its plans, and whether the map holds
// the edge's voxel as occupied at the end (the frame was fused there).
struct TableEdgeRun {
  EpisodeResult result;
  std::vector<double> plan_times;
  bool edge_mapped = false;
};
TableEdgeRun drive_past_table_edge(double left, const ScanLoopOptions& o) {
  FakeTeam team(row(1));
  bool sent = false;
  Vec3 edge{};
  team.on_step = [&](FakeTeam& t, TeamStep& step) {
    if (sent || t.now() < 1.0) return;
    sent = true;
    const Pose2 at = t.state(0).pose;
    edge = {at.x + 1.4, at.y + left, 0.75};
    step.frames.push_back(table_edge_frame(at, 1.4, 0.75, t.now(), left));
  };
  StubPlanner planner;
  planner.team = &team;
  planner.script = [](const std::vector<PlannerRobot>& robots, int interval) {
    return interval < 2 ? drive_each(robots, 3.0) : IntervalPlan{};
  };
  ScanMaps maps;
  TableEdgeRun out{ScanLoop(o, planner, team, maps).run(), {}};
  out.plan_times = planner.at;
  const OccupancyMap& occ = maps.state().occupancy();
  // The patch's depth lands within a voxel or so of `edge` along the ray; its row and height are
  // those of the edge.
  for (double dx = -0.15; dx <= 0.15 + 1e-9; dx += 0.05)
    out.edge_mapped = out.edge_mapped || (sent && occ.state(occ.index_of(edge + Vec3{dx, 0, 0})) ==
                                                      VoxelState::kOccupied);
  return out;
}

TEST(ScanLoop, ATableEdgeTheCameraSeesOnTheRouteStopsTheRobotWhenCameraReplanIsOn) {
  for (const bool on : {false, true}) {
    ScanLoopOptions o = quick_options();
    o.camera_replan = on;
    const TableEdgeRun r = drive_past_table_edge(0.0, o);
    EXPECT_EQ(r.result.blocked_replans(), on ? 1 : 0) << on;
    if (on) {
      ASSERT_GE(r.plan_times.size(), 2u);
      EXPECT_NEAR(r.plan_times[1], 1.0, 0.06);  // replanned at once
    }
  }
}

// A camera voxel stands for a surface anywhere in its 0.1 m cell: the route keeps its clearance
// from cell centres (radius + half the cell's diagonal, 0.2507 m), so a voxel seen whose centre
// is within that of the route stops the robot, though farther than the radius (turtlebot3_house,
// 6 robots, seed 1, assignment.strategy time: a counter top's edge cell centred 0.22 m from the
// route, the disc touched its edge at 0.18 m). The patch 0.25 m to the route's left lies in the
// cell centred at y = 0.25, the one 0.35 m to the left at y = 0.35; with voxel_cell_reach off
// (the rule before) only the radius counts.
TEST(ScanLoop, ACameraVoxelTheDiscCouldTouchStopsTheRobotThoughItsCentreIsBeyondTheRadius) {
  struct Case {
    double left;
    bool cell_reach;
    int blocked;
  };
  for (const Case& c : {Case{0.25, true, 1}, Case{0.35, true, 0}, Case{0.25, false, 0}}) {
    ScanLoopOptions o = quick_options();
    o.camera_replan = true;
    o.voxel_cell_reach = c.cell_reach;
    const TableEdgeRun r = drive_past_table_edge(c.left, o);
    EXPECT_TRUE(r.edge_mapped) << c.left << " " << c.cell_reach;  // seen in every case
    EXPECT_EQ(r.result.blocked_replans(), c.blocked) << c.left << " " << c.cell_reach;
  }
}

// loop.unseen_look_m: nothing is seen yet (no frames), so every column ahead is unseen. A robot
// whose camera looks along its way needs no look; one whose camera is turned away looks once
// along its path (every column of the stretch then counts as looked at); not with the rule off,
// and not counted when the team cannot look.
TEST(ScanLoop, ARobotLooksAtUnseenFloorAheadOnlyWhenItsCameraIsTurnedAway) {
  struct Case {
    double camera_yaw, look_m;
    bool can_look;
    int looks;
  };
  for (const Case& c : {Case{0.0, 1.5, true, 0}, Case{kPi / 2, 1.5, true, 1},
                        Case{kPi / 2, 0.0, true, 0}, Case{kPi / 2, 1.5, false, 0}}) {
    FakeTeam team(row(1));
    team.can_look = c.can_look;
    StubPlanner planner;
    planner.script = [&](const std::vector<PlannerRobot>& robots, int interval) {
      if (interval > 0) return IntervalPlan{};
      IntervalPlan p = drive_each(robots, 1.2);  // within one look's stretch
      for (TrajectoryPoint& q : p.plans[0].smoothing.trajectory.points) q.yaw = c.camera_yaw;
      return p;
    };
    ScanMaps maps;
    ScanLoopOptions o = quick_options();
    o.unseen_look_m = c.look_m;
    const EpisodeResult r = ScanLoop(o, planner, team, maps).run();
    EXPECT_EQ(r.unseen_looks, c.looks) << c.camera_yaw << " " << c.look_m << " " << c.can_look;
    EXPECT_EQ(static_cast<int>(team.looks.size()), c.look_m > 0 && c.camera_yaw != 0.0 ? 1 : 0);
    if (c.looks == 1) {
      EXPECT_NEAR(team.looks[0].yaw, 0.0, 1e-9);  // along the path (+x)
      EXPECT_NEAR(team.looks[0].t, 0.0, 0.06);    // at once
    }
    EXPECT_NEAR(team.state(0).odometer_m, 1.2, 1e-9);  // it drove all the way
  }
}

TEST(ScanLoop, AReturnAboveTheBandDoesNotBlock) {
  FakeTeam team(row(1));
  team.on_step = [&](FakeTeam& t, TeamStep& step) {
    const Pose2 p = t.state(0).pose;  // a table top 2 m up, straight over the route
    step.scans.push_back({0, t.now(), {p.x, p.y, 0.35}, {{p.x + 1.0, p.y, 2.0}}});
  };
  StubPlanner planner;
  planner.script = [](const std::vector<PlannerRobot>& robots, int interval) {
    return interval < 1 ? drive_each(robots, 1.2) : IntervalPlan{};  // 4 s, within the horizon
  };
  ScanMaps maps;
  const EpisodeResult r = ScanLoop(quick_options(), planner, team, maps).run();
  EXPECT_EQ(r.blocked_replans(), 0);
  EXPECT_NEAR(team.state(0).odometer_m, 1.2, 1e-9);
}

TEST(ScanLoop, AStopRequestEndsTheScan) {
  FakeTeam team(row(1));
  StubPlanner planner;
  Recorder rec;
  rec.stop = [&] { return rec.intervals.size() >= 2; };
  ScanMaps maps;
  const EpisodeResult r = ScanLoop(quick_options(), planner, team, maps, &rec).run();
  EXPECT_EQ(r.termination, Termination::kStopped);
  EXPECT_EQ(r.intervals.size(), 2u);
}

TEST(ScanLoop, TheInitialScanTurnsEveryRobotOnce) {
  FakeTeam team(row(2));
  StubPlanner planner;
  planner.script = [](const std::vector<PlannerRobot>&, int) { return IntervalPlan{}; };
  ScanLoopOptions o = quick_options();
  o.initial_scan = true;
  ScanMaps maps;
  const EpisodeResult r = ScanLoop(o, planner, team, maps).run();
  EXPECT_EQ(team.followed, (std::vector<int>{0, 1}));
  EXPECT_NEAR(r.sim_time_s, kTwoPi / o.yaw_rate, 0.06);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(team.state(i).odometer_m, 0.0, 1e-12);
}

TEST(ScanLoopOptions, FromConfigGivesTheDefaults) {
  const ScanLoopOptions a = ScanLoopOptions::from_config(default_config(run_config_schema()));
  const ScanLoopOptions b;
  EXPECT_EQ(a.horizon_s, b.horizon_s);
  EXPECT_EQ(a.max_sim_time_s, b.max_sim_time_s);
  EXPECT_EQ(a.max_intervals, b.max_intervals);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.initial_scan, b.initial_scan);
  EXPECT_EQ(a.interval_end, b.interval_end);
  EXPECT_EQ(a.keep_margin, b.keep_margin);
  EXPECT_EQ(a.recheck_views_s, b.recheck_views_s);
  EXPECT_EQ(a.view_threshold, b.view_threshold);
  EXPECT_EQ(a.teammate_filter, b.teammate_filter);
  EXPECT_EQ(a.camera_replan, b.camera_replan);
  EXPECT_EQ(a.body_height, b.body_height);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_DOUBLE_EQ(a.yaw_rate, b.yaw_rate);
  EXPECT_EQ(b.validate(), "");
}

TEST(ScanLoopOptions, ValidateNamesTheViolatedConstraint) {
  const auto why = [](std::function<void(ScanLoopOptions&)> f) {
    ScanLoopOptions o;
    f(o);
    return o.validate();
  };
  EXPECT_NE(why([](auto& o) { o.horizon_s = 0; }).find("horizon_s"), std::string::npos);
  EXPECT_NE(why([](auto& o) { o.dt = NAN; }).find("dt"), std::string::npos);
  EXPECT_NE(why([](auto& o) { o.dt = 20; }).find("horizon_s"), std::string::npos);
  EXPECT_NE(why([](auto& o) { o.max_intervals = 0; }).find("max_intervals"), std::string::npos);
  EXPECT_NE(why([](auto& o) { o.radius = -1; }).find("radius"), std::string::npos);
  FakeTeam team(row(1));
  StubPlanner planner;
  ScanMaps maps;
  ScanLoopOptions bad;
  bad.dt = -1;
  EXPECT_THROW(ScanLoop(bad, planner, team, maps), InvalidArgument);
}

}  // namespace
}  // namespace omtscan
