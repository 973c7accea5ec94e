// The planner on its own: stub task sources and real or stub back-ends on a small free floor, so
// that the index space at its boundary, its fallbacks and its checks are tested directly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.hpp"
#include "scanner/loop/planner.hpp"
#include "scanner/loop/run_config.hpp"
#include "scanner/loop/scan_loop.hpp"
#include "solvers/assignment/assigner.hpp"
#include "solvers/registries.hpp"
#include "solvers/routing/dispatcher.hpp"
#include "solvers/routing/sequencer.hpp"
#include "tests/scanner/fake_team.hpp"

namespace omtscan {
namespace {

// Returns the same task views every interval.
class FixedTasks final : public TaskSource {
 public:
  explicit FixedTasks(std::vector<Pose2> views) : views_(std::move(views)) {}
  std::string name() const override { return "fixed"; }
  TaskSet extract(const PlanningMaps&, const TaskContext&) override {
    TaskSet s;
    for (const Pose2& v : views_) s.tasks.push_back({v, 2.0, 1.0, {v.x, v.y, 1.0}});
    s.summary = SolveSummary::success("fixed", 1, "");
    return s;
  }

 private:
  std::vector<Pose2> views_;
};

// Back-ends that always fail, to see the planner take (and record) their fallbacks.
SolveSummary refusal() {
  return SolveSummary::failure("stub", SolveStatus::kFailed, "stub says no");
}

class FailingAssigner final : public Assigner {
 public:
  std::string_view name() const override { return "stub"; }

 protected:
  AssignmentResult solve(const AssignmentGeodesics& geo) const override {
    AssignmentResult r;  // a partition, as every result must be: everything unassigned
    r.assignment = Assignment::empty(geo.problem().robots.size(), geo.problem().tasks.size());
    r.summary = refusal();
    return r;
  }
};

class FailingSequencer final : public Sequencer {
 public:
  std::string_view name() const override { return "stub"; }

 protected:
  RoutingResult solve(const RoutingProblem&) const override {
    RoutingResult r;
    r.summary = refusal();
    return r;
  }
};

class FailingDispatcher final : public Dispatcher {
 public:
  std::string_view name() const override { return "stub"; }

 protected:
  DispatchResult solve(const MultiRoutingProblem&) const override {
    DispatchResult r;
    r.summary = refusal();
    return r;
  }
};

// Gives task k to robot robot_of(k, R) (to steer a test's routes).
class SteeredAssigner final : public Assigner {
 public:
  using Rule = std::size_t (*)(std::size_t task, std::size_t robots);
  explicit SteeredAssigner(Rule rule) : rule_(rule) {}
  std::string_view name() const override { return "steered"; }

 protected:
  AssignmentResult solve(const AssignmentGeodesics& geo) const override {
    const auto& p = geo.problem();
    AssignmentResult r;
    r.assignment = Assignment::empty(p.robots.size(), p.tasks.size());
    r.assignment.unassigned.clear();
    for (std::size_t k = 0; k < p.tasks.size(); ++k)
      r.assignment.tasks_of_robot[rule_(k, p.robots.size())].push_back(static_cast<int>(k));
    r.summary = SolveSummary::success("steered", 1, "");
    return r;
  }

 private:
  Rule rule_;
};

std::unique_ptr<Assigner> all_to_first() {
  return std::make_unique<SteeredAssigner>([](std::size_t, std::size_t) { return std::size_t{0}; });
}
std::unique_ptr<Assigner> by_index() {
  return std::make_unique<SteeredAssigner>([](std::size_t k, std::size_t n) { return k % n; });
}

template <class Interface, class Stub>
std::unique_ptr<Interface> failing_then(const Registry<Interface>& registry, const char* fallback) {
  auto stub = std::make_unique<Stub>();
  std::vector<std::unique_ptr<Interface>> chain;
  if (fallback) chain.push_back(registry.create(fallback));
  stub->set_fallbacks(std::move(chain));
  return stub;
}

// A 4 m x 3 m floor known free (robot footprints everywhere), unknown around it.
class FreeFloor : public ::testing::Test {
 protected:
  void SetUp() override {
    for (double x = 0.0; x <= 4.0 + 1e-9; x += 0.1)
      for (double y = 0.0; y <= 3.0 + 1e-9; y += 0.1) maps_.mark_footprint({x, y}, 0.2);
    floor_ = maps_.planning_maps();
  }

  static std::vector<Pose2> views() {
    return {{1.0, 1.0, 0.0}, {3.0, 1.0, 0.0}, {1.0, 2.0, kPi}, {3.0, 2.0, kPi}, {2.0, 1.5, 0.5}};
  }
  static std::vector<PlannerRobot> robots() {  // team ids 0, 2, 5 (1, 3, 4 stale or absent)
    return {{0, {0.5, 0.5, 0.0}, 0.3}, {2, {3.5, 2.5, 0.0}, 0.3}, {5, {2.0, 0.5, 0.0}, 0.3}};
  }
  PlannerBackends two_stage() const {
    PlannerBackends b;
    b.tasks = std::make_unique<FixedTasks>(views());
    b.assigner = assigner_registry().create("greedy");
    b.sequencer = sequencer_registry().create("nearest");
    b.smoother = smoother_registry().create("none");
    return b;
  }
  PlannerBackends joint() const {
    PlannerBackends b;
    b.tasks = std::make_unique<FixedTasks>(views());
    b.dispatcher = [](int) { return dispatcher_registry().create("genetic_mtsp"); };
    b.smoother = smoother_registry().create("none");
    return b;
  }

  ScanMaps maps_;
  PlanningMaps floor_;
};

// Plans and robot_of_task name the team ids they were given, every task at most once, and the
// two agree.
void expect_team_ids(const IntervalPlan& p, const std::vector<PlannerRobot>& robots) {
  std::set<int> ids;
  for (const PlannerRobot& r : robots) ids.insert(r.id);
  ASSERT_EQ(p.robot_of_task.size(), p.tasks.tasks.size());
  for (int r : p.robot_of_task) EXPECT_TRUE(r == -1 || ids.count(r)) << r;
  std::set<int> seen_tasks, seen_robots;
  for (const RobotPlan& plan : p.plans) {
    EXPECT_TRUE(ids.count(plan.robot)) << plan.robot;
    EXPECT_TRUE(seen_robots.insert(plan.robot).second) << "two plans for robot " << plan.robot;
    for (int t : plan.tasks) {
      EXPECT_TRUE(seen_tasks.insert(t).second) << "task " << t << " twice";
      EXPECT_EQ(p.robot_of_task[static_cast<std::size_t>(t)], plan.robot);
    }
    // The path starts where that robot stands.
    const auto it = std::find_if(robots.begin(), robots.end(),
                                 [&](const PlannerRobot& r) { return r.id == plan.robot; });
    ASSERT_FALSE(plan.smoothing.path.empty());
    EXPECT_LT(distance(plan.smoothing.path.front(), it->pose.position()), 1e-6);
  }
  for (std::size_t k = 0; k < p.robot_of_task.size(); ++k) {
    if (p.robot_of_task[k] >= 0) {
      EXPECT_TRUE(seen_tasks.count(static_cast<int>(k))) << k;
    }
  }
}

TEST_F(FreeFloor, TwoStagePlansCarryTeamIds) {
  Planner planner(PlannerOptions{}, two_stage());
  const IntervalPlan p = planner.plan(floor_, robots(), 0);
  ASSERT_EQ(p.tasks.tasks.size(), 5u);
  EXPECT_EQ(p.unreachable_tasks, 0);
  ASSERT_FALSE(p.plans.empty());
  expect_team_ids(p, robots());
  EXPECT_TRUE(p.fallbacks.empty());
  EXPECT_TRUE(p.objective.has_value());
}

TEST_F(FreeFloor, JointPlansCarryTeamIds) {
  Planner planner(PlannerOptions{}, joint());
  const IntervalPlan p = planner.plan(floor_, robots(), 3);
  ASSERT_FALSE(p.plans.empty());
  expect_team_ids(p, robots());
  EXPECT_FALSE(p.objective.has_value());
  int assigned = 0;
  for (int r : p.robot_of_task) assigned += r >= 0;
  EXPECT_EQ(assigned, 5);
}

TEST_F(FreeFloor, NoRobotsOrNoTasksGiveAnEmptyPlan) {
  Planner planner(PlannerOptions{}, two_stage());
  EXPECT_TRUE(planner.plan(floor_, {}, 0).plans.empty());
  PlannerBackends b = two_stage();
  b.tasks = std::make_unique<FixedTasks>(std::vector<Pose2>{});
  Planner none(PlannerOptions{}, std::move(b));
  const IntervalPlan p = none.plan(floor_, robots(), 0);
  EXPECT_TRUE(p.no_tasks());
  EXPECT_TRUE(p.plans.empty());
}

TEST_F(FreeFloor, ViewsOffTheFreeFloorAreUnreachable) {
  PlannerBackends b = two_stage();
  b.tasks = std::make_unique<FixedTasks>(std::vector<Pose2>{{1.0, 1.0, 0.0}, {9.0, 9.0, 0.0}});
  Planner planner(PlannerOptions{}, std::move(b));
  const IntervalPlan p = planner.plan(floor_, robots(), 0);
  EXPECT_EQ(p.unreachable_tasks, 1);
  EXPECT_EQ(p.robot_of_task[1], -1);
  EXPECT_GE(p.robot_of_task[0], 0);
}

TEST_F(FreeFloor, IncompleteOrMixedBackEndsAreRejected) {
  {
    PlannerBackends b = two_stage();
    b.dispatcher = [](int) { return dispatcher_registry().create("genetic_mtsp"); };
    EXPECT_NE(b.validate().find("joint dispatcher"), std::string::npos);
    EXPECT_THROW(Planner(PlannerOptions{}, std::move(b)), InvalidArgument);
  }
  {
    PlannerBackends b = two_stage();
    b.sequencer.reset();
    EXPECT_NE(b.validate().find("sequencer"), std::string::npos);
  }
  {
    PlannerBackends b = two_stage();
    b.smoother.reset();
    EXPECT_EQ(b.validate(), "no smoother");
  }
  PlannerOptions bad;
  bad.radius = 0.0;
  EXPECT_NE(bad.validate().find("radius"), std::string::npos);
  EXPECT_THROW(Planner(bad, two_stage()), InvalidArgument);
}

TEST_F(FreeFloor, AFailingAssignerFallsBackAndItIsRecorded) {
  PlannerBackends b = two_stage();
  b.assigner = failing_then<Assigner, FailingAssigner>(assigner_registry(), "greedy");
  Planner planner(PlannerOptions{}, std::move(b));
  const IntervalPlan p = planner.plan(floor_, robots(), 0);
  ASSERT_EQ(p.fallbacks.size(), 1u);
  EXPECT_EQ(p.fallbacks[0].rfind("assignment: stub -> greedy (", 0), 0u) << p.fallbacks[0];
  EXPECT_NE(p.fallbacks[0].find("stub says no"), std::string::npos) << p.fallbacks[0];
  ASSERT_FALSE(p.plans.empty());  // greedy's plan is executed
  expect_team_ids(p, robots());
}

TEST_F(FreeFloor, AFailingAssignerWithoutFallbackGivesNoPlan) {
  PlannerBackends b = two_stage();
  b.assigner = failing_then<Assigner, FailingAssigner>(assigner_registry(), nullptr);
  Planner planner(PlannerOptions{}, std::move(b));
  const IntervalPlan p = planner.plan(floor_, robots(), 0);
  EXPECT_TRUE(p.fallbacks.empty());
  EXPECT_TRUE(p.plans.empty());
  EXPECT_FALSE(p.objective.has_value());
  for (int r : p.robot_of_task) EXPECT_EQ(r, -1);
}

TEST_F(FreeFloor, AFailingSequencerFallsBackPerRobotAndItIsRecorded) {
  PlannerBackends b = two_stage();
  b.sequencer = failing_then<Sequencer, FailingSequencer>(sequencer_registry(), "nearest");
  Planner planner(PlannerOptions{}, std::move(b));
  const IntervalPlan p = planner.plan(floor_, robots(), 0);
  ASSERT_FALSE(p.plans.empty());
  EXPECT_EQ(p.fallbacks.size(), p.plans.size());  // one record per robot with tasks
  for (const std::string& f : p.fallbacks) {
    EXPECT_EQ(f.rfind("routing robot ", 0), 0u) << f;
    EXPECT_NE(f.find(": stub -> nearest ("), std::string::npos) << f;
  }
  expect_team_ids(p, robots());
}

TEST_F(FreeFloor, AFailingDispatcherLeavesTheIntervalWithoutAPlan) {
  PlannerBackends b = joint();
  b.dispatcher = [](int) { return std::make_unique<FailingDispatcher>(); };
  Planner planner(PlannerOptions{}, std::move(b));
  const IntervalPlan p = planner.plan(floor_, robots(), 0);
  EXPECT_TRUE(p.plans.empty());
  ASSERT_EQ(p.fallbacks.size(), 1u);
  EXPECT_EQ(p.fallbacks[0].rfind("dispatch: stub failed (", 0), 0u) << p.fallbacks[0];
}

TEST_F(FreeFloor, EachIntervalGetsItsOwnDispatcher) {
  PlannerBackends b = joint();
  std::vector<int> asked;
  b.dispatcher = [&asked](int interval) {
    asked.push_back(interval);
    return dispatcher_registry().create("genetic_mtsp");
  };
  Planner planner(PlannerOptions{}, std::move(b));
  for (int k : {0, 1, 4}) planner.plan(floor_, robots(), k);
  EXPECT_EQ(asked, (std::vector<int>{0, 1, 4}));
}

TEST_F(FreeFloor, KnownSceneNavigationBlocksWhatTheRobotsFound) {
  const auto reference = std::make_shared<const PlanningMaps>(floor_);
  ScanMaps now;  // what the robots found so far: one bumper contact and one range hit
  now.mark_contact({2.0, 1.5});
  now.mark_obstacle({1.0, 2.2});
  const PlanningMaps pm = now.planning_maps();
  const KnownSceneNavigation nav(reference);
  EXPECT_EQ(&nav.floor(pm), &reference->floor);
  const TraversableGrid g = nav.free_cells(pm, 0.18);
  for (const Point2 p : {Point2{2.0, 1.5}, Point2{1.0, 2.2}}) {
    EXPECT_NE(reference->floor.traversable.value_at(p, 0), 0) << p.x << " " << p.y;
    EXPECT_EQ(g.value_at(p, 1), 0) << p.x << " " << p.y;
  }
  EXPECT_EQ(g.value_at({2.0 + 0.25, 1.5}, 1), 0);  // within radius + a cell of the contact
  EXPECT_NE(g.value_at({3.0, 1.0}, 0), 0);         // far from both: as in the reference
  const ScannedFloorNavigation scanned;
  EXPECT_EQ(&scanned.floor(pm), &pm.floor);
  EXPECT_THROW(KnownSceneNavigation(nullptr), InvalidArgument);
}

// The closest a plan's raw route comes to `p`.
double closest_approach(const RobotPlan& plan, Point2 p) {
  double d = 1e9;
  for (const Point2& q : plan.raw_route) d = std::min(d, distance(q, p));
  return d;
}

TEST_F(FreeFloor, PhysicalRobotsRouteAroundATeammateWhereItStands) {
  const std::vector<PlannerRobot> team{{0, {0.5, 1.5, 0.0}, 0.3}, {2, {2.0, 1.5, 0.0}, 0.3}};
  for (const bool avoid : {false, true}) {
    PlannerBackends b = two_stage();
    b.tasks = std::make_unique<FixedTasks>(std::vector<Pose2>{{3.5, 1.5, 0.0}});
    b.assigner = all_to_first();
    PlannerOptions o;
    o.avoid_teammates = avoid;
    Planner planner(o, std::move(b));
    const IntervalPlan p = planner.plan(floor_, team, 0);
    ASSERT_EQ(p.plans.size(), 1u) << avoid;
    ASSERT_EQ(p.plans[0].robot, 0);
    const double d = closest_approach(p.plans[0], {2.0, 1.5});
    if (avoid) {
      // Around robot 2's disc with the gap (cell centres of 0.1 m: a chord cuts 0.05 m in).
      EXPECT_GT(d, 2 * o.radius + o.teammate_gap - 0.05);
    } else {
      EXPECT_LT(d, 0.1);  // straight through where robot 2 stands
    }
  }
}

TEST_F(FreeFloor, TheCoordinationStageRetimesCrossingRobots) {
  // Robot 0 drives along y = 1.5, robot 2 across it along x = 2; they would meet near (2, 1.5).
  const std::vector<PlannerRobot> team{{0, {0.5, 1.5, 0.0}, 0.3}, {2, {2.0, 0.4, kPi / 2}, 0.3}};
  for (const bool coordinate : {false, true}) {
    PlannerBackends b = two_stage();
    b.tasks =
        std::make_unique<FixedTasks>(std::vector<Pose2>{{3.5, 1.5, 0.0}, {2.0, 2.7, kPi / 2}});
    b.assigner = by_index();
    if (coordinate) b.coordinator = coordinator_registry().create("priority_reservations");
    Planner planner(PlannerOptions{}, std::move(b));
    const IntervalPlan p = planner.plan(floor_, team, 0);
    ASSERT_EQ(p.plans.size(), 2u);
    expect_team_ids(p, team);
    if (!coordinate) {
      EXPECT_FALSE(p.coordination.has_value());
      continue;
    }
    ASSERT_TRUE(p.coordination.has_value());
    EXPECT_GE(p.coordination->conflicts_before, 1) << "precondition: the smoothed plans meet";
    EXPECT_EQ(p.coordination->conflicts, 0) << p.coordination->summary;
    EXPECT_GT(p.coordination->wait_s, 0.0);
    std::size_t waits = 0;
    for (const RobotPlan& plan : p.plans) {
      waits += plan.waits.size();
      EXPECT_EQ(plan.tasks.size(), 1u) << "waiting keeps every task";
    }
    EXPECT_GE(waits, 1u);
    // What the robots are handed keeps them apart by the reservations' margin.
    for (double t = 0.0; t < 20.0; t += 0.05) {
      const TrajectoryPoint a = p.plans[0].smoothing.trajectory.at(t);
      const TrajectoryPoint c = p.plans[1].smoothing.trajectory.at(t);
      EXPECT_GE(std::hypot(a.x - c.x, a.y - c.y), 2 * 0.18 + 0.1) << "t = " << t;
    }
  }
}

TEST_F(FreeFloor, ATaskViewWhereTheRobotStandsIsKeptUnderCoordination) {
  // Reached by turning on the spot: the robot never moves, and that is not waiting for anyone.
  const std::vector<PlannerRobot> team{{0, {1.0, 1.0, 0.0}, 0.3}};
  PlannerBackends b = two_stage();
  b.tasks = std::make_unique<FixedTasks>(std::vector<Pose2>{{1.0, 1.0, kPi / 2}});
  b.coordinator = coordinator_registry().create("priority_reservations");
  Planner planner(PlannerOptions{}, std::move(b));
  const IntervalPlan p = planner.plan(floor_, team, 0);
  ASSERT_EQ(p.plans.size(), 1u);
  EXPECT_EQ(p.plans[0].tasks.size(), 1u);
  EXPECT_EQ(p.robot_of_task[0], 0);
}

// loop.keep_margin, the transition rule between intervals.
TEST(KeepPreviousPlan, TheNewPlanMustBeBetterPerMetreByTheMargin) {
  const PlanWorth previous{4.0, 2.0};                               // 2 m^2 per m
  EXPECT_TRUE(keep_previous_plan(previous, {4.4, 2.0}, 0.25));      // 2.2 <= 2.5
  EXPECT_TRUE(keep_previous_plan(previous, {5.0, 2.0}, 0.25));      // 2.5: not better by more
  EXPECT_FALSE(keep_previous_plan(previous, {5.2, 2.0}, 0.25));     // 2.6
  EXPECT_FALSE(keep_previous_plan(previous, {4.4, 2.0}, 0.0));      // any gain replaces it
  EXPECT_FALSE(keep_previous_plan(previous, {0.0, 0.0}, -1.0));     // off
  EXPECT_FALSE(keep_previous_plan({0.0, 2.0}, {0.1, 9.0}, 100.0));  // nothing left worth it
  // A view next to the robot (turning on the spot) is worth its gain per half metre.
  EXPECT_DOUBLE_EQ((PlanWorth{1.0, 0.0}).per_metre(), 1.0 / kWorthLengthFloor);
}

// Robot 0 had been sent to view A (3, 1) and is still on its way; robot 2 stands next to view B.
// Replanned, robot 0 would get A again from where it stands: no better per metre, so it keeps
// the rest of its plan and A is left to it; B goes to robot 2. A plan that reaches A by a 7.9 m
// detour is replaced, and with keep_margin < 0 (the paper) nothing is kept.
TEST_F(FreeFloor, ARobotKeepsItsPlanUnlessTheNewOneIsBetterByTheMargin) {
  const Pose2 a{3.0, 1.0, 0.0}, b{1.0, 2.0, kPi};
  auto plan_with = [&](double margin, const std::vector<Point2>& previous_route) {
    PlannerBackends backends = two_stage();
    backends.tasks = std::make_unique<FixedTasks>(std::vector<Pose2>{a, b});
    PlannerOptions o;
    o.keep_margin = margin;
    Planner planner(o, std::move(backends));
    std::vector<PlannerRobot> team{{0, {0.5, 1.0, 0.0}, 0.3}, {2, {1.0, 2.5, 0.0}, 0.3}};
    double t = 0.0;
    for (std::size_t k = 0; k < previous_route.size(); ++k) {
      if (k > 0) t += distance(previous_route[k - 1], previous_route[k]) / 0.3;
      team[0].previous.points.push_back({t, previous_route[k].x, previous_route[k].y, 0.0,
                                         k + 1 == previous_route.size() ? 0 : -1});
    }
    return planner.plan(floor_, team, 3);
  };
  const auto plan_of = [](const IntervalPlan& p, int robot) {
    const auto it = std::find_if(p.plans.begin(), p.plans.end(),
                                 [&](const RobotPlan& rp) { return rp.robot == robot; });
    return it == p.plans.end() ? nullptr : &*it;
  };
  const std::vector<Point2> direct{{0.5, 1.0}, {3.0, 1.0}};
  const std::vector<Point2> detour{{0.5, 1.0}, {0.5, 2.8}, {3.9, 2.8}, {3.9, 1.0}, {3.0, 1.0}};

  const IntervalPlan kept = plan_with(0.25, direct);
  const RobotPlan* r0 = plan_of(kept, 0);
  ASSERT_NE(r0, nullptr);
  EXPECT_TRUE(r0->carried);
  ASSERT_EQ(r0->smoothing.trajectory.points.size(), 2u);
  EXPECT_NEAR(r0->smoothing.trajectory.points.back().x, 3.0, 1e-12);
  ASSERT_EQ(kept.robot_of_task.size(), 2u);
  EXPECT_EQ(kept.robot_of_task[0], -1);  // A: left to robot 0's kept plan
  EXPECT_EQ(kept.robot_of_task[1], 2);   // B
  EXPECT_TRUE(std::any_of(kept.notes.begin(), kept.notes.end(), [](const std::string& n) {
    return n.find("kept the rest of the previous plan: robot 0") != std::string::npos;
  }));

  for (const auto& [margin, route] : {std::pair{0.25, detour}, std::pair{-1.0, direct}}) {
    SCOPED_TRACE(margin);
    const IntervalPlan fresh = plan_with(margin, route);
    ASSERT_NE(plan_of(fresh, 0), nullptr);
    EXPECT_FALSE(plan_of(fresh, 0)->carried);
    EXPECT_EQ(fresh.robot_of_task[0], 0);
    EXPECT_EQ(fresh.robot_of_task[1], 2);
  }
}

// The same rule in the loop, on a scripted team: robot 0's view is 0.5 m away, robot 1's 2.5 m.
// When robot 0 is done, robot 1 offers the rest of its plan (1.8 m to its view); its new plan
// would be that view again from where it stands, no better per metre, so it is kept.
TEST_F(FreeFloor, InTheLoopTheRestOfAPlanSurvivesAReplanThatIsNotBetterByTheMargin) {
  for (const double margin : {0.2, -1.0}) {
    SCOPED_TRACE(margin);
    test::FakeTeam team({{0.5, 0.5, 0.0}, {0.5, 2.5, 0.0}});
    PlannerBackends backends = two_stage();
    backends.tasks =
        std::make_unique<FixedTasks>(std::vector<Pose2>{{1.0, 0.5, 0.0}, {3.0, 2.5, 0.0}});
    PlannerOptions po;
    po.keep_margin = margin;
    Planner planner(po, std::move(backends));
    ScanLoopOptions lo;
    lo.initial_scan = false;
    lo.horizon_s = 20.0;
    lo.max_intervals = 2;
    lo.keep_margin = margin;
    const EpisodeResult r = ScanLoop(lo, planner, team, maps_).run();
    ASSERT_EQ(r.intervals.size(), 2u);
    EXPECT_LT(r.intervals[0].t_end - r.intervals[0].t_start, 2.5);  // robot 1 needs 8.3 s
    const auto& routes = r.intervals[1].routes;
    const auto it = std::find_if(routes.begin(), routes.end(),
                                 [](const PlannedRoute& p) { return p.robot == 1; });
    ASSERT_NE(it, routes.end());
    EXPECT_EQ(it->carried, margin >= 0.0);
    ASSERT_EQ(it->views.size(), 1u);
    EXPECT_NEAR(it->views[0].x, 3.0, 1e-9);
    EXPECT_NEAR(it->length_m, 3.0 - r.intervals[1].robots[1].pose.x, 0.1);
  }
}

TEST(PlannerOptions, FromConfigGivesTheDefaults) {
  const PlannerOptions a = PlannerOptions::from_config(default_config(run_config_schema()));
  const PlannerOptions b;
  EXPECT_EQ(a.path_spacing, b.path_spacing);
  EXPECT_EQ(a.lambda, b.lambda);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_DOUBLE_EQ(a.max_yaw_rate, b.max_yaw_rate);
  EXPECT_EQ(a.threshold, b.threshold);
  EXPECT_EQ(a.snap_radius, b.snap_radius);
  EXPECT_EQ(a.dispatch_objective, b.dispatch_objective);
  EXPECT_EQ(a.avoid_teammates, b.avoid_teammates);
  EXPECT_EQ(a.look_ahead, b.look_ahead);
  EXPECT_EQ(a.teammate_gap, b.teammate_gap);
  EXPECT_DOUBLE_EQ(a.coordination_margin, b.coordination_margin);
  EXPECT_DOUBLE_EQ(a.coordination_horizon_s, b.coordination_horizon_s);
  EXPECT_EQ(a.keep_margin, b.keep_margin);
  EXPECT_EQ(b.validate(), "");
}

}  // namespace
}  // namespace omtscan
