// One contract suite over every registered assigner (plus the non-default modes of the iterative
// ones): partitions, reachability, capacities where claimed, degenerate inputs; then the checks
// and the declared fallbacks of Assigner::assign().
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "solvers/assignment/assigner.hpp"
#include "solvers/assignment/greedy.hpp"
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

// ---- the checks and fallbacks of assign() ---------------------------------------------------

namespace omtscan {
namespace {

// A back-end that hands back a fixed kind of result whatever the problem.
enum class StubKind { kBrokenPartition, kFailure, kNothingAssigned };

class StubAssigner final : public Assigner {
 public:
  StubAssigner(std::string name, StubKind kind) : name_(std::move(name)), kind_(kind) {}
  std::string_view name() const override { return name_; }

 protected:
  AssignmentResult solve(const AssignmentGeodesics& geo) const override {
    AssignmentResult r;
    r.assignment = Assignment::empty(geo.robots(), geo.tasks());
    r.summary = SolveSummary::success(name_);
    if (kind_ == StubKind::kBrokenPartition && geo.tasks() > 0) {
      r.assignment.tasks_of_robot[0].push_back(0);  // task 0 assigned and unassigned
    } else if (kind_ == StubKind::kFailure) {
      r.summary = SolveSummary::failure(name_, SolveStatus::kFailed, "stub breakdown");
    }
    return r;
  }

 private:
  std::string name_;
  StubKind kind_;
};

// A local registry: three stubs declared to fall back to greedy, and greedy itself.
Registry<Assigner> stub_registry() {
  Registry<Assigner> r("assigner", "test");
  for (auto [name, kind] :
       {std::pair{"broken", StubKind::kBrokenPartition}, std::pair{"failing", StubKind::kFailure},
        std::pair{"lazy", StubKind::kNothingAssigned}}) {
    r.add(
        {name, "stub", {}},
        [name = std::string(name), kind = kind](const ParamSet&) {
          return std::make_unique<StubAssigner>(name, kind);
        },
        FallbackChain{{"greedy"}, {}});
  }
  r.add({"greedy", "the real one", {ParamSpec::integer("targets", 1, 1, 1000, "")}},
        [](const ParamSet& p) {
          GreedyOptions o;
          o.targets = static_cast<int>(p.get_int("targets"));
          return std::make_unique<GreedyAssigner>(o);
        });
  return r;
}

TEST(AssignerChecks, AResultThatIsNotAPartitionIsNotUsable) {
  Scene s = test::random_room(1, 2, 6);
  const AssignmentResult r = StubAssigner("broken", StubKind::kBrokenPartition).assign(s.problem);
  EXPECT_EQ(r.summary.status, SolveStatus::kFailed);
  EXPECT_EQ(r.summary.backend, "broken");
  EXPECT_NE(r.summary.message.find("not a partition"), std::string::npos) << r.summary.message;
  EXPECT_EQ(check_partition(r.assignment, 2, 6), "");  // what is handed out is still a partition
}

TEST(AssignerRegistry, EveryAssignerButGreedyDeclaresGreedyAsItsFallback) {
  for (const std::string& name : assigner_registry().names()) {
    const FallbackChain& chain = assigner_registry().fallbacks(name);
    EXPECT_TRUE(chain.switch_param.empty()) << name;
    if (name == "greedy") {
      EXPECT_TRUE(chain.backends.empty());
    } else {
      EXPECT_EQ(chain.backends, std::vector<std::string>{"greedy"}) << name;
    }
  }
}

TEST(AssignerFallbacks, ANotUsableResultFallsBackToGreedyAndRecordsWhy) {
  const Registry<Assigner> reg = stub_registry();
  Scene s = test::random_room(2, 2, 8);
  for (const char* name : {"broken", "failing"}) {
    SCOPED_TRACE(name);
    const AssignmentResult alone = reg.create(name)->assign(s.problem);
    EXPECT_FALSE(alone.summary.usable()) << "create() attaches no fallback";
    EXPECT_TRUE(alone.summary.fallback_from.empty());
    const AssignmentResult r = reg.create_with_fallbacks(name)->assign(s.problem);
    test::ExpectValidAssignment(s.problem, r);
    EXPECT_EQ(r.summary.backend, "greedy");
    EXPECT_EQ(r.summary.fallback_from, name);
    EXPECT_EQ(r.summary.message.rfind(std::string("fallback after ") + name + ": failed", 0), 0u)
        << r.summary.message;
    // Exactly what greedy with its default parameters gives on its own.
    EXPECT_EQ(r.assignment, reg.create("greedy")->assign(s.problem).assignment);
  }
}

TEST(AssignerFallbacks, AssigningNoTaskOfAProblemWithTasksFallsBack) {
  const Registry<Assigner> reg = stub_registry();
  Scene s = test::random_room(3, 2, 8);
  const AssignmentResult r = reg.create_with_fallbacks("lazy")->assign(s.problem);
  test::ExpectValidAssignment(s.problem, r);
  EXPECT_EQ(r.summary.backend, "greedy");
  EXPECT_EQ(r.summary.fallback_from, "lazy");
  EXPECT_NE(r.summary.message.find("lazy: assigned no task"), std::string::npos)
      << r.summary.message;
  EXPECT_GT(r.assignment.assigned_count(), 0u);
  // Without tasks, assigning none is the answer: no fallback.
  s.problem.tasks.clear();
  const AssignmentResult none = reg.create_with_fallbacks("lazy")->assign(s.problem);
  EXPECT_TRUE(none.summary.usable()) << none.summary.brief();
  EXPECT_EQ(none.summary.backend, "lazy");
  EXPECT_TRUE(none.summary.fallback_from.empty());
}

// The declared chain does what the planner does by hand today (scanner/planner.cpp): the same
// result for every registered assigner, with the fallback recorded when the planner would take it.
TEST(AssignerFallbacks, RegisteredChainsMatchThePlannersFallback) {
  const auto greedy = assigner_registry().create("greedy");
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    Scene s = test::random_room(seed, 3, 12);
    for (const std::string& name : assigner_registry().names()) {
      SCOPED_TRACE(name + " seed " + std::to_string(seed));
      AssignmentResult by_hand = assigner_registry().create(name)->assign(s.problem);
      const bool nothing = by_hand.summary.usable() && by_hand.assignment.assigned_count() == 0;
      const bool fell_back = name != "greedy" && (!by_hand.summary.usable() || nothing);
      if (fell_back) by_hand = greedy->assign(s.problem);
      const AssignmentResult chained =
          assigner_registry().create_with_fallbacks(name)->assign(s.problem);
      EXPECT_EQ(chained.assignment, by_hand.assignment);
      EXPECT_EQ(chained.objective.total(), by_hand.objective.total());
      EXPECT_EQ(chained.summary.status, by_hand.summary.status);
      EXPECT_EQ(chained.summary.fallback_from, fell_back ? name : std::string());
    }
  }
}

}  // namespace
}  // namespace omtscan
