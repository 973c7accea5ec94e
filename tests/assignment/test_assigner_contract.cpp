// One contract suite over every registered assigner (plus the non-default modes of the iterative
// ones): partitions, reachability, capacities where claimed, degenerate inputs.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "solvers/assignment/assigner.hpp"
#include "solvers/registries.hpp"
#include "tests/assignment/scenes.hpp"
#include "tests/support/assignment_checks.hpp"

namespace omtscan {
namespace {

using test::Scene;

struct Case {
  std::string label;
  std::string backend;
  ParamSet params;
};

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (const std::string& name : assigner_registry().names()) cases.push_back({name, name, {}});
  cases.push_back({"lloyd_capacity_norefine", "lloyd_capacity", {{"refine", false}}});
  cases.push_back({"lloyd_capacity_time", "lloyd_capacity", {{"strategy", std::string("time")}}});
  cases.push_back({"min_cost_flow_robot", "min_cost_flow", {{"cost", std::string("robot")}}});
  cases.push_back({"greedy_three_targets", "greedy", {{"targets", std::int64_t{3}}}});
  return cases;
}

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.label;
}

class AssignerContract : public ::testing::TestWithParam<Case> {
 protected:
  AssignmentResult run(const AssignmentProblem& p) const {
    const auto assigner = assigner_registry().create(GetParam().backend, GetParam().params);
    return assigner->assign(p);
  }
};

TEST(AssignerRegistry, HoldsEveryBackendOfTheDesign) {
  for (const char* name :
       {"lloyd_capacity", "power_diagram", "greedy", "voronoi_segments", "min_cost_flow"}) {
    EXPECT_TRUE(assigner_registry().contains(name)) << name;
  }
}

TEST_P(AssignerContract, RoomWithWall) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Scene s = test::random_room(seed, 3, 18);
    const AssignmentResult r = run(s.problem);
    test::ExpectValidAssignment(s.problem, r);
    EXPECT_EQ(r.summary.backend, GetParam().backend);
    EXPECT_GT(r.assignment.assigned_count(), 0u) << r.summary.brief();
  }
}

TEST_P(AssignerContract, Deterministic) {
  Scene s = test::random_room(7, 4, 20);
  const AssignmentResult a = run(s.problem);
  const AssignmentResult b = run(s.problem);
  EXPECT_EQ(a.assignment, b.assignment);
  EXPECT_EQ(a.objective.total(), b.objective.total());
}

TEST_P(AssignerContract, UnreachableComponentsGiveNothing) {
  // A full wall at x = 3 splits the room; a sealed box in the right half holds a task nobody
  // reaches.
  TraversableGrid g = test::open_room(6.0, 4.0);
  test::block(g, 3.0, 0.0, 3.1, 4.0);
  test::block(g, 4.5, 2.5, 5.5, 2.6);  // walls one cell thick around (4.6..5.4) x (2.6..3.5)
  test::block(g, 4.5, 3.5, 5.5, 3.6);
  test::block(g, 4.5, 2.5, 4.6, 3.6);
  test::block(g, 5.4, 2.5, 5.5, 3.6);
  Scene s(std::move(g));
  s.robot(0.5, 0.5).robot(0.7, 0.5).robot(5.5, 0.5);
  for (int i = 0; i < 6; ++i) s.task(0.5 + 0.4 * i, 1.5 + 0.3 * (i % 2));  // left
  for (int i = 0; i < 5; ++i) s.task(3.5 + 0.4 * i, 1.0 + 0.2 * (i % 2));  // right
  s.task(5.0, 3.0);                                                        // inside the sealed box
  const AssignmentResult r = run(s.problem);
  test::ExpectValidAssignment(s.problem, r);
  const std::vector<int> labels = r.assignment.labels(s.problem.tasks.size());
  EXPECT_EQ(labels.back(), -1) << "the sealed task must stay unassigned";
  for (int t = 0; t < 6; ++t)
    EXPECT_NE(labels[static_cast<std::size_t>(t)], 2) << "robot 2 cannot reach the left";
  for (int t = 6; t < 11; ++t) {
    EXPECT_TRUE(labels[static_cast<std::size_t>(t)] == 2 ||
                labels[static_cast<std::size_t>(t)] == -1);
  }
}

TEST_P(AssignerContract, NoTasks) {
  Scene s = test::random_room(1, 3, 0);
  const AssignmentResult r = run(s.problem);
  test::ExpectValidAssignment(s.problem, r);
  EXPECT_EQ(r.assignment.assigned_count(), 0u);
  EXPECT_DOUBLE_EQ(r.objective.total(), 0.0);
}

TEST_P(AssignerContract, OneRobot) {
  Scene s = test::random_room(4, 1, 9);
  const AssignmentResult r = run(s.problem);
  test::ExpectValidAssignment(s.problem, r);
  EXPECT_GT(r.assignment.tasks_of_robot[0].size(), 0u);
}

TEST_P(AssignerContract, MoreRobotsThanTasks) {
  Scene s = test::random_room(5, 5, 2);
  const AssignmentResult r = run(s.problem);
  test::ExpectValidAssignment(s.problem, r);
  EXPECT_GT(r.assignment.assigned_count(), 0u);
}

TEST_P(AssignerContract, AllTasksInOneSpot) {
  Scene s(test::open_room(4.0, 4.0));
  s.robot(0.5, 0.5).robot(3.5, 0.5).robot(2.0, 3.5);
  for (int i = 0; i < 9; ++i) s.task(2.05, 2.05);
  const AssignmentResult r = run(s.problem);
  test::ExpectValidAssignment(s.problem, r);
  EXPECT_GT(r.assignment.assigned_count(), 0u);
}

TEST_P(AssignerContract, CoincidentRobots) {
  Scene s(test::open_room(4.0, 4.0));
  s.robot(1.0, 1.0).robot(1.0, 1.0);
  for (int i = 0; i < 6; ++i) s.task(0.5 + 0.5 * i, 3.0);
  test::ExpectValidAssignment(s.problem, run(s.problem));
}

TEST_P(AssignerContract, HeterogeneousSpeeds) {
  Scene s = test::random_room(6, 3, 21);
  s.problem.robots[0].speed = 0.6;
  s.problem.robots[1].speed = 0.3;
  s.problem.robots[2].speed = 0.15;
  const AssignmentResult r = run(s.problem);
  test::ExpectValidAssignment(s.problem, r);
}

TEST_P(AssignerContract, RobotAndTaskOffTheFreeSpace) {
  TraversableGrid g = test::open_room(5.0, 4.0);
  test::block(g, 2.0, 1.0, 3.5, 3.0);  // a big block: the oracle snaps only within 0.5 m
  Scene s(std::move(g));
  s.robot(0.5, 0.5).robot(2.75, 2.0);  // robot 1 stands deep inside the block
  for (int i = 0; i < 5; ++i) s.task(0.5 + 0.3 * i, 3.5);
  s.task(2.75, 2.0);  // so does this task
  const AssignmentResult r = run(s.problem);
  test::ExpectValidAssignment(s.problem, r);
  EXPECT_TRUE(r.assignment.tasks_of_robot[1].empty());
  EXPECT_EQ(r.assignment.labels(s.problem.tasks.size()).back(), -1);
}

// Capacities far beyond int's range mean "no limit"; casting them was undefined (fuzzer find).
TEST_P(AssignerContract, HugeCapacitiesAreNoLimit) {
  Scene s = test::random_room(4, 3, 12);
  s.problem.capacities = {2.5e71, 1.7e308, 1e10};
  const AssignmentResult r = run(s.problem);
  test::ExpectValidAssignment(s.problem, r);
  EXPECT_TRUE(r.summary.usable()) << r.summary.brief();
  EXPECT_GT(r.assignment.assigned_count(), 0u);
}

TEST_P(AssignerContract, InvalidProblemIsReportedNotThrown) {
  Scene s = test::random_room(1, 2, 4);
  s.problem.robots[1].speed = 0.0;
  AssignmentResult r;
  ASSERT_NO_THROW(r = run(s.problem));
  EXPECT_EQ(r.summary.status, SolveStatus::kInvalidInput);
  EXPECT_NE(r.summary.message.find("robots[1].speed"), std::string::npos) << r.summary.message;
  test::ExpectValidPartition(s.problem, r);
  EXPECT_EQ(r.assignment.assigned_count(), 0u);
}

INSTANTIATE_TEST_SUITE_P(AllAssigners, AssignerContract, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.label; });

// The capacity checker must not be vacuous: these modes claim capacities on ordinary scenes.
TEST(AssignerContractClaims, ExactAndEnergyModesClaimCapacities) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Scene s = test::random_room(seed, 3, 18);
    for (const char* name : {"min_cost_flow", "lloyd_capacity"}) {
      const AssignmentResult r = assigner_registry().create(name)->assign(s.problem);
      EXPECT_TRUE(r.respects_capacities) << r.summary.brief();
      test::ExpectWithinCapacities(s.problem, r);
    }
  }
}

}  // namespace
}  // namespace omtscan
