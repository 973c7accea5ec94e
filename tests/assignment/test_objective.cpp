#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "formulations/assignment/objective.hpp"
#include "tests/assignment/scenes.hpp"

namespace omtscan {
namespace {

using test::Scene;
using ::testing::HasSubstr;

TEST(AssignmentProblem, CapacitiesFollowThePaper) {
  std::vector<AssignmentRobot> robots{{{}, 0.6}, {{}, 0.3}, {{}, 0.15}};
  const std::vector<double> c = speed_capacities(robots, 12);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_DOUBLE_EQ(c[0], 4.0);  // (12 / 3) * (0.6 / 0.6)
  EXPECT_DOUBLE_EQ(c[1], 2.0);
  EXPECT_DOUBLE_EQ(c[2], 1.0);
  EXPECT_EQ(capacity_limit(6.0), 6);
  EXPECT_EQ(capacity_limit(6.5), 7);
  EXPECT_EQ(capacity_limit(60.0 / 10.0), 6);
  EXPECT_EQ(capacity_limit(0.0), 0);
  EXPECT_EQ(capacity_limit(2.5e71), std::numeric_limits<int>::max());  // no limit, not UB
  EXPECT_EQ(capacity_limit(2147483646.5), std::numeric_limits<int>::max());
  EXPECT_EQ(capacity_limit(2147483645.5), 2147483646);
}

TEST(AssignmentProblem, ExplicitCapacitiesWin) {
  Scene s = test::random_room(1, 2, 4);
  s.problem.capacities = {1.0, 3.0};
  EXPECT_EQ(s.problem.resolved_capacities(), (std::vector<double>{1.0, 3.0}));
}

TEST(AssignmentProblem, ValidateNamesTheBrokenField) {
  // validate() returns the message; require_valid() throws InvalidArgument with the same one.
  auto message = [](const AssignmentProblem& p) {
    const std::string e = p.validate();
    try {
      p.require_valid();
      EXPECT_EQ(e, "") << "require_valid() did not throw";
    } catch (const InvalidArgument& thrown) {
      EXPECT_EQ(std::string(thrown.what()), e);
    }
    return e;
  };
  Scene s = test::random_room(1, 2, 3);
  EXPECT_EQ(message(s.problem), "");
  AssignmentProblem p = s.problem;
  p.geodesic = nullptr;
  EXPECT_THAT(message(p), HasSubstr("geodesic"));
  p = s.problem;
  p.robots.clear();
  EXPECT_THAT(message(p), HasSubstr("robots"));
  p = s.problem;
  p.robots[1].pose.x = NAN;
  EXPECT_THAT(message(p), HasSubstr("robots[1].pose"));
  p = s.problem;
  p.tasks[2].importance = -1.0;
  EXPECT_THAT(message(p), HasSubstr("tasks[2].importance"));
  p = s.problem;
  p.capacities = {1.0};
  EXPECT_THAT(message(p), HasSubstr("capacities"));
}

TEST(Assignment, PartitionCheck) {
  Assignment a = Assignment::from_labels({0, -1, 1, 0}, 2);
  EXPECT_EQ(a.tasks_of_robot[0], (std::vector<int>{0, 3}));
  EXPECT_EQ(a.unassigned, (std::vector<int>{1}));
  EXPECT_EQ(check_partition(a, 2, 4), "");
  EXPECT_EQ(a.labels(4), (std::vector<int>{0, -1, 1, 0}));
  Assignment twice = a;
  twice.tasks_of_robot[1].push_back(0);
  EXPECT_THAT(check_partition(twice, 2, 4), HasSubstr("twice"));
  Assignment missing = a;
  missing.unassigned.clear();
  EXPECT_THAT(check_partition(missing, 2, 4), HasSubstr("task 1"));
  EXPECT_THAT(check_partition(a, 3, 4), HasSubstr("robot sets"));
  EXPECT_THROW(Assignment::from_labels({2}, 2), InvalidArgument);
}

// Hand-computed: 1 m cells so that distances are easy octile counts.
TEST(Objective, HandComputedOnAnOpenGrid) {
  Scene s(TraversableGrid(GridGeometry{{0, 0}, 1.0, 10, 10}, 1));
  s.robot(0.5, 0.5).robot(9.5, 9.5);
  s.task(2.5, 0.5).task(4.5, 0.5).task(9.5, 7.5);
  // Robot 0: tasks 0, 1 (mean (3.5, 0.5), cell (3, 0)); robot 1: task 2 (cell (9, 7)).
  const Assignment a = Assignment::from_labels({0, 0, 1}, 2);
  const ObjectiveTerms o = evaluate_objective(s.problem, a);
  EXPECT_EQ(o.centroids[0], (std::optional<Cell>(Cell{3, 0})));
  EXPECT_EQ(o.centroids[1], (std::optional<Cell>(Cell{9, 7})));
  EXPECT_NEAR(o.compactness, 1.0 + 1.0 + 0.0, 1e-9);
  EXPECT_NEAR(o.approach, 3.0 + 2.0, 1e-9);
  const double c = 3.0 / 2.0;  // C_r = K / R for equal speeds
  EXPECT_NEAR(o.balance, (2 - c) * (2 - c) + (1 - c) * (1 - c), 1e-12);
  EXPECT_NEAR(o.total(), o.compactness + o.approach + o.balance, 1e-12);
  EXPECT_NEAR(o.per_robot[0] + o.per_robot[1], o.total(), 1e-12);
}

TEST(Objective, EmptyRobotAddsOnlyItsBalance) {
  Scene s(TraversableGrid(GridGeometry{{0, 0}, 1.0, 10, 10}, 1));
  s.robot(0.5, 0.5).robot(9.5, 9.5);
  s.task(2.5, 0.5).task(4.5, 0.5);
  const ObjectiveTerms o = evaluate_objective(s.problem, Assignment::from_labels({0, 0}, 2));
  EXPECT_FALSE(o.centroids[1].has_value());
  EXPECT_NEAR(o.per_robot[1], 1.0, 1e-12);  // (0 - 1)^2
  const ObjectiveTerms none = evaluate_objective(s.problem, Assignment::empty(2, 2));
  EXPECT_DOUBLE_EQ(none.total(), 2.0);
}

TEST(Objective, CentroidInAWallSnapsToTheRobotsSide) {
  // Two rooms split by a wall at x = 5 with a door at the top; tasks on both sides of the wall.
  TraversableGrid g(GridGeometry{{0, 0}, 1.0, 11, 10}, 1);
  for (int y = 0; y < 9; ++y) g[Cell{5, y}] = 0;
  Scene s(std::move(g));
  s.robot(0.5, 0.5);
  s.task(3.5, 2.5).task(7.5, 2.5);  // mean (5.5, 2.5) is the wall cell (5, 2)
  const ObjectiveTerms o = evaluate_objective(s.problem, Assignment::from_labels({0, 0}, 1));
  ASSERT_TRUE(o.centroids[0].has_value());
  EXPECT_NE(s.grid()[*o.centroids[0]], 0) << "centroid must be free";
  EXPECT_EQ(std::abs(o.centroids[0]->ix - 5), 1) << "next to the wall";
  EXPECT_EQ(o.centroids[0]->iy, 2);
  EXPECT_TRUE(std::isfinite(o.total()));
}

TEST(Objective, CentroidStaysInTheRobotsComponent) {
  // A full wall: the robot's component is the left half; its (impossible) task set's mean lies
  // right.
  TraversableGrid g(GridGeometry{{0, 0}, 1.0, 11, 5}, 1);
  for (int y = 0; y < 5; ++y) g[Cell{5, y}] = 0;
  Scene s(std::move(g));
  s.robot(0.5, 0.5);
  s.task(9.5, 2.5);
  const ObjectiveTerms o = evaluate_objective(s.problem, Assignment::from_labels({0}, 1));
  ASSERT_TRUE(o.centroids[0].has_value());
  EXPECT_EQ(o.centroids[0]->ix, 4);  // the nearest cell the robot can reach
  EXPECT_TRUE(std::isinf(o.compactness)) << "an unreachable task makes the objective infinite";
}

TEST(Objective, RejectsANonPartition) {
  Scene s = test::random_room(1, 2, 3);
  Assignment a = Assignment::from_labels({0, 1, 0}, 2);
  a.tasks_of_robot[1].push_back(0);
  EXPECT_THROW(evaluate_objective(s.problem, a), InvalidArgument);
}

TEST(NearestFiniteCell, MatchesABruteForceSearch) {
  Rng rng(3);
  Grid2D<double> reach(GridGeometry{{-1.0, 2.0}, 0.25, 17, 13}, kUnreachable);
  for (std::size_t i = 0; i < reach.size(); ++i)
    if (rng.bernoulli(0.2)) reach[i] = 1.0;
  for (int k = 0; k < 200; ++k) {
    const Point2 p{rng.uniform(-2.0, 4.0), rng.uniform(1.0, 6.0)};
    const auto got = nearest_finite_cell(reach, p);
    std::optional<Cell> want;
    double best = INFINITY;
    for (std::size_t i = 0; i < reach.size(); ++i) {
      if (!std::isfinite(reach[i])) continue;
      const Cell c = reach.geometry().cell_of_index(i);
      const double d2 = squared_distance(reach.geometry().cell_center(c), p);
      if (d2 < best) {
        best = d2;
        want = c;
      }
    }
    ASSERT_EQ(got, want) << p.x << ", " << p.y;
  }
  EXPECT_FALSE(
      nearest_finite_cell(Grid2D<double>(GridGeometry{{0, 0}, 1.0, 3, 3}, kUnreachable), {1, 1}));
}

}  // namespace
}  // namespace omtscan
