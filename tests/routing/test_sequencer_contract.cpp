// Contract of every registered sequencer, with each declared choice parameter and with polish:
// valid permutations from the start (fixed end last) on random Euclidean and grid-geodesic
// instances and on degenerate inputs; invalid problems are reported, never thrown. Then the route
// check and the declared fallbacks of Sequencer::sequence().
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "solvers/registries.hpp"
#include "solvers/routing/nearest.hpp"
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

// ---- the checks and fallbacks of sequence() -------------------------------------------------

// A back-end that returns a fixed kind of bad result whatever the problem.
enum class BadRoute { kTaskTwice, kMissingStart, kFailure };

class StubSequencer final : public Sequencer {
 public:
  StubSequencer(std::string name, BadRoute kind) : name_(std::move(name)), kind_(kind) {}
  std::string_view name() const override { return name_; }

 protected:
  RoutingResult solve(const RoutingProblem& p) const override {
    RoutingResult r;
    r.summary = SolveSummary::success(name_);
    if (kind_ == BadRoute::kTaskTwice) {
      r.order = {p.start, p.tasks[0], p.tasks[0], p.tasks[1]};
    } else if (kind_ == BadRoute::kMissingStart) {
      r.order = p.tasks;
      r.order.push_back(p.start);
    } else {
      r.summary = SolveSummary::failure(name_, SolveStatus::kFailed, "stub breakdown");
    }
    return r;
  }

 private:
  std::string name_;
  BadRoute kind_;
};

RoutingProblem four_corners() {
  return test::make_problem(
      DistanceMatrix::euclidean(std::vector<Point2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}}),
      EndRule::kFree);
}

TEST(SequencerChecks, AnInvalidRouteIsNotUsableAndSaysWhy) {
  const RoutingProblem p = four_corners();
  for (auto [kind, what] : {std::pair{BadRoute::kTaskTwice, "is not an unvisited task"},
                            std::pair{BadRoute::kMissingStart, "not at the start"}}) {
    const RoutingResult r = StubSequencer("bad", kind).sequence(p);
    EXPECT_EQ(r.summary.status, SolveStatus::kFailed);
    EXPECT_EQ(r.summary.backend, "bad");
    EXPECT_NE(r.summary.message.find("not a valid route"), std::string::npos) << r.summary.message;
    EXPECT_NE(r.summary.message.find(what), std::string::npos) << r.summary.message;
    EXPECT_TRUE(r.order.empty());
  }
}

TEST(SequencerRegistry, EverySequencerButNearestDeclaresNearestAsItsFallback) {
  for (const std::string& name : sequencer_registry().names()) {
    const FallbackChain& chain = sequencer_registry().fallbacks(name);
    EXPECT_TRUE(chain.switch_param.empty()) << name;
    if (name == "nearest") {
      EXPECT_TRUE(chain.backends.empty());
    } else {
      EXPECT_EQ(chain.backends, std::vector<std::string>{"nearest"}) << name;
    }
  }
}

TEST(SequencerFallbacks, ANotUsableResultFallsBackToNearestAndRecordsWhy) {
  Registry<Sequencer> reg("sequencer", "test");
  reg.add(
      {"bad", "stub", {}},
      [](const ParamSet&) { return std::make_unique<StubSequencer>("bad", BadRoute::kTaskTwice); },
      FallbackChain{{"nearest"}, {}});
  reg.add(
      {"failing", "stub", {}},
      [](const ParamSet&) {
        return std::make_unique<StubSequencer>("failing", BadRoute::kFailure);
      },
      FallbackChain{{"nearest"}, {}});
  reg.add(nearest_backend_info(), [](const ParamSet& p) { return make_nearest_sequencer(p); });
  const RoutingProblem p = four_corners();
  const RoutingResult nearest = reg.create("nearest")->sequence(p);
  for (const char* name : {"bad", "failing"}) {
    SCOPED_TRACE(name);
    EXPECT_FALSE(reg.create(name)->sequence(p).summary.usable()) << "create() attaches no fallback";
    const RoutingResult r = reg.create_with_fallbacks(name)->sequence(p);
    test::ExpectValidRoute(p, r);
    EXPECT_EQ(r.summary.backend, "nearest");
    EXPECT_EQ(r.summary.fallback_from, name);
    EXPECT_EQ(r.summary.message.rfind(std::string("fallback after ") + name + ": failed", 0), 0u)
        << r.summary.message;
    EXPECT_EQ(r.order, nearest.order);
    EXPECT_EQ(r.length, nearest.length);
  }
}

TEST(SequencerFallbacks, RegisteredChainsLeaveAUsableResultAlone) {
  Rng rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    const RoutingProblem p =
        test::make_problem(DistanceMatrix::euclidean(test::random_points(rng, 9)), EndRule::kFree);
    for (const std::string& name : sequencer_registry().names()) {
      SCOPED_TRACE(name);
      const RoutingResult alone = sequencer_registry().create(name)->sequence(p);
      const RoutingResult chained = sequencer_registry().create_with_fallbacks(name)->sequence(p);
      ASSERT_TRUE(alone.summary.usable()) << alone.summary.brief();
      EXPECT_EQ(chained.order, alone.order);
      EXPECT_EQ(chained.length, alone.length);
      EXPECT_TRUE(chained.summary.fallback_from.empty());
    }
  }
}

}  // namespace
}  // namespace omtscan
