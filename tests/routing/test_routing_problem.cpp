// The routing formulations: validation names the broken field, lengths and route checks.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "core/error.hpp"
#include "formulations/routing/multi_routing_problem.hpp"
#include "formulations/routing/routing_problem.hpp"
#include "tests/support/routing_checks.hpp"

namespace omtscan {
namespace {

DistanceMatrix square() {  // unit square corners 0..3
  return DistanceMatrix::euclidean(std::vector<Point2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}});
}

void ExpectMentions(const std::string& message, const std::string& what) {
  EXPECT_NE(message.find(what), std::string::npos)
      << "'" << message << "' should mention '" << what << "'";
}

TEST(RoutingProblem, ValidateNamesTheBrokenField) {
  RoutingProblem p = test::make_problem(square(), EndRule::kFree);
  EXPECT_EQ(p.validate(), "");
  RoutingProblem q = p;
  q.start = 4;
  ExpectMentions(q.validate(), "start");
  q = p;
  q.tasks = {1, 2, 1};
  ExpectMentions(q.validate(), "tasks[2]");
  q = p;
  q.tasks = {1, 0};
  ExpectMentions(q.validate(), "tasks[1]");
  q = p;
  q.tasks = {-1};
  ExpectMentions(q.validate(), "tasks[0]");
  q = p;
  q.end_rule = EndRule::kFixed;
  q.end = 0;
  ExpectMentions(q.validate(), "end");
  q.end = 2;
  EXPECT_EQ(q.validate(), "");
  const DistanceMatrix sq = square();
  std::vector<double> v(sq.values().begin(), sq.values().end());
  v[1] = 5.0;  // (0, 1) != (1, 0)
  q = p;
  q.distances = DistanceMatrix(4, v);
  ExpectMentions(q.validate(), "symmetric");
  v[1] = v[4] = -1.0;
  q.distances = DistanceMatrix(4, v);
  ExpectMentions(q.validate(), "distances(0, 1)");
  v[1] = v[4] = std::numeric_limits<double>::quiet_NaN();
  q.distances = DistanceMatrix(4, v);
  ExpectMentions(q.validate(), "distances(0, 1)");
}

TEST(RoutingProblem, OnlyTheNodesUsedAreChecked) {
  // A broken entry between nodes the route does not use is not this problem's business.
  const DistanceMatrix sq = square();
  std::vector<double> v(sq.values().begin(), sq.values().end());
  v[2 * 4 + 3] = std::numeric_limits<double>::infinity();
  v[3 * 4 + 2] = std::numeric_limits<double>::infinity();
  RoutingProblem p;
  p.start = 0;
  p.tasks = {1, 2};
  p.distances = DistanceMatrix(4, v);
  EXPECT_EQ(p.validate(), "");
}

TEST(RoutingProblem, RouteLengthAndCheck) {
  RoutingProblem p = test::make_problem(square(), EndRule::kFree);
  const std::vector<int> order = {0, 1, 2, 3};
  EXPECT_DOUBLE_EQ(p.route_length(order), 3.0);
  EXPECT_EQ(p.check_route(order), "");
  p.end_rule = EndRule::kClosed;
  EXPECT_DOUBLE_EQ(p.route_length(order), 4.0);
  p.end_rule = EndRule::kFixed;
  p.end = 2;
  EXPECT_NE(p.check_route(order), "");  // 3 is last, not 2
  EXPECT_EQ(p.check_route(std::vector<int>{0, 1, 3, 2}), "");
  EXPECT_NE(p.check_route(std::vector<int>{1, 0, 3, 2}), "");
  EXPECT_NE(p.check_route(std::vector<int>{0, 1, 1, 2}), "");
  EXPECT_NE(p.check_route(std::vector<int>{0, 1, 2}), "");
  EXPECT_NE(p.check_route(std::vector<int>{}), "");
}

TEST(RoutingProblem, EndRuleNames) {
  EXPECT_EQ(end_rule_names().parse("closed"), EndRule::kClosed);
  EXPECT_THROW(end_rule_names().parse("open"), UnknownNameError);
}

TEST(DistanceMatrix, RejectsAWrongSize) {
  EXPECT_THROW(DistanceMatrix(3, std::vector<double>(8, 0.0)), InvalidArgument);
  const DistanceMatrix d =
      DistanceMatrix::from_function(3, [](std::size_t i, std::size_t j) { return 10.0 * i + j; });
  EXPECT_EQ(d(0, 0), 0.0);
  EXPECT_EQ(d(1, 2), 12.0);
  EXPECT_EQ(d(2, 1), 12.0);  // mirrored
}

TEST(DistanceMatrix, GeodesicGoesAroundWalls) {
  const GeodesicOracle oracle(test::walled_grid());
  const std::vector<Point2> pts = {{1.0, 1.0},
                                   {3.0, 1.0}};  // the wall at x = 2 m, y < 3 m lies between
  const DistanceMatrix d = DistanceMatrix::geodesic(oracle, pts);
  EXPECT_GT(d(0, 1), 4.0);  // up to the gap at y = 3 m and back down
  EXPECT_DOUBLE_EQ(d(0, 1), d(1, 0));
}

TEST(MultiRoutingProblem, ValidateNamesTheBrokenField) {
  MultiRoutingProblem p;
  p.robot_starts = {0, 1};
  p.tasks = {2, 3};
  p.distances = square();
  EXPECT_EQ(p.validate(), "");
  MultiRoutingProblem q = p;
  q.robot_starts.clear();
  ExpectMentions(q.validate(), "robot_starts");
  q = p;
  q.robot_starts = {0, 0};
  ExpectMentions(q.validate(), "robot_starts[1]");
  q = p;
  q.tasks = {2, 1};
  ExpectMentions(q.validate(), "tasks[1]");
  q = p;
  q.tasks = {2, 9};
  ExpectMentions(q.validate(), "tasks[1]");
  q = p;
  q.task_positions = {{0, 0}};
  ExpectMentions(q.validate(), "task_positions");
  q.task_positions = {{0, 0}, {std::numeric_limits<double>::infinity(), 0}};
  ExpectMentions(q.validate(), "task_positions[1]");
}

TEST(MultiRoutingProblem, CostAndCheck) {
  MultiRoutingProblem p;
  p.robot_starts = {0, 1};
  p.tasks = {2, 3};
  p.distances = square();
  const std::vector<std::vector<int>> routes = {{0, 3, 2}, {1}};
  EXPECT_EQ(p.check_routes(routes), "");
  EXPECT_DOUBLE_EQ(p.cost(routes), 2.0);
  p.objective = MultiObjective::kMinMax;
  EXPECT_DOUBLE_EQ(p.cost(std::vector<std::vector<int>>{{0, 3}, {1, 2}}), 1.0);
  EXPECT_NE(p.check_routes(std::vector<std::vector<int>>{{0, 3}, {1}}), "");  // task 2 missing
  EXPECT_NE(p.check_routes(std::vector<std::vector<int>>{{0, 3, 2}, {1, 2}}), "");  // task 2 twice
  EXPECT_NE(p.check_routes(std::vector<std::vector<int>>{{1, 3, 2}, {0}}), "");     // wrong starts
  EXPECT_NE(p.check_routes(std::vector<std::vector<int>>{{0, 3, 2}}), "");  // one route short
  // The dispatcher contract: a task may be left out, but nothing else is allowed.
  EXPECT_EQ(p.check_partial_routes(std::vector<std::vector<int>>{{0, 3}, {1}}), "");
  EXPECT_NE(p.check_partial_routes(std::vector<std::vector<int>>{{0, 3, 2}, {1, 2}}), "");
  EXPECT_NE(p.check_partial_routes(std::vector<std::vector<int>>{{1, 3, 2}, {0}}), "");
  EXPECT_NE(p.check_partial_routes(std::vector<std::vector<int>>{{0, 3, 2}}), "");
  EXPECT_NE(p.check_partial_routes(std::vector<std::vector<int>>{{0, 1}, {1}}), "");  // a start
}

TEST(RoutingProblems, RequireValidThrowsValidatesMessage) {
  RoutingProblem q = test::make_problem(square(), EndRule::kFree);
  EXPECT_NO_THROW(q.require_valid());
  q.start = 4;
  try {
    q.require_valid();
    ADD_FAILURE() << "require_valid() did not throw";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(std::string(e.what()), q.validate());
  }
  MultiRoutingProblem m;
  m.robot_starts = {0, 1};
  m.tasks = {2, 3};
  m.distances = square();
  EXPECT_NO_THROW(m.require_valid());
  m.robot_starts.clear();
  try {
    m.require_valid();
    ADD_FAILURE() << "require_valid() did not throw";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(std::string(e.what()), m.validate());
  }
}

}  // namespace
}  // namespace omtscan
