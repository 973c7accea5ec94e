// One contract suite over every registered smoother, the cross-check between the optimising
// back-ends, the corridor / two-box shape checks, and the checks and fallbacks of smooth().
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "formulations/smoothing/path_clearance.hpp"
#include "formulations/smoothing/path_metrics.hpp"
#include "formulations/smoothing/smoothing_energy.hpp"
#include "formulations/smoothing/smoothing_scenes.hpp"
#include "solvers/registries.hpp"
#include "solvers/smoothing/cholmod_smoother.hpp"
#include "solvers/smoothing/ipopt_smoother.hpp"
#include "solvers/smoothing/nlopt_smoother.hpp"
#include "solvers/smoothing/none_smoother.hpp"
#include "solvers/smoothing/smoother.hpp"
#include "tests/smoothing/smoothing_checks.hpp"

namespace omtscan {
namespace {

const std::vector<SmoothingScene>& scenes() {
  static const std::vector<SmoothingScene> s = [] {
    std::vector<SmoothingScene> v{corridor_turn_scene(), two_boxes_scene(), open_room_scene()};
    v.push_back(random_room_scene(3, 2, 200));
    return v;
  }();
  return s;
}

/// The invariants every smoother promises (DESIGN.md section 3).
void ExpectValidSmoothing(const SmoothingProblem& p, const SmoothingResult& r, bool must_improve) {
  ASSERT_TRUE(r.summary.usable()) << r.summary.brief();
  ASSERT_EQ(r.path.size(), p.size());
  EXPECT_EQ(r.path.front(), p.polyline.front()) << "the start must stay fixed";
  const double e_raw = SmoothingEnergy(p).value(p.polyline);
  EXPECT_NEAR(r.energy_before, e_raw, 1e-9 * e_raw);
  EXPECT_NEAR(r.energy_after, SmoothingEnergy(p).value(r.path), 1e-9 * e_raw);
  if (must_improve) {
    EXPECT_LT(r.energy_after, 0.99 * r.energy_before) << r.summary.brief();
  } else {
    EXPECT_LE(r.energy_after, r.energy_before * (1 + 1e-12));
  }
  for (const SmoothingTask& t : p.tasks) {
    EXPECT_LT(distance(r.path[t.sample], t.anchor), 0.05) << "task at sample " << t.sample;
  }
  // The scenes' routes keep clear of every too-close cell, so the results must too (no exemption).
  ASSERT_TRUE(test::StrictlyClear(p, p.polyline)) << "scene precondition";
  EXPECT_TRUE(test::StrictlyClear(p, r.path)) << r.summary.brief();
  EXPECT_NEAR(r.min_clearance, min_clearance(*p.eta, r.path), 1e-12);
  test::ExpectValidTrajectory(r.trajectory, r.path, p.tasks, p.speed, p.max_yaw_rate);
}

class SmootherContract : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Smoother> make() const { return smoother_registry().create(GetParam()); }
  bool optimises() const { return GetParam() != "none"; }
};

TEST_P(SmootherContract, LowersEnergyKeepsStartTasksAndClearance) {
  const auto smoother = make();
  for (const SmoothingScene& scene : scenes()) {
    for (std::size_t r = 0; r < scene.robots.size(); ++r) {
      SCOPED_TRACE(scene.name + " robot " + std::to_string(r));
      const SmoothingProblem p = scene.problem(r);
      const SmoothingResult res = smoother->smooth(p);
      ExpectValidSmoothing(p, res, optimises());
      EXPECT_EQ(res.summary.backend, GetParam()) << res.summary.brief();
      EXPECT_TRUE(res.summary.fallback_from.empty()) << res.summary.brief();
      EXPECT_EQ(res.turn_in_place, !optimises());
    }
  }
}

TEST_P(SmootherContract, CorridorTurnAndTwoBoxesGetRounderAndClearer) {
  if (!optimises()) GTEST_SKIP() << "none returns the raw route by design";
  const auto smoother = make();
  for (const SmoothingScene& scene : {corridor_turn_scene(), two_boxes_scene()}) {
    SCOPED_TRACE(scene.name);
    const SmoothingProblem p = scene.problem();
    const SmoothingResult res = smoother->smooth(p);
    ASSERT_TRUE(res.summary.usable()) << res.summary.brief();
    EXPECT_LT(max_curvature(res.path), max_curvature(p.polyline));
    EXPECT_GT(min_clearance(*p.eta, res.path), min_clearance(*p.eta, p.polyline));
  }
}

TEST_P(SmootherContract, InvalidProblemIsReportedNotThrown) {
  SmoothingProblem p = two_boxes_scene().problem();
  p.tasks.front().sample = p.size();
  const SmoothingResult res = make()->smooth(p);
  EXPECT_EQ(res.summary.status, SolveStatus::kInvalidInput);
  EXPECT_NE(res.summary.message.find("tasks[0].sample"), std::string::npos) << res.summary.message;
  EXPECT_TRUE(res.path.empty());
}

TEST_P(SmootherContract, SingleSampleRouteIsReturnedAsIs) {
  SmoothingProblem p = two_boxes_scene().problem();
  p.polyline.resize(1);
  p.tasks = {{0, p.polyline[0], 2.0}};
  const SmoothingResult res = make()->smooth(p);
  ASSERT_TRUE(res.summary.usable()) << res.summary.brief();
  ASSERT_EQ(res.path.size(), 1u);
  EXPECT_EQ(res.path[0], p.polyline[0]);
  test::ExpectValidTrajectory(res.trajectory, res.path, p.tasks, p.speed, p.max_yaw_rate);
}

TEST_P(SmootherContract, DeclaresTheFallbackParameter) {
  const BackendInfo* info = smoother_registry().info().find(GetParam());
  ASSERT_NE(info, nullptr);
  if (optimises()) {
    ASSERT_NE(info->find("fallback"), nullptr);
    EXPECT_EQ(std::get<bool>(info->find("fallback")->default_value), true);
  }
}

INSTANTIATE_TEST_SUITE_P(Registered, SmootherContract,
                         ::testing::ValuesIn(smoother_registry().names()),
                         [](const auto& info) { return info.param; });

TEST(SmootherRegistry, HasTheFourBackends) {
  for (const char* name : {"ipopt", "nlopt", "cholmod", "none"})
    EXPECT_TRUE(smoother_registry().contains(name)) << name;
  EXPECT_THROW(smoother_registry().create("bogus"), UnknownNameError);
}

// ---- cross-check ----------------------------------------------------------------------------

TEST(SmootherCrossCheck, IpoptNloptCholmodAgreeWithinOnePercent) {
  // Where the clearance constraints stay inactive all three minimise the same energy from the
  // same warm start and must land in the same minimum.
  for (const SmoothingScene& scene : {open_room_scene(), corridor_turn_scene()}) {
    SCOPED_TRACE(scene.name);
    const SmoothingProblem p = scene.problem();
    std::map<std::string, double> e;
    for (const char* name : {"ipopt", "nlopt", "cholmod"}) {
      const SmoothingResult r = smoother_registry().create(name)->smooth(p);
      ASSERT_TRUE(r.summary.usable()) << r.summary.brief();
      EXPECT_EQ(r.summary.backend, name) << r.summary.brief();
      EXPECT_EQ(r.repaired_samples, 0u) << name;
      e[name] = r.energy_after;
    }
    const double lo = std::min({e["ipopt"], e["nlopt"], e["cholmod"]});
    const double hi = std::max({e["ipopt"], e["nlopt"], e["cholmod"]});
    EXPECT_LE(hi, 1.01 * lo) << "ipopt " << e["ipopt"] << ", nlopt " << e["nlopt"] << ", cholmod "
                             << e["cholmod"];
  }
}

TEST(SmootherCrossCheck, IpoptFromTheRawRouteLandsNearTheOthers) {
  // Independent of the cholmod warm start: Ipopt from the raw route stalls on the kinks of the
  // bilinear field a little above the others' minimum (measured 0.1 - 1.3 %), never above 2 %.
  for (const SmoothingScene& scene :
       {open_room_scene(), corridor_turn_scene(), two_boxes_scene()}) {
    SCOPED_TRACE(scene.name);
    const SmoothingProblem p = scene.problem();
    const ParamSet route{{"warm_start", std::string("route")},
                         {"stall_iterations", std::int64_t{30}},
                         {"fallback", false}};
    const SmoothingResult ipopt = smoother_registry().create("ipopt", route)->smooth(p);
    const SmoothingResult nlopt = smoother_registry().create("nlopt")->smooth(p);
    ASSERT_TRUE(ipopt.summary.usable()) << ipopt.summary.brief();
    EXPECT_LT(ipopt.energy_after, ipopt.energy_before);
    EXPECT_LE(ipopt.energy_after, 1.02 * nlopt.energy_after) << ipopt.summary.brief();
    EXPECT_GE(ipopt.energy_after, 0.98 * nlopt.energy_after) << ipopt.summary.brief();
  }
}

TEST(SmootherCrossCheck, ConstrainedNloptVariantsKeepClearanceToo) {
  const SmoothingProblem p = two_boxes_scene().problem();
  for (const char* alg : {"mma", "slsqp"}) {
    SCOPED_TRACE(alg);
    const SmoothingResult r =
        smoother_registry().create("nlopt", ParamSet{{"algorithm", std::string(alg)}})->smooth(p);
    ExpectValidSmoothing(p, r, true);
    EXPECT_EQ(r.summary.backend, "nlopt") << r.summary.brief();
  }
}

TEST(SmootherCrossCheck, ConstrainedBackendsHoldTheContinuousClearanceBound) {
  // The corridor's centre line as the route (0.55 m or more from the walls everywhere) with a
  // clearance bound of 0.45 m: the unconstrained minimum cuts the inner corner to 0.44 m.
  SmoothingProblem p;
  p.eta = corridor_turn_scene().eta;
  p.polyline = resample_polyline(std::vector<Point2>{{0.6, 0.6}, {5.4, 0.6}, {5.4, 5.4}}, 0.1);
  p.tasks = {{p.size() - 1, p.polyline.back(), 0.0}};
  p.clearance = 0.36;
  p.clearance_margin = 0.09;
  p.require_valid();
  const std::vector<double> bound = clearance_bounds(p);
  auto violation = [&](const std::vector<Point2>& path) {
    double worst = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i)
      worst = std::max(worst, bound[i] - p.eta->value(path[i]));
    return worst;
  };
  const SmoothingResult free = NloptSmoother().smooth_unchecked(p);  // bare L-BFGS, unconstrained
  ASSERT_TRUE(free.summary.usable()) << free.summary.brief();
  ASSERT_GT(violation(free.path), 0.003) << "the bound must bind for this test";
  // (NLopt's MMA / SLSQP hold it too but take seconds on 96 samples: covered on a smaller scene.)
  const std::vector<std::pair<std::string, SmoothingResult>> runs{
      {"ipopt", IpoptSmoother().smooth_unchecked(p)},
      {"ipopt from the route",
       IpoptSmoother(
           IpoptSmootherOptions{.stall_iterations = 30, .warm_start = IpoptWarmStart::kRoute})
           .smooth_unchecked(p)},
      {"cholmod", CholmodSmoother().smooth_unchecked(p)}};
  for (const auto& [name, r] : runs) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(r.summary.usable()) << r.summary.brief();
    EXPECT_LT(violation(r.path), 1e-4);
    EXPECT_LT(r.energy_after, r.energy_before);
    // The constrained minimum costs a little more than the unconstrained one.
    EXPECT_GE(r.energy_after, free.energy_after * (1 - 1e-3));
  }
}

// Ipopt's one application serves the whole process (ipopt_smoother.cpp): solves started from
// several threads at once, with two option sets interleaved, each give what the same solve gives
// alone.
TEST(IpoptSmoother, SolvesFromSeveralThreadsAtOnceEqualTheSameSolvesAlone) {
  const SmoothingScene scene = random_room_scene(7, 6, 120);
  const IpoptSmoother polish(IpoptSmootherOptions{.polish = IpoptPolish::kAlways});  // on cholmod
  const IpoptSmoother from_route(
      IpoptSmootherOptions{.stall_iterations = 30, .warm_start = IpoptWarmStart::kRoute});
  std::vector<SmoothingProblem> problems;
  for (std::size_t r = 0; r < scene.robots.size(); ++r) problems.push_back(scene.problem(r));
  const std::size_t n = 2 * problems.size();
  auto solve = [&](std::size_t k) {
    const SmoothingProblem& p = problems[k / 2];
    return (k % 2 ? from_route : polish).smooth_unchecked(p);
  };
  std::vector<SmoothingResult> alone;
  for (std::size_t k = 0; k < n; ++k) alone.push_back(solve(k));
  for (int round = 0; round < 3; ++round) {
    std::vector<SmoothingResult> together(n);
    std::vector<std::thread> threads;
    for (std::size_t k = 0; k < n; ++k) threads.emplace_back([&, k] { together[k] = solve(k); });
    for (std::thread& t : threads) t.join();
    for (std::size_t k = 0; k < n; ++k) {
      SCOPED_TRACE("round " + std::to_string(round) + ", solve " + std::to_string(k));
      ASSERT_TRUE(alone[k].summary.usable()) << alone[k].summary.brief();
      EXPECT_EQ(together[k].summary.iterations, alone[k].summary.iterations);
      EXPECT_EQ(together[k].path, alone[k].path);
    }
  }
}

// With `polish: unfinished` (the default) Ipopt runs only where the cholmod warm start left work;
// a converged warm start within the clearance bounds is returned as the cholmod pass left it.
TEST(IpoptSmoother, PolishesOnlyWhatTheWarmStartLeftUnfinished) {
  for (const SmoothingScene& scene : {open_room_scene(), corridor_turn_scene()}) {
    SCOPED_TRACE(scene.name);
    const SmoothingProblem p = scene.problem();
    const IpoptSmootherOptions defaults;
    const SmoothingResult gn =
        CholmodSmoother(CholmodSmootherOptions{.max_iterations = defaults.cholmod_iterations})
            .smooth_unchecked(p);
    ASSERT_EQ(gn.summary.status, SolveStatus::kSuccess) << gn.summary.brief();
    const std::vector<double> bound = clearance_bounds(p);
    for (std::size_t i = 1; i < gn.path.size(); ++i)
      ASSERT_GE(p.eta->value(gn.path[i]), bound[i] - defaults.accept_tolerance) << i;

    const SmoothingResult kept = IpoptSmoother().smooth_unchecked(p);
    ASSERT_EQ(kept.summary.status, SolveStatus::kSuccess) << kept.summary.brief();
    EXPECT_EQ(kept.summary.iterations, 0) << kept.summary.brief();
    EXPECT_EQ(kept.path, gn.path);

    // Every other way in runs Ipopt: asked to always, a warm start that did not converge, one
    // outside the bounds by more than the tolerance.
    const std::vector<std::pair<std::string, IpoptSmootherOptions>> polished{
        {"always", {.polish = IpoptPolish::kAlways}},
        {"unconverged", {.cholmod_iterations = 1}},
        {"outside the tolerance", {.accept_tolerance = -1.0}}};
    for (const auto& [name, o] : polished) {
      SCOPED_TRACE(name);
      const SmoothingResult r = IpoptSmoother(o).smooth_unchecked(p);
      ASSERT_TRUE(r.summary.usable()) << r.summary.brief();
      EXPECT_GE(r.summary.iterations, 1) << r.summary.brief();
      EXPECT_LT(r.energy_after, r.energy_before);
    }
  }
}

// ---- safety and fallback --------------------------------------------------------------------

// Test doubles: back-ends whose proper part misbehaves in one way each, under a chosen name.
class StubSmoother : public Smoother {
 public:
  explicit StubSmoother(std::string name) : name_(std::move(name)) {}
  std::string_view name() const override { return name_; }

 private:
  std::string name_;
};

class FailingSmoother final : public StubSmoother {
 public:
  using StubSmoother::StubSmoother;

 protected:
  SmoothingResult solve(const SmoothingProblem&) const override {
    SmoothingResult r;
    r.summary = SolveSummary::failure("failing", SolveStatus::kFailed, "numerical breakdown");
    return r;
  }
};

class ThrowingSmoother final : public StubSmoother {
 public:
  using StubSmoother::StubSmoother;

 protected:
  SmoothingResult solve(const SmoothingProblem&) const override {
    throw std::runtime_error("boom");
  }
};

// Claims success but returns one sample too few.
class ShortSmoother final : public StubSmoother {
 public:
  using StubSmoother::StubSmoother;

 protected:
  SmoothingResult solve(const SmoothingProblem& p) const override {
    SmoothingResult r;
    r.path.assign(p.polyline.begin(), p.polyline.end() - 1);
    r.summary = SolveSummary::success("short");
    return r;
  }
};

// The raw route with its samples slid alternately 3 cm forwards and backwards along it: about as
// safe as the route (it stays on or next to it) but with a clearly higher energy (uneven spacing).
class WorseSmoother final : public StubSmoother {
 public:
  using StubSmoother::StubSmoother;

 protected:
  SmoothingResult solve(const SmoothingProblem& p) const override {
    SmoothingResult r;
    r.path = p.polyline;
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
      const Point2 towards = (i % 2 == 0 ? p.polyline[i + 1] : p.polyline[i - 1]) - p.polyline[i];
      if (towards.norm() > 0.05) r.path[i] += towards * (0.03 / towards.norm());
    }
    r.summary = SolveSummary::success("worse");
    return r;
  }
};

// A back-end that always works: the raw route (like `none`), under a chosen name.
class RawSmoother final : public StubSmoother {
 public:
  using StubSmoother::StubSmoother;

 protected:
  SmoothingResult solve(const SmoothingProblem& p) const override {
    SmoothingResult r;
    r.path = p.polyline;
    r.summary = SolveSummary::success("raw");
    return r;
  }
};

TEST(SmootherChecks, FallsBackAndRecordsIt) {
  const SmoothingProblem p = corridor_turn_scene().problem();
  FailingSmoother chosen("ipopt");
  std::vector<std::unique_ptr<Smoother>> chain;
  chain.push_back(std::make_unique<ThrowingSmoother>("thrower"));
  chain.push_back(smoother_registry().create("cholmod", ParamSet{{"fallback", false}}));
  chain.push_back(std::make_unique<NoneSmoother>());
  chosen.set_fallbacks(std::move(chain));
  const SmoothingResult r = chosen.smooth(p);
  ExpectValidSmoothing(p, r, true);
  EXPECT_EQ(r.summary.backend, "cholmod");
  EXPECT_EQ(r.summary.fallback_from, "ipopt");
  EXPECT_NE(r.summary.message.find("numerical breakdown"), std::string::npos) << r.summary.message;
  EXPECT_NE(r.summary.message.find("thrower: threw: boom"), std::string::npos) << r.summary.message;
}

TEST(SmootherChecks, WithoutFallbackAFailureReturnsTheSafeRawRoute) {
  const SmoothingProblem p = corridor_turn_scene().problem();
  const SmoothingResult r = FailingSmoother("ipopt").smooth(p);
  EXPECT_EQ(r.summary.status, SolveStatus::kFailed);
  EXPECT_EQ(r.summary.backend, "ipopt");
  EXPECT_TRUE(r.summary.fallback_from.empty());
  EXPECT_EQ(r.path, p.polyline);
  EXPECT_TRUE(test::StrictlyClear(p, r.path));
}

TEST(SmootherChecks, AWrongSampleCountIsNotUsable) {
  const SmoothingProblem p = corridor_turn_scene().problem();
  const SmoothingResult r = ShortSmoother("short").smooth(p);
  EXPECT_EQ(r.summary.status, SolveStatus::kFailed);
  EXPECT_NE(r.summary.message.find("short: returned"), std::string::npos) << r.summary.message;
  EXPECT_EQ(r.path, p.polyline);
}

TEST(SmootherChecks, RepairsAPathThatEntersTooCloseCells) {
  // With a clearance larger than any eta only the raw route's own cells are allowed: whatever the
  // smoothed path does beyond them must be pulled back.
  SmoothingProblem p = two_boxes_scene().problem();
  p.clearance = 10.0;
  p.clearance_margin = 0.0;
  CholmodSmootherOptions unprojected;
  unprojected.project = false;
  CholmodSmoother cholmod(unprojected);
  cholmod.set_yaw_interpolation(YawInterpolation::kLinear);
  const SmoothingResult unrepaired = cholmod.smooth_unchecked(p);  // the back-end alone
  const ClearanceChecker checker(*p.eta, p.clearance, p.polyline);
  ASSERT_FALSE(checker.path_allowed(unrepaired.path)) << "the scene must make the smoother cut in";
  const SmoothingResult r = cholmod.smooth(p);
  ASSERT_TRUE(r.summary.usable()) << r.summary.brief();
  EXPECT_EQ(r.summary.backend, "cholmod");
  EXPECT_GT(r.repaired_samples, 0u);
  EXPECT_TRUE(checker.path_allowed(r.path));
  EXPECT_LT(r.energy_after, r.energy_before);
}

TEST(SmootherChecks, AnInvalidProblemStopsTheChain) {
  SmoothingProblem p = corridor_turn_scene().problem();
  p.speed = -1.0;
  RawSmoother chosen("first");
  std::vector<std::unique_ptr<Smoother>> chain;
  chain.push_back(std::make_unique<RawSmoother>("second"));
  chosen.set_fallbacks(std::move(chain));
  const SmoothingResult r = chosen.smooth(p);
  EXPECT_EQ(r.summary.status, SolveStatus::kInvalidInput);
  EXPECT_EQ(r.summary.backend, "first");
  EXPECT_NE(r.summary.message.find("speed"), std::string::npos) << r.summary.message;
}

// The chains declared in register_smoothers.cpp, switched by each back-end's `fallback` parameter:
// a registered smoother is created with them, and they are the ones the smoother falls back to.
TEST(SmootherRegistry, DeclaresTodaysFallbackChains) {
  const auto& reg = smoother_registry();
  EXPECT_EQ(reg.fallbacks("ipopt").backends, (std::vector<std::string>{"cholmod", "none"}));
  EXPECT_EQ(reg.fallbacks("nlopt").backends, (std::vector<std::string>{"cholmod", "none"}));
  EXPECT_EQ(reg.fallbacks("cholmod").backends, (std::vector<std::string>{"none"}));
  EXPECT_TRUE(reg.fallbacks("none").backends.empty());
  for (const char* name : {"ipopt", "nlopt", "cholmod"})
    EXPECT_EQ(reg.fallbacks(name).switch_param, "fallback") << name;
}

TEST(SmootherRegistry, AFailingRegisteredBackendFallsBackAlongItsDeclaredChain) {
  // A local registry with the real chain shape: a chosen back-end that fails, declared to fall
  // back to cholmod, then none. With `fallback: false` the chain is off.
  Registry<Smoother> reg("smoother", "test");
  const BackendInfo failing{
      "failing", "fails", {ParamSpec::boolean("fallback", true, "fall back on failure")}};
  reg.add(
      failing, [](const ParamSet&) { return std::make_unique<FailingSmoother>("failing"); },
      FallbackChain{{"cholmod", "none"}, "fallback"});
  reg.add({"cholmod", "", {}}, [](const ParamSet&) { return std::make_unique<CholmodSmoother>(); });
  reg.add({"none", "", {}}, [](const ParamSet&) { return std::make_unique<NoneSmoother>(); });
  const SmoothingProblem p = corridor_turn_scene().problem();
  for (bool with_create_with_fallbacks : {false, true}) {
    const auto s =
        with_create_with_fallbacks ? reg.create_with_fallbacks("failing") : reg.create("failing");
    const SmoothingResult r = s->smooth(p);
    ExpectValidSmoothing(p, r, true);
    EXPECT_EQ(r.summary.backend, "cholmod");
    EXPECT_EQ(r.summary.fallback_from, "failing");
    EXPECT_EQ(r.summary.message.rfind("fallback after failing: failed", 0), 0u)
        << r.summary.message;
  }
  const SmoothingResult off = reg.create("failing", ParamSet{{"fallback", false}})->smooth(p);
  EXPECT_EQ(off.summary.status, SolveStatus::kFailed);
  EXPECT_TRUE(off.summary.fallback_from.empty());
  EXPECT_EQ(off.path, p.polyline);
}

TEST_P(SmootherContract, StaysOutOfUntraversableCellsEvenFarFromObstacles) {
  // Mark the upper half of the gap between the boxes as not traversable (as unknown space would
  // be): eta there is large, so only the mask keeps the smoothed path out.
  const SmoothingScene scene = two_boxes_scene();
  SmoothingProblem p = scene.problem();
  auto mask = std::make_shared<TraversableGrid>(*p.traversable);
  const GridGeometry& g = mask->geometry();
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const Point2 c = g.cell_center({x, y});
      if (c.x > 2.5 && c.x < 3.5 && c.y > 1.95) (*mask)[Cell{x, y}] = 0;
    }
  }
  const SmoothingResult unmasked = make()->smooth(p);
  p.traversable = mask;
  if (optimises()) {
    ASSERT_FALSE(test::StrictlyClear(p, unmasked.path)) << "the scene must tempt the smoother";
  }
  const SmoothingResult r = make()->smooth(p);
  ASSERT_TRUE(r.summary.usable()) << r.summary.brief();
  const ClearanceChecker checker(*p.eta, p.clearance, p.polyline, p.traversable.get());
  EXPECT_TRUE(checker.path_allowed(r.path));
  EXPECT_TRUE(test::StrictlyClear(p, r.path));  // the raw route avoids the marked cells here
  EXPECT_LE(r.energy_after, r.energy_before);
}

TEST(SmootherChecks, AResultWorseThanTheRouteFallsBack) {
  const SmoothingProblem p = corridor_turn_scene().problem();
  WorseSmoother worse("worse");
  std::vector<std::unique_ptr<Smoother>> chain;
  chain.push_back(std::make_unique<NoneSmoother>());
  worse.set_fallbacks(std::move(chain));
  const SmoothingResult r = worse.smooth(p);
  ExpectValidSmoothing(p, r, false);
  EXPECT_EQ(r.summary.backend, "none");
  EXPECT_EQ(r.summary.fallback_from, "worse");
  EXPECT_NE(r.summary.message.find("raised the energy"), std::string::npos) << r.summary.message;
}

TEST(SmootherChecks, IpoptWithACapOfOneIterationStillReturnsASafePath) {
  const SmoothingProblem p = two_boxes_scene().problem();
  const SmoothingResult r =
      smoother_registry().create("ipopt", ParamSet{{"max_iterations", std::int64_t{1}}})->smooth(p);
  ASSERT_TRUE(r.summary.usable()) << r.summary.brief();
  EXPECT_LE(r.energy_after, r.energy_before);
  EXPECT_TRUE(test::StrictlyClear(p, r.path)) << r.summary.brief();
}

}  // namespace
}  // namespace omtscan
