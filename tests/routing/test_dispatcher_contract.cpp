// Contract of every registered dispatcher: one route per robot from its own start, the tasks
// partitioned among them, on random Euclidean (with and without positions) and grid-geodesic
// instances, degenerate inputs (no tasks, one task, more robots than tasks, coincident points),
// both objectives; deterministic for a fixed seed; invalid problems reported, never thrown. Then
// the route check and the (empty) declared fallbacks of Dispatcher::dispatch().
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "solvers/registries.hpp"
#include "solvers/routing/dispatcher.hpp"
#include "tests/support/routing_checks.hpp"

namespace omtscan {
namespace {

// Robots are nodes 0..R-1, tasks R..R+n-1.
MultiRoutingProblem make_multi(const std::vector<Point2>& pts, int robots, bool positions,
                               const DistanceMatrix& d) {
  MultiRoutingProblem p;
  for (int r = 0; r < robots; ++r) p.robot_starts.push_back(r);
  for (int t = robots; t < static_cast<int>(pts.size()); ++t) {
    p.tasks.push_back(t);
    if (positions) p.task_positions.push_back(pts[t]);
  }
  p.distances = d;
  return p;
}

MultiRoutingProblem make_multi(const std::vector<Point2>& pts, int robots, bool positions) {
  return make_multi(pts, robots, positions, DistanceMatrix::euclidean(pts));
}

class DispatcherContract : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Dispatcher> make() const {
    // Short runs keep the suite fast; the contract does not depend on run length.
    ParamSet params;
    if (GetParam() == "genetic_mtsp") params.set("generations", std::int64_t{300});
    return dispatcher_registry().create(GetParam(), params);
  }
};

TEST(DispatcherRegistry, HasTheBaselines) {
  EXPECT_TRUE(dispatcher_registry().contains("genetic_mtsp"));
  EXPECT_TRUE(dispatcher_registry().contains("amtsp"));
}

TEST_P(DispatcherContract, RandomEuclidean) {
  const auto disp = make();
  Rng rng(4);
  for (int robots : {1, 2, 3, 5}) {
    for (int n : {4, 11, 30}) {
      for (bool positions : {false, true}) {
        for (MultiObjective obj : {MultiObjective::kMinSum, MultiObjective::kMinMax}) {
          SCOPED_TRACE(std::to_string(robots) + " robots, " + std::to_string(n) + " tasks, " +
                       (positions ? "positions" : "matrix only") + ", " +
                       multi_objective_names().name(obj));
          MultiRoutingProblem p =
              make_multi(test::random_points(rng, robots + n), robots, positions);
          p.objective = obj;
          test::ExpectValidDispatch(p, disp->dispatch(p));
        }
      }
    }
  }
}

TEST_P(DispatcherContract, StartsAnywhereInTheMatrix) {
  // Robots and tasks interleaved and unordered; unrelated nodes must never show up.
  const auto disp = make();
  Rng rng(9);
  const auto pts = test::random_points(rng, 20);
  MultiRoutingProblem p;
  p.robot_starts = {17, 3, 8};
  p.tasks = {0, 19, 5, 11, 2, 14, 6, 9};
  p.distances = DistanceMatrix::euclidean(pts);
  test::ExpectValidDispatch(p, disp->dispatch(p));
}

TEST_P(DispatcherContract, GridGeodesic) {
  const auto disp = make();
  const GeodesicOracle oracle(test::walled_grid());
  Rng rng(6);
  const auto pts = test::random_free_points(rng, oracle.grid(), 3 + 18);
  const MultiRoutingProblem p = make_multi(pts, 3, true, DistanceMatrix::geodesic(oracle, pts));
  test::ExpectValidDispatch(p, disp->dispatch(p));
}

TEST_P(DispatcherContract, Degenerate) {
  const auto disp = make();
  Rng rng(2);
  struct Case {
    int robots, tasks;
  };
  for (Case c :
       {Case{1, 0}, Case{3, 0}, Case{1, 1}, Case{4, 1}, Case{5, 2}, Case{10, 6}, Case{2, 2}}) {
    SCOPED_TRACE(std::to_string(c.robots) + " robots, " + std::to_string(c.tasks) + " tasks");
    const MultiRoutingProblem p =
        make_multi(test::random_points(rng, c.robots + c.tasks), c.robots, true);
    const DispatchResult r = disp->dispatch(p);
    test::ExpectValidDispatch(p, r);
    if (c.tasks == 0) {
      EXPECT_EQ(r.total_length, 0.0);
    }
  }
  // All points equal (robots too): every route is free.
  const MultiRoutingProblem same = make_multi(std::vector<Point2>(12, Point2{2.0, 2.0}), 3, true);
  const DispatchResult r = disp->dispatch(same);
  test::ExpectValidDispatch(same, r);
  EXPECT_EQ(r.total_length, 0.0);
  // Tasks duplicated pairwise.
  std::vector<Point2> dup = {{0, 0}, {5, 5}};
  for (int k = 0; k < 6; ++k) dup.insert(dup.end(), 2, Point2{static_cast<double>(k), 1.0});
  const MultiRoutingProblem pd = make_multi(dup, 2, true);
  test::ExpectValidDispatch(pd, disp->dispatch(pd));
}

TEST_P(DispatcherContract, DeterministicForAFixedSeed) {
  Rng rng(13);
  const MultiRoutingProblem p = make_multi(test::random_points(rng, 3 + 25), 3, true);
  EXPECT_EQ(make()->dispatch(p).routes, make()->dispatch(p).routes);
}

TEST_P(DispatcherContract, InvalidProblemsAreReportedNotThrown) {
  const auto disp = make();
  Rng rng(1);
  const auto pts = test::random_points(rng, 6);
  MultiRoutingProblem no_robots = make_multi(pts, 2, false);
  no_robots.robot_starts.clear();
  MultiRoutingProblem overlap = make_multi(pts, 2, false);
  overlap.tasks.push_back(0);  // a robot's start listed as a task
  MultiRoutingProblem positions = make_multi(pts, 2, true);
  positions.task_positions.pop_back();
  for (const MultiRoutingProblem& p : {no_robots, overlap, positions}) {
    DispatchResult r;
    ASSERT_NO_THROW(r = disp->dispatch(p));
    EXPECT_EQ(r.summary.status, SolveStatus::kInvalidInput) << r.summary.brief();
    EXPECT_FALSE(r.summary.message.empty());
  }
}

INSTANTIATE_TEST_SUITE_P(AllDispatchers, DispatcherContract,
                         ::testing::ValuesIn(dispatcher_registry().names()),
                         [](const auto& info) { return info.param; });

// ---- the checks and fallbacks of dispatch() -------------------------------------------------

// A back-end that returns fixed routes whatever the problem (or a failure when there are none).
class StubDispatcher final : public Dispatcher {
 public:
  StubDispatcher(std::string name, std::vector<std::vector<int>> routes)
      : name_(std::move(name)), routes_(std::move(routes)) {}
  std::string_view name() const override { return name_; }

 protected:
  DispatchResult solve(const MultiRoutingProblem& p) const override {
    DispatchResult r;
    if (routes_.empty()) {
      r.summary = SolveSummary::failure(name_, SolveStatus::kFailed, "stub breakdown");
      return r;
    }
    r.routes = routes_;
    measure_routes(p, r);
    r.summary = SolveSummary::success(name_);
    return r;
  }

 private:
  std::string name_;
  std::vector<std::vector<int>> routes_;
};

// Robots at nodes 0 and 1, tasks at nodes 2 and 3.
MultiRoutingProblem two_and_two() {
  return make_multi(std::vector<Point2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 2, false);
}

TEST(DispatcherChecks, InvalidRoutesAreNotUsableAndSayWhy) {
  const MultiRoutingProblem p = two_and_two();
  const std::vector<std::pair<std::vector<std::vector<int>>, std::string>> bad{
      {{{0, 2, 3}}, "1 routes for 2 robots"},
      {{{1, 2}, {0, 3}}, "does not start at its robot"},
      {{{0, 2}, {1, 2, 3}}, "not an unvisited task"},  // task 2 twice
      {{{0, 1}, {1, 3}}, "not an unvisited task"},     // a start node after a start
  };
  for (const auto& [routes, what] : bad) {
    SCOPED_TRACE(what);
    const DispatchResult r = StubDispatcher("bad", routes).dispatch(p);
    EXPECT_EQ(r.summary.status, SolveStatus::kFailed);
    EXPECT_EQ(r.summary.backend, "bad");
    EXPECT_NE(r.summary.message.find("not valid routes"), std::string::npos) << r.summary.message;
    EXPECT_NE(r.summary.message.find(what), std::string::npos) << r.summary.message;
    EXPECT_TRUE(r.routes.empty());
  }
  // A task may be left out: the contract is "at most once".
  const DispatchResult partial = StubDispatcher("partial", {{0, 3}, {1}}).dispatch(p);
  EXPECT_TRUE(partial.summary.usable()) << partial.summary.brief();
}

TEST(DispatcherRegistry, NoDispatcherDeclaresAFallback) {
  for (const std::string& name : dispatcher_registry().names()) {
    EXPECT_TRUE(dispatcher_registry().fallbacks(name).backends.empty()) << name;
  }
}

TEST(DispatcherFallbacks, ADeclaredChainIsTakenAndRecorded) {
  // No registered dispatcher declares one; the mechanism is the same as for the other families.
  Registry<Dispatcher> reg("dispatcher", "test");
  reg.add(
      {"failing", "stub", {}},
      [](const ParamSet&) {
        return std::make_unique<StubDispatcher>("failing", std::vector<std::vector<int>>{});
      },
      FallbackChain{{"fixed"}, {}});
  reg.add({"fixed", "stub", {}}, [](const ParamSet&) {
    return std::make_unique<StubDispatcher>("fixed", std::vector<std::vector<int>>{{0, 2}, {1, 3}});
  });
  const MultiRoutingProblem p = two_and_two();
  EXPECT_FALSE(reg.create("failing")->dispatch(p).summary.usable());
  const DispatchResult r = reg.create_with_fallbacks("failing")->dispatch(p);
  test::ExpectValidDispatch(p, r);
  EXPECT_EQ(r.summary.backend, "fixed");
  EXPECT_EQ(r.summary.fallback_from, "failing");
  EXPECT_EQ(r.summary.message.rfind("fallback after failing: failed", 0), 0u) << r.summary.message;
}

}  // namespace
}  // namespace omtscan
