// The behaviour the paper reports, on constructed scenes, plus the small building blocks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "solvers/assignment/hungarian.hpp"
#include "solvers/assignment/quotas.hpp"
#include "solvers/registries.hpp"
#include "tests/assignment/scenes.hpp"
#include "tests/support/assignment_checks.hpp"

namespace omtscan {
namespace {

using test::Scene;

AssignmentResult run(const std::string& backend, const AssignmentProblem& p,
                     const ParamSet& params = {}) {
  return assigner_registry().create(backend, params)->assign(p);
}

std::vector<std::size_t> counts(const AssignmentResult& r) {
  std::vector<std::size_t> n;
  for (const auto& s : r.assignment.tasks_of_robot) n.push_back(s.size());
  return n;
}

// Three tight groups of four tasks around three robots, and three lone tasks far apart.
Scene groups_and_strays() {
  Scene s(test::open_room(10.0, 10.0));
  s.robot(4.8, 5.0).robot(5.0, 5.2).robot(5.2, 5.0);
  const Point2 groups[] = {{3.0, 5.0}, {7.0, 5.0}, {5.0, 7.0}};
  for (const Point2& g : groups) {
    s.task(g.x - 0.2, g.y).task(g.x + 0.2, g.y).task(g.x, g.y - 0.2).task(g.x, g.y + 0.2);
  }
  s.task(0.5, 0.5).task(9.5, 0.7).task(0.8, 9.4);  // strays, indices 12..14
  return s;
}

TEST(LloydBehaviour, RefinementLeavesStraysOutAndKeepsClustersCompact) {
  Scene s = groups_and_strays();
  const AssignmentResult r = run("lloyd_capacity", s.problem);
  test::ExpectValidAssignment(s.problem, r);
  EXPECT_EQ(r.summary.status, SolveStatus::kSuccess) << r.summary.brief();
  EXPECT_EQ(r.assignment.unassigned, (std::vector<int>{12, 13, 14}));
  const AssignmentGeodesics geo(s.problem);
  for (std::size_t robot = 0; robot < 3; ++robot) {
    const auto& set = r.assignment.tasks_of_robot[robot];
    EXPECT_EQ(set.size(), 4u) << "robot " << robot << " takes one group";
    ASSERT_TRUE(r.objective.centroids[robot].has_value());
    for (int t : set) {
      EXPECT_LE(geo.task_to_cell(static_cast<std::size_t>(t), *r.objective.centroids[robot]),
                1.0 + 1e-9);
    }
  }
  // NoRefine puts the strays into robot clusters: less compact.
  const AssignmentResult plain = run("lloyd_capacity", s.problem, {{"refine", false}});
  test::ExpectValidAssignment(s.problem, plain);
  EXPECT_TRUE(plain.assignment.unassigned.empty());
  EXPECT_GT(plain.objective.compactness, r.objective.compactness);
}

TEST(LloydBehaviour, EveryRobotClusterWithinDeltaOfItsCentre) {
  for (double delta : {0.8, 1.0, 2.0}) {
    for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
      Scene s = test::random_room(seed, 4, 24);
      const AssignmentResult r = run("lloyd_capacity", s.problem, {{"delta", delta}});
      test::ExpectValidAssignment(s.problem, r);
      ASSERT_EQ(r.summary.status, SolveStatus::kSuccess) << r.summary.brief();
      const AssignmentGeodesics geo(s.problem);
      std::size_t assigned = 0;
      for (std::size_t robot = 0; robot < 4; ++robot) {
        for (int t : r.assignment.tasks_of_robot[robot]) {
          ++assigned;
          EXPECT_LE(geo.task_to_cell(static_cast<std::size_t>(t), *r.objective.centroids[robot]),
                    delta + 1e-9)
              << "seed " << seed << " delta " << delta;
        }
      }
      EXPECT_GT(assigned, 0u);
    }
  }
}

TEST(LloydBehaviour, ReportsIterationsAndObjectivePerIteration) {
  Scene s = test::random_room(9, 4, 24);
  const AssignmentResult r = run("lloyd_capacity", s.problem);
  ASSERT_TRUE(r.summary.usable());
  EXPECT_GE(r.summary.iterations, 2);
  EXPECT_EQ(r.objective_history.size(), static_cast<std::size_t>(r.summary.iterations));
  for (double v : r.objective_history) EXPECT_TRUE(std::isfinite(v));
  // The robot matching only ever lowers approach + balance of the last iterate.
  EXPECT_LE(r.objective.total(), r.objective_history.back() + 1e-9);
  // A cap of one iteration is reported as such.
  const AssignmentResult capped =
      run("lloyd_capacity", s.problem, {{"max_iterations", std::int64_t{1}}});
  EXPECT_EQ(capped.summary.status, SolveStatus::kApproximate);
  EXPECT_EQ(capped.summary.iterations, 1);
  test::ExpectValidPartition(s.problem, capped);
}

TEST(AssignmentBehaviour, EqualSpeedsBalanceCounts) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Scene s = test::random_room(seed, 4, 24);  // C_r = 6
    const std::vector<std::size_t> six(4, 6);
    EXPECT_EQ(counts(run("lloyd_capacity", s.problem, {{"refine", false}})), six)
        << "seed " << seed;
    EXPECT_EQ(counts(run("lloyd_capacity", s.problem, {{"delta", 100.0}})), six) << "seed " << seed;
    EXPECT_EQ(counts(run("lloyd_capacity", s.problem, {{"strategy", std::string("time")}})), six);
    EXPECT_EQ(counts(run("min_cost_flow", s.problem)), six);
    EXPECT_EQ(counts(run("power_diagram", s.problem)), six);
    for (std::size_t n : counts(run("lloyd_capacity", s.problem))) EXPECT_LE(n, 6u);
  }
}

TEST(AssignmentBehaviour, TwiceAsFastGetsAboutTwiceTheWork) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Scene s = test::random_room(seed, 2, 18);
    s.problem.robots[0].speed = 0.6;
    s.problem.robots[1].speed = 0.3;
    const std::vector<double> c = s.problem.resolved_capacities();
    EXPECT_DOUBLE_EQ(c[0], 2.0 * c[1]);
    for (const auto& [backend, params] : std::vector<std::pair<std::string, ParamSet>>{
             {"lloyd_capacity", {{"delta", 100.0}}},
             {"lloyd_capacity", {{"strategy", std::string("time")}}},
             {"min_cost_flow", {}},
             {"power_diagram", {}}}) {
      const AssignmentResult r = run(backend, s.problem, params);
      test::ExpectValidAssignment(s.problem, r);
      const auto n = counts(r);
      EXPECT_GE(n[1], 4u) << r.summary.brief();
      EXPECT_LE(std::abs(static_cast<int>(n[0]) - 2 * static_cast<int>(n[1])), 2)
          << r.summary.brief() << ": " << n[0] << " vs " << n[1];
    }
  }
}

TEST(LloydBehaviour, TimeStrategyGivesEveryRobotWork) {
  int energy_left_out = 0;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    Scene s = test::random_room(seed, 5, 20);
    const AssignmentResult time =
        run("lloyd_capacity", s.problem, {{"strategy", std::string("time")}});
    test::ExpectValidAssignment(s.problem, time);
    EXPECT_TRUE(time.assignment.unassigned.empty()) << "time assigns every reachable task";
    for (std::size_t n : counts(time)) EXPECT_GE(n, 1u) << "seed " << seed;
    const AssignmentResult energy = run("lloyd_capacity", s.problem);
    energy_left_out += static_cast<int>(energy.assignment.unassigned.size());
  }
  EXPECT_GT(energy_left_out, 0) << "energy leaves far tasks for a later interval";
}

TEST(PowerDiagramBehaviour, ExactWeightsMakeCellsHoldTheirQuotas) {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    Scene s = test::random_room(seed, 4, 30);
    s.problem.robots[0].speed = 0.6;  // quotas 2:1:1:1 -> 12, 6, 6, 6
    const AssignmentResult r = run("power_diagram", s.problem);
    test::ExpectValidAssignment(s.problem, r);
    EXPECT_EQ(r.summary.status, SolveStatus::kSuccess) << r.summary.brief();
    EXPECT_EQ(counts(r), (std::vector<std::size_t>{12, 6, 6, 6}));
    EXPECT_NE(r.summary.message.find(", 0 needed the auction polish"), std::string::npos)
        << r.summary.message;
    EXPECT_FALSE(r.respects_capacities)
        << "quotas 12 > ceil(C_0) = 8 are not within the capacities";
  }
}

TEST(MinCostFlowBehaviour, CentroidIterationsNeverWorsenTheRobotCostSolution) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Scene s = test::random_room(seed, 3, 18);
    const AssignmentResult robot =
        run("min_cost_flow", s.problem, {{"cost", std::string("robot")}});
    const AssignmentResult centroid = run("min_cost_flow", s.problem);
    EXPECT_LE(centroid.objective.total(), robot.objective.total() + 1e-9);
    EXPECT_EQ(centroid.objective_history.front(), robot.objective.total());
  }
}

TEST(GreedyBehaviour, HandComputedPicks) {
  // 1 m cells. Robot A at x = 0.5, B at 9.5; tasks at 2.5 (importance 1), 5.5 (10), 8.5 (1).
  // Ratios A: 1/2, 10/5, 1/8; B: 1/7, 10/4, 1/1. B-t1 wins, then A takes t0.
  Scene s(TraversableGrid(GridGeometry{{0, 0}, 1.0, 10, 3}, 1));
  s.robot(0.5, 0.5).robot(9.5, 0.5);
  s.task(2.5, 0.5, 1.0).task(5.5, 0.5, 10.0).task(8.5, 0.5, 1.0);
  const AssignmentResult one = run("greedy", s.problem);
  EXPECT_EQ(one.assignment.labels(3), (std::vector<int>{0, 1, -1}));
  // Second step from the previous targets: A at t0 sees t2 at 6 m, B at t1 sees it at 3 m.
  const AssignmentResult two = run("greedy", s.problem, {{"targets", std::int64_t{2}}});
  EXPECT_EQ(two.assignment.labels(3), (std::vector<int>{0, 1, 1}));
}

TEST(VoronoiSegmentsBehaviour, EachTaskGoesToItsGeodesicallyNearestRobot) {
  for (std::uint64_t seed : {1u, 2u}) {
    Scene s = test::random_room(seed, 3, 30);
    s.problem.robots[2].pose = {5.0, 1.0, 0.0};  // behind the wall
    const AssignmentResult r = run("voronoi_segments", s.problem);
    test::ExpectValidAssignment(s.problem, r);
    const auto labels = r.assignment.labels(s.problem.tasks.size());
    for (std::size_t t = 0; t < labels.size(); ++t) {
      ASSERT_GE(labels[t], 0);
      const Point2 p = s.problem.tasks[t].view.position();
      const double mine = s.oracle->distance(
          s.problem.robots[static_cast<std::size_t>(labels[t])].pose.position(), p);
      for (const auto& robot : s.problem.robots)
        EXPECT_LE(mine, s.oracle->distance(robot.pose.position(), p) + 1e-9);
    }
  }
}

TEST(Hungarian, MatchesBruteForcePermutations) {
  Rng rng(5);
  for (int k = 0; k < 100; ++k) {
    const int rows = static_cast<int>(rng.integer(1, 5));
    const int cols = rows + static_cast<int>(rng.integer(0, 2));
    std::vector<double> cost(static_cast<std::size_t>(rows * cols));
    for (double& c : cost) c = std::round(rng.uniform(0.0, 20.0));  // integer costs: ties happen
    const std::vector<int> got = hungarian(cost, rows, cols);
    double got_sum = 0.0;
    std::vector<int> used(static_cast<std::size_t>(cols), 0);
    for (int r = 0; r < rows; ++r) {
      ASSERT_GE(got[static_cast<std::size_t>(r)], 0);
      EXPECT_EQ(used[static_cast<std::size_t>(got[static_cast<std::size_t>(r)])]++, 0);
      got_sum += cost[static_cast<std::size_t>(r * cols + got[static_cast<std::size_t>(r)])];
    }
    std::vector<int> perm(static_cast<std::size_t>(cols));
    std::iota(perm.begin(), perm.end(), 0);
    double best = INFINITY;
    do {
      double sum = 0.0;
      for (int r = 0; r < rows; ++r)
        sum += cost[static_cast<std::size_t>(r * cols + perm[static_cast<std::size_t>(r)])];
      best = std::min(best, sum);
    } while (std::next_permutation(perm.begin(), perm.end()));
    EXPECT_DOUBLE_EQ(got_sum, best) << "case " << k;
  }
  EXPECT_THROW(hungarian({1.0, 2.0}, 2, 1), InvalidArgument);
}

TEST(ProportionalQuotas, SumAndProportion) {
  EXPECT_EQ(proportional_quotas({1.0, 1.0, 1.0}, 7), (std::vector<int>{3, 2, 2}));
  EXPECT_EQ(proportional_quotas({2.0, 1.0}, 18), (std::vector<int>{12, 6}));
  EXPECT_EQ(proportional_quotas({100.0, 1.0}, 5), (std::vector<int>{4, 1}));  // at least one each
  EXPECT_EQ(proportional_quotas({100.0, 1.0}, 1), (std::vector<int>{1, 0}));
  EXPECT_EQ(proportional_quotas({0.0, 0.0}, 4), (std::vector<int>{2, 2}));
  EXPECT_EQ(proportional_quotas({}, 4), (std::vector<int>{}));
  // Huge finite weights must not overflow their sum (inf / inf made the shares NaN).
  EXPECT_EQ(proportional_quotas({1.7e308, 1.7e308, 0.85e308}, 10), (std::vector<int>{4, 4, 2}));
  Rng rng(2);
  for (int k = 0; k < 50; ++k) {
    std::vector<double> w(static_cast<std::size_t>(rng.integer(1, 6)));
    for (double& x : w) x = rng.uniform(0.1, 3.0);
    const int total = static_cast<int>(rng.integer(0, 40));
    const auto q = proportional_quotas(w, total);
    EXPECT_EQ(std::accumulate(q.begin(), q.end(), 0), total);
    const double sum = std::accumulate(w.begin(), w.end(), 0.0);
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (total >= static_cast<int>(w.size())) {
        EXPECT_GE(q[i], 1);
      }
      EXPECT_LE(std::abs(q[i] - total * w[i] / sum), static_cast<double>(w.size()))
          << "far from its share";
    }
  }
}

}  // namespace
}  // namespace omtscan
