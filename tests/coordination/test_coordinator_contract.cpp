// One contract suite over every registered coordinator on the four situations a team meets
// (two robots crossing, head-on in a 0.8 m corridor, one parked in a doorway, a path over a
// teammate's start), the reservation guarantees of priority_reservations on each and on seeded
// random rooms, and its determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "solvers/coordination/coordinator.hpp"
#include "solvers/coordination/priority_reservations.hpp"
#include "solvers/registries.hpp"

namespace omtscan {
namespace {

constexpr double kRadius = 0.18;
constexpr double kSpeed = 0.3;

/// A straight-segment trajectory through `way` at kSpeed, a point every 0.1 s; task k at
/// way[k + 1]; it stands (turning) for `dwell` s at its start first.
TimedTrajectory polyline(const std::vector<Point2>& way, double dwell = 0.0) {
  TimedTrajectory t;
  const double yaw = std::atan2(way[1].y - way[0].y, way[1].x - way[0].x);
  t.points.push_back({0.0, way[0].x, way[0].y, yaw, -1});
  double now = 0.0;
  if (dwell > 0.0) {
    for (double s = 0.1; s < dwell + 1e-9; s += 0.1)
      t.points.push_back({s, way[0].x, way[0].y, yaw + s, -1});
    now = t.points.back().t;
  }
  for (std::size_t w = 1; w < way.size(); ++w) {
    const double len = distance(way[w - 1], way[w]);
    const int n = std::max(1, static_cast<int>(std::ceil(len / (kSpeed * 0.1))));
    for (int s = 1; s <= n; ++s) {
      const Point2 p = way[w - 1] + (way[w] - way[w - 1]) * (static_cast<double>(s) / n);
      t.points.push_back({now + len / kSpeed * s / n, p.x, p.y, t.points.back().yaw,
                          s == n ? static_cast<int>(w) - 1 : -1});
    }
    now += len / kSpeed;
  }
  return t;
}

/// The cells whose centres satisfy `fits` (where the disc fits), 0.05 m cells over [lo, hi].
TraversableGrid grid_where(Point2 lo, Point2 hi, const std::function<bool(Point2)>& fits) {
  GridGeometry g;
  g.origin = lo;
  g.resolution = 0.05;
  g.width = static_cast<int>(std::ceil((hi.x - lo.x) / g.resolution));
  g.height = static_cast<int>(std::ceil((hi.y - lo.y) / g.resolution));
  TraversableGrid grid(g, 0);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x)
      if (fits(g.cell_center({x, y}))) grid[Cell{x, y}] = 1;
  return grid;
}

struct Situation {
  std::string name;
  TraversableGrid free;
  CoordinationProblem problem;  // problem.free points at `free` once placed (see situations())
};

CoordinationRobot moving(int id, std::vector<Point2> way, double dwell = 0.0) {
  return {id, way.front(), kRadius, kSpeed, polyline(way, dwell)};
}
CoordinationRobot still(int id, Point2 at) {
  return {id, at, kRadius, kSpeed, {}};
}

bool inside(Point2 p, Point2 lo, Point2 hi, double inset) {
  return p.x >= lo.x + inset && p.x <= hi.x - inset && p.y >= lo.y + inset && p.y <= hi.y - inset;
}

std::vector<Situation>& situations() {
  static std::vector<Situation> all = [] {
    std::vector<Situation> v;
    const auto open = [](Point2 p) { return inside(p, {-3, -3}, {3, 3}, kRadius); };
    {
      Situation s{"two_crossing", grid_where({-3, -3}, {3, 3}, open), {}};
      s.problem.robots = {moving(0, {{-2, 0}, {2, 0}}), moving(1, {{0, -2}, {0, 2}})};
      v.push_back(std::move(s));
    }
    {
      // Two rooms joined by a corridor 0.8 m wide and 4 m long; the robots meet inside it.
      const auto fits = [](Point2 p) {
        return inside(p, {-4, -1.5}, {-2, 1.5}, kRadius) ||
               inside(p, {2, -1.5}, {4, 1.5}, kRadius) ||
               (std::abs(p.x) <= 2.0 + kRadius && std::abs(p.y) <= 0.4 - kRadius);
      };
      Situation s{"head_on_corridor", grid_where({-4, -1.5}, {4, 1.5}, fits), {}};
      s.problem.robots = {moving(0, {{-1, 0}, {2.5, 0}, {3, -0.8}}),
                          moving(1, {{1, 0}, {-2.5, 0}, {-3, 0.8}})};
      v.push_back(std::move(s));
    }
    {
      // A wall at x = 0 with a 0.8 m doorway; robot 1 stands in it, robot 0's path leads through.
      const auto fits = [](Point2 p) {
        return inside(p, {-3, -2}, {3, 2}, kRadius) &&
               (std::abs(p.x) >= 0.05 + kRadius || std::abs(p.y) <= 0.4 - kRadius);
      };
      Situation s{"parked_in_doorway", grid_where({-3, -2}, {3, 2}, fits), {}};
      s.problem.robots = {moving(0, {{-2, 0}, {2, 0}}), still(1, {0, 0})};
      v.push_back(std::move(s));
    }
    {
      // Robot 1 turns on the spot for 8 s, then leaves; robot 0's path runs over that spot.
      Situation s{"passes_teammate_start", grid_where({-3, -3}, {3, 3}, open), {}};
      s.problem.robots = {moving(0, {{-2, 0}, {2, 0}}), moving(1, {{0, 0}, {0, 2}}, 8.0)};
      v.push_back(std::move(s));
    }
    for (Situation& s : v) {
      s.problem.horizon_s = 30.0;
      s.problem.time_step = 0.1;
      s.problem.safety_margin = 0.15;
    }
    return v;
  }();
  for (Situation& s : all) s.problem.free = &s.free;
  return all;
}

/// No two discs overlap at any instant (sampled 5x finer than the problem's time step).
void ExpectNoContact(const CoordinationProblem& p, const std::vector<TimedTrajectory>& t) {
  const double dt = p.time_step / 5.0;
  const int steps = static_cast<int>(std::ceil(p.horizon_s / dt));
  double closest = 1e9;
  for (int k = 0; k <= steps; ++k) {
    for (std::size_t i = 0; i < p.robots.size(); ++i)
      for (std::size_t j = i + 1; j < p.robots.size(); ++j) {
        const double d = distance(position_at(p.robots[i], t[i], k * dt),
                                  position_at(p.robots[j], t[j], k * dt));
        const double touch = p.robots[i].radius + p.robots[j].radius;
        closest = std::min(closest, d - touch);
        ASSERT_GE(d, touch - 1e-9) << "robots " << p.robots[i].id << " and " << p.robots[j].id
                                   << " touch at t = " << k * dt;
      }
  }
  EXPECT_GT(closest, 0.0);
}

/// The invariants of every coordinator's result.
void ExpectValidCoordination(const CoordinationProblem& p, const CoordinationResult& r) {
  ASSERT_TRUE(r.summary.usable()) << r.summary.brief();
  EXPECT_EQ(check_coordination(p, r), "");
  ASSERT_EQ(r.trajectories.size(), p.robots.size());
  EXPECT_EQ(r.order.size(), p.robots.size());
  EXPECT_EQ(r.conflicts,
            static_cast<int>(footprint_conflicts(p, r.trajectories, p.time_step).size()));
}

class CoordinatorContract : public ::testing::TestWithParam<std::tuple<std::string, std::size_t>> {
};

TEST_P(CoordinatorContract, GivesAValidResultAndCountsTheConflicts) {
  const auto& [backend, which] = GetParam();
  const Situation& s = situations()[which];
  const auto coordinator = coordinator_registry().create_with_fallbacks(backend);
  const CoordinationResult r = coordinator->coordinate(s.problem);
  ExpectValidCoordination(s.problem, r);
  EXPECT_GT(r.conflicts_before, 0) << "situation precondition: the plans as given conflict";
  if (backend == "none") {
    EXPECT_EQ(r.conflicts, r.conflicts_before);
    for (std::size_t i = 0; i < s.problem.robots.size(); ++i)
      EXPECT_EQ(r.trajectories[i].points.size(), s.problem.robots[i].trajectory.points.size());
  } else {
    EXPECT_EQ(r.conflicts, 0) << r.summary.brief();
    ExpectNoContact(s.problem, r.trajectories);
  }
}

TEST_P(CoordinatorContract, RejectsAnInvalidProblem) {
  const auto& [backend, which] = GetParam();
  CoordinationProblem p = situations()[which].problem;
  p.time_step = 0.0;
  const CoordinationResult r = coordinator_registry().create(backend)->coordinate(p);
  EXPECT_EQ(r.summary.status, SolveStatus::kInvalidInput);
  EXPECT_NE(r.summary.message.find("time_step"), std::string::npos) << r.summary.message;
}

INSTANTIATE_TEST_SUITE_P(EveryBackend, CoordinatorContract,
                         ::testing::Combine(::testing::ValuesIn(coordinator_registry().names()),
                                            ::testing::Range<std::size_t>(0, 4)),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_" +
                                  situations()[std::get<1>(info.param)].name;
                         });

CoordinationResult reserve(const Situation& s, PriorityReservationsOptions o = {}) {
  const CoordinationResult r = PriorityReservations(o).coordinate(s.problem);
  EXPECT_TRUE(r.summary.usable()) << r.summary.brief();
  return r;
}

/// The task views of a trajectory, in order.
std::vector<int> tasks_of(const TimedTrajectory& t) {
  std::vector<int> out;
  for (const auto& p : t.points)
    if (p.is_task()) out.push_back(p.task);
  return out;
}

TEST(PriorityReservations, CrossingRobotsWaitAndKeepTheirPathsAndTasks) {
  const Situation& s = situations()[0];
  const CoordinationResult r = reserve(s);
  EXPECT_EQ(r.replans, 0);
  ASSERT_GE(r.waits.size(), 1u);
  EXPECT_GT(r.wait_s, 0.0);
  for (std::size_t i = 0; i < 2; ++i) {
    const TimedTrajectory& in = s.problem.robots[i].trajectory;
    EXPECT_EQ(tasks_of(r.trajectories[i]), tasks_of(in));
    EXPECT_GE(r.trajectories[i].duration(), in.duration() - 1e-9);
    // Only retimed: every point lies on the robot's own straight path.
    for (const auto& p : r.trajectories[i].points)
      EXPECT_LT(distance_to_segment({p.x, p.y}, {in.points.front().x, in.points.front().y},
                                    {in.points.back().x, in.points.back().y}),
                1e-9);
  }
  // The one that waits does so before the crossing, not on it.
  for (const CoordinationWait& w : r.waits) EXPECT_GT(w.where.norm(), 2 * kRadius);
}

TEST(PriorityReservations, HeadOnInACorridorOneBacksOutInSpaceTime) {
  const Situation& s = situations()[1];
  const CoordinationResult r = reserve(s);
  EXPECT_EQ(r.conflicts, 0);
  EXPECT_EQ(r.replans, 1);
  // The detoured robot gives up its task views this interval; the other keeps all of its own.
  int kept = 0;
  for (std::size_t i = 0; i < 2; ++i)
    if (tasks_of(r.trajectories[i]) == tasks_of(s.problem.robots[i].trajectory)) ++kept;
  EXPECT_EQ(kept, 1);
  // Without space-time replanning the conflict is left (and reported).
  PriorityReservationsOptions waits_only;
  waits_only.replan = false;
  const CoordinationResult w = PriorityReservations(waits_only).coordinate(s.problem);
  EXPECT_EQ(w.summary.status, SolveStatus::kApproximate);
  EXPECT_GT(w.conflicts, 0);
}

TEST(PriorityReservations, AParkedRobotIsAnObstacleNotAGap) {
  const Situation& s = situations()[2];
  const CoordinationResult r = reserve(s);
  EXPECT_EQ(r.conflicts, 0);
  EXPECT_TRUE(r.trajectories[1].points.empty()) << "the parked robot stays where it is";
  EXPECT_EQ(r.order.front(), 1) << "still robots reserve first";
  // Robot 0 waits in front of the doorway for the rest of the horizon.
  ASSERT_FALSE(r.waits.empty());
  EXPECT_LT(r.waits.back().where.x, 0.0);
  EXPECT_GE(
      distance(position_at(s.problem.robots[0], r.trajectories[0], s.problem.horizon_s), {0, 0}),
      s.problem.keep_apart(0, 1) - 1e-9);
}

TEST(PriorityReservations, AMovableRobotInTheDoorwayMakesWay) {
  Situation s = situations()[2];
  s.problem.free = &s.free;
  s.problem.robots[1].movable = true;  // an active robot without work, not a stalled one
  const CoordinationResult r = reserve(s);
  EXPECT_EQ(r.conflicts, 0) << r.summary.brief();
  EXPECT_EQ(r.replans, 1);
  EXPECT_EQ(r.order.front(), 1) << "robots without work reserve before the moving ones";
  ASSERT_FALSE(r.trajectories[1].points.empty()) << "it leaves the doorway";
  // The robot with work gets through and keeps its task.
  EXPECT_EQ(tasks_of(r.trajectories[0]), tasks_of(s.problem.robots[0].trajectory));
  EXPECT_NEAR(position_at(s.problem.robots[0], r.trajectories[0], s.problem.horizon_s).x, 2.0,
              1e-9);
  ExpectNoContact(s.problem, r.trajectories);
  // `none` leaves it where it is.
  const CoordinationResult n = coordinator_registry().create("none")->coordinate(s.problem);
  EXPECT_TRUE(n.trajectories[1].points.empty());
  EXPECT_GT(n.conflicts, 0);
}

TEST(PriorityReservations, ARobotMakingWayOutOfACrowdNeverPushesIntoIt) {
  // A start cluster: robot 1 without work stands on robot 0's path, robot 2 (also without work)
  // 0.41 m from it (closer than the 0.51 m reservations keep), at every bearing in 15 degree
  // steps. Robot 1 leaves the crowd without coming closer to robot 2 (the first version stepped
  // towards it beside its start, and the safety layer then held robot 1 there for the whole scan,
  // every robot behind it too).
  const auto open = [](Point2 p) { return inside(p, {-3, -3}, {3, 3}, kRadius); };
  for (int deg = 0; deg < 360; deg += 15) {
    const double a = deg * std::numbers::pi / 180.0;
    Situation s{"crowd", grid_where({-3, -3}, {3, 3}, open), {}};
    s.problem.robots = {moving(0, {{-2, 0}, {2, 0}}), still(1, {0.0, 0.0}),
                        still(2, {0.41 * std::cos(a), 0.41 * std::sin(a)})};
    s.problem.robots[1].movable = s.problem.robots[2].movable = true;
    s.problem.horizon_s = 30.0;
    s.problem.time_step = 0.1;
    s.problem.safety_margin = 0.15;
    s.problem.free = &s.free;
    const CoordinationResult r = reserve(s);
    EXPECT_EQ(r.conflicts, 0) << deg << " deg: " << r.summary.brief();
    for (double t = 0.0; t <= s.problem.horizon_s; t += 0.02) {
      const double d = distance(position_at(s.problem.robots[1], r.trajectories[1], t),
                                position_at(s.problem.robots[2], r.trajectories[2], t));
      ASSERT_GE(d, 0.41 - 1e-6) << deg << " deg, t = " << t;
    }
  }
}

TEST(PriorityReservations, APathOverATeammatesStartWaitsUntilItHasLeft) {
  const Situation& s = situations()[3];
  const CoordinationResult r = reserve(s);
  EXPECT_EQ(r.conflicts, 0);
  EXPECT_EQ(r.replans, 0);
  EXPECT_GE(r.waits.size(), 1u);
}

TEST(PriorityReservations, ResolvesRandomRoomsAndRepeatsExactly) {
  const auto open = [](Point2 p) { return inside(p, {-4, -4}, {4, 4}, kRadius); };
  const TraversableGrid free = grid_where({-4, -4}, {4, 4}, open);
  int conflicts_before = 0, waits = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Rng rng(seed);
    CoordinationProblem p;
    p.free = &free;
    p.horizon_s = 20.0;
    std::vector<Point2> starts;
    while (starts.size() < 8) {
      const Point2 q{rng.uniform(-3.5, 3.5), rng.uniform(-3.5, 3.5)};
      bool apart = true;
      for (Point2 o : starts) apart = apart && distance(o, q) > 0.8;
      if (apart) starts.push_back(q);
    }
    for (std::size_t i = 0; i < starts.size(); ++i) {
      if (i % 4 == 3) {
        p.robots.push_back(still(static_cast<int>(i), starts[i]));
        continue;
      }
      std::vector<Point2> way{starts[i]};
      for (int w = 0; w < 2; ++w) way.push_back({rng.uniform(-3.5, 3.5), rng.uniform(-3.5, 3.5)});
      p.robots.push_back(moving(static_cast<int>(i), way));
    }
    const CoordinationResult r = PriorityReservations().coordinate(p);
    ExpectValidCoordination(p, r);
    EXPECT_EQ(r.conflicts, 0) << r.summary.brief();
    ExpectNoContact(p, r.trajectories);
    conflicts_before += r.conflicts_before;
    waits += static_cast<int>(r.waits.size());
    const CoordinationResult again = PriorityReservations().coordinate(p);
    ASSERT_EQ(again.trajectories.size(), r.trajectories.size());
    for (std::size_t i = 0; i < r.trajectories.size(); ++i) {
      ASSERT_EQ(again.trajectories[i].points.size(), r.trajectories[i].points.size());
      for (std::size_t k = 0; k < r.trajectories[i].points.size(); ++k)
        EXPECT_EQ(again.trajectories[i].points[k].t, r.trajectories[i].points[k].t);
    }
    EXPECT_EQ(again.order, r.order);
  }
  EXPECT_GT(conflicts_before, 10) << "the rooms must be crowded enough to test anything";
  EXPECT_GT(waits, 10);
}

TEST(PriorityReservations, RejectsBadOptionsByName) {
  PriorityReservationsOptions o;
  o.restarts = -1;
  EXPECT_NE(o.validate().find("restarts"), std::string::npos);
  EXPECT_THROW(PriorityReservations{o}, InvalidArgument);
}

}  // namespace
}  // namespace omtscan
