// Contract of every registered sequencer, with each declared choice parameter and with polish:
// valid permutations from the start (fixed end last) on random Euclidean and grid-geodesic
// instances and on degenerate inputs; invalid problems are reported, never thrown.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "solvers/registries.hpp"
#include "solvers/routing/sequencer.hpp"
#include "tests/support/routing_checks.hpp"

namespace omtscan {
namespace {

struct SequencerConfig {
  std::string backend;
  ParamSet params;
  std::string label;  // readable test name
};

// Every back-end with its defaults, with each choice of its text parameters, and with full polish.
std::vector<SequencerConfig> all_configs() {
  std::vector<SequencerConfig> out;
  for (const auto& b : sequencer_registry().info().backends) {
    out.push_back({b.name, {}, b.name});
    for (const auto& spec : b.params) {
      if (spec.type != ParamType::kString) continue;
      for (const auto& choice : spec.choices) {
        if (ParamValue(choice) == spec.default_value) continue;
        out.push_back({b.name, {{spec.name, choice}}, b.name + "_" + spec.name + "_" + choice});
      }
    }
    out.push_back({b.name,
                   {{"polish", std::vector<std::string>{"two_opt", "or_opt"}}},
                   b.name + "_polished"});
  }
  return out;
}

class SequencerContract : public ::testing::TestWithParam<SequencerConfig> {
 protected:
  std::unique_ptr<Sequencer> make() const {
    return sequencer_registry().create(GetParam().backend, GetParam().params);
  }
};

TEST(SequencerRegistry, EveryBackendDeclaresPolish) {
  ASSERT_FALSE(sequencer_registry().names().empty());
  for (const auto& b : sequencer_registry().info().backends) {
    const ParamSpec* polish = b.find("polish");
    ASSERT_NE(polish, nullptr) << b.name;
    EXPECT_EQ(polish->type, ParamType::kStringList) << b.name;
    EXPECT_EQ(polish->choices, (std::vector<std::string>{"two_opt", "or_opt"})) << b.name;
  }
  EXPECT_TRUE(sequencer_registry().contains("christofides"));
  EXPECT_TRUE(sequencer_registry().contains("nearest"));
}

TEST(SequencerRegistry, UnknownNameListsTheValidOnes) {
  try {
    (void)sequencer_registry().create("christofidez");
    FAIL() << "expected UnknownNameError";
  } catch (const UnknownNameError& e) {
    EXPECT_NE(std::string(e.what()).find("christofides"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nearest"), std::string::npos) << e.what();
  }
}

TEST_P(SequencerContract, RandomEuclideanAllEndRules) {
  const auto seq = make();
  Rng rng(11);
  for (int n : {3, 4, 7, 12, 25, 60}) {
    const auto pts = test::random_points(rng, n + 1);
    const DistanceMatrix d = DistanceMatrix::euclidean(pts);
    for (EndRule rule : {EndRule::kFree, EndRule::kFixed, EndRule::kClosed}) {
      SCOPED_TRACE("n = " + std::to_string(n) + ", end rule " + end_rule_names().name(rule));
      const RoutingProblem p =
          test::make_problem(d, rule, rule == EndRule::kFixed ? n / 2 + 1 : -1);
      const RoutingResult r = seq->sequence(p);
      test::ExpectValidRoute(p, r);
    }
  }
}

TEST_P(SequencerContract, TasksAreASubsetOfTheNodesInAnyOrder) {
  // The robot is node 5 of 12; tasks are an unordered subset; unrelated nodes must not appear.
  const auto seq = make();
  Rng rng(3);
  const DistanceMatrix d = DistanceMatrix::euclidean(test::random_points(rng, 12));
  RoutingProblem p;
  p.start = 5;
  p.tasks = {9, 2, 11, 0, 7, 3};
  p.distances = d;
  for (EndRule rule : {EndRule::kFree, EndRule::kFixed, EndRule::kClosed}) {
    p.end_rule = rule;
    p.end = rule == EndRule::kFixed ? 11 : -1;
    test::ExpectValidRoute(p, seq->sequence(p));
  }
}

TEST_P(SequencerContract, GridGeodesicInstances) {
  const auto seq = make();
  const GeodesicOracle oracle(test::walled_grid());
  Rng rng(5);
  for (int trial = 0; trial < 3; ++trial) {
    const auto pts = test::random_free_points(rng, oracle.grid(), 15);
    const DistanceMatrix d = DistanceMatrix::geodesic(oracle, pts);
    for (EndRule rule : {EndRule::kFree, EndRule::kFixed, EndRule::kClosed}) {
      const RoutingProblem p = test::make_problem(d, rule, rule == EndRule::kFixed ? 3 : -1);
      const RoutingResult r = seq->sequence(p);
      test::ExpectValidRoute(p, r);
      // Walls make geodesic routes at least as long as straight-line ones over the same order.
      const DistanceMatrix e = DistanceMatrix::euclidean(pts);
      EXPECT_GE(r.length + 1e-9, test::path_length(e, r.order, rule == EndRule::kClosed));
    }
  }
}

TEST_P(SequencerContract, DegenerateSizes) {
  const auto seq = make();
  Rng rng(8);
  for (int n : {0, 1, 2}) {
    const DistanceMatrix d = DistanceMatrix::euclidean(test::random_points(rng, n + 1));
    for (EndRule rule : {EndRule::kFree, EndRule::kFixed, EndRule::kClosed}) {
      if (rule == EndRule::kFixed && n == 0) continue;  // a fixed end needs a task
      SCOPED_TRACE("tasks = " + std::to_string(n) + ", " + end_rule_names().name(rule));
      const RoutingProblem p = test::make_problem(d, rule, rule == EndRule::kFixed ? n : -1);
      const RoutingResult r = seq->sequence(p);
      test::ExpectValidRoute(p, r);
      if (n == 0) {
        EXPECT_EQ(r.length, 0.0);
      }
    }
  }
}

TEST_P(SequencerContract, DuplicateAndCoincidentPoints) {
  const auto seq = make();
  // All points equal: every route has length 0.
  const std::vector<Point2> same(9, Point2{1.0, 2.0});
  for (EndRule rule : {EndRule::kFree, EndRule::kFixed, EndRule::kClosed}) {
    const RoutingProblem p =
        test::make_problem(DistanceMatrix::euclidean(same), rule, rule == EndRule::kFixed ? 4 : -1);
    const RoutingResult r = seq->sequence(p);
    test::ExpectValidRoute(p, r);
    EXPECT_EQ(r.length, 0.0);
  }
  // Pairs of duplicates, one of them on the robot.
  const std::vector<Point2> dup = {{0, 0}, {0, 0}, {3, 0}, {3, 0}, {3, 4}, {3, 4}, {0, 4}, {0, 4}};
  for (EndRule rule : {EndRule::kFree, EndRule::kFixed, EndRule::kClosed}) {
    const RoutingProblem p =
        test::make_problem(DistanceMatrix::euclidean(dup), rule, rule == EndRule::kFixed ? 7 : -1);
    const RoutingResult r = seq->sequence(p);
    test::ExpectValidRoute(p, r);
    // The optimum here is the rectangle's perimeter (closed), three sides (free) - both easy.
    EXPECT_GE(r.length + 1e-9, test::brute_force_optimum(p));
  }
}

TEST_P(SequencerContract, InvalidProblemsAreReportedNotThrown) {
  const auto seq = make();
  const DistanceMatrix d = DistanceMatrix::euclidean(std::vector<Point2>{{0, 0}, {1, 0}, {2, 0}});
  RoutingProblem dup = test::make_problem(d, EndRule::kFree);
  dup.tasks = {1, 1};
  RoutingProblem bad_end = test::make_problem(d, EndRule::kFixed, 0);
  RoutingProblem out_of_range = test::make_problem(d, EndRule::kFree);
  out_of_range.tasks = {1, 7};
  std::vector<double> v(9, 1.0);
  v[0] = v[4] = v[8] = 0.0;
  v[1] = std::numeric_limits<double>::infinity();
  RoutingProblem unreachable = test::make_problem(DistanceMatrix(3, v), EndRule::kFree);
  for (const RoutingProblem& p : {dup, bad_end, out_of_range, unreachable}) {
    RoutingResult r;
    ASSERT_NO_THROW(r = seq->sequence(p));
    EXPECT_EQ(r.summary.status, SolveStatus::kInvalidInput) << r.summary.brief();
    EXPECT_FALSE(r.summary.message.empty());
    EXPECT_TRUE(r.order.empty());
  }
}

TEST_P(SequencerContract, Deterministic) {
  const auto a = make(), b = make();
  Rng rng(21);
  const RoutingProblem p =
      test::make_problem(DistanceMatrix::euclidean(test::random_points(rng, 40)), EndRule::kFree);
  EXPECT_EQ(a->sequence(p).order, b->sequence(p).order);
}

INSTANTIATE_TEST_SUITE_P(AllSequencers, SequencerContract, ::testing::ValuesIn(all_configs()),
                         [](const auto& info) { return info.param.label; });

}  // namespace
}  // namespace omtscan
