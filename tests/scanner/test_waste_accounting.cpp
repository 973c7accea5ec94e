// The waste accounting (scanner/loop/waste_accounting.hpp) on a scripted record: two robots, two
// intervals, a view taken, one abandoned, a move out of the way and a return over a teammate's
// floor; every metre lands in exactly one bucket.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scanner/loop/waste_accounting.hpp"

namespace omtscan {
namespace {

constexpr double kStep = 0.5;   // s between samples
constexpr double kSpeed = 0.2;  // m/s

// Robot `robot` from `from` to `to` in a straight line over [t0, t1] (samples every kStep s after
// t0), or standing at `from` when the two are equal.
void drive(EpisodeResult& r, int robot, Point2 from, Point2 to, double t0, double t1) {
  const int steps = static_cast<int>(std::lround((t1 - t0) / kStep));
  for (int k = 1; k <= steps; ++k) {
    const double f = static_cast<double>(k) / steps;
    const Point2 p = from + (to - from) * f;
    r.driven.push_back({t0 + k * kStep, robot, p.x, p.y, 0.0});
  }
}

EpisodeResult scripted() {
  EpisodeResult r;
  r.driven.push_back({0.0, 0, 0.0, 0.0, 0.0});
  r.driven.push_back({0.0, 1, 0.0, 0.1, 0.0});
  IntervalRecord a;
  a.index = 0;
  a.t_start = 0.0;
  a.t_end = 10.0;
  a.robots = {{0, {0.0, 0.0, 0.0}, kSpeed}, {1, {0.0, 0.1, 0.0}, kSpeed}};
  // Robot 0 is sent to (1, 0) and (3, 0); the interval ends at (2, 0): one taken, one abandoned.
  a.routes.push_back({0, 3.0, {{1.0, 0.0, 0.0}, {3.0, 0.0, 0.0}}});
  IntervalRecord b;
  b.index = 1;
  b.t_start = 10.0;
  b.t_end = 20.0;
  b.robots = {{0, {2.0, 0.0, 0.0}, kSpeed}, {1, {0.0, 0.1, 0.0}, kSpeed}};
  b.routes.push_back({0, 1.0, {}});                 // out of the way: no view
  b.routes.push_back({1, 2.0, {{2.0, 0.1, 0.0}}});  // over robot 0's floor of 10 s before
  r.intervals = {a, b};
  // Interleaved in time, as the loop records them.
  EpisodeResult r0 = r, r1 = r;
  r0.driven.clear();
  r1.driven.clear();
  drive(r0, 0, {0.0, 0.0}, {2.0, 0.0}, 0.0, 10.0);
  drive(r1, 1, {0.0, 0.1}, {0.0, 0.1}, 0.0, 10.0);  // idle
  drive(r0, 0, {2.0, 0.0}, {2.0, 1.0}, 10.0, 15.0);
  drive(r0, 0, {2.0, 1.0}, {2.0, 1.0}, 15.0, 20.0);  // done early: idle
  drive(r1, 1, {0.0, 0.1}, {2.0, 0.1}, 10.0, 20.0);
  std::vector<PathSample> all = r0.driven;
  all.insert(all.end(), r1.driven.begin(), r1.driven.end());
  std::stable_sort(all.begin(), all.end(),
                   [](const PathSample& x, const PathSample& y) { return x.t < y.t; });
  r.driven.insert(r.driven.end(), all.begin(), all.end());
  return r;
}

WasteOptions waste_opts() {
  WasteOptions o;
  o.revisit_after_s = 5.0;
  return o;
}

TEST(WasteAccounting, EveryMetreLandsInOneBucket) {
  const EpisodeResult r = scripted();
  const WasteReport w = account_waste(r, 2, {{10.0, 40.0}, {20.0, 80.0}}, waste_opts());
  ASSERT_EQ(w.robots.size(), 2u);
  const WasteTotals& r0 = w.robots[0];
  EXPECT_NEAR(r0.driven_m, 3.0, 1e-9);
  EXPECT_NEAR(r0.taken_m, 1.0, 1e-9);      // to (1, 0)
  EXPECT_NEAR(r0.abandoned_m, 1.0, 1e-9);  // towards (3, 0)
  EXPECT_NEAR(r0.other_m, 1.0, 1e-9);      // out of the way
  EXPECT_NEAR(r0.revisit_m, 0.0, 1e-9);
  EXPECT_EQ(r0.views_planned, 2);
  EXPECT_EQ(r0.views_taken, 1);
  EXPECT_EQ(r0.views_abandoned, 1);
  EXPECT_NEAR(r0.idle_s, 5.0, 1e-9);
  const WasteTotals& r1 = w.robots[1];
  EXPECT_NEAR(r1.driven_m, 2.0, 1e-9);
  EXPECT_NEAR(r1.revisit_m, 2.0, 1e-9);  // robot 0 drove there 10 s before
  EXPECT_NEAR(r1.taken_m, 0.0, 1e-9);
  EXPECT_EQ(r1.views_taken, 1);
  EXPECT_NEAR(r1.idle_s, 10.0, 1e-9);
  const WasteTotals& t = w.total;
  EXPECT_NEAR(t.driven_m, t.taken_m + t.abandoned_m + t.revisit_m + t.other_m, 1e-9);
  EXPECT_NEAR(t.driven_m, 5.0, 1e-9);
  EXPECT_NEAR(t.planned_m, 6.0, 1e-9);
  // Rows: every active robot in every interval.
  ASSERT_EQ(w.intervals.size(), 4u);
  EXPECT_EQ(w.intervals[0].robot, 0);
  EXPECT_NEAR(w.intervals[0].driven_m, 2.0, 1e-9);
  EXPECT_NEAR(w.intervals[0].planned_m, 3.0, 1e-9);
  EXPECT_NEAR(w.intervals[1].idle_s, 10.0, 1e-9);
  EXPECT_EQ(w.intervals[1].views_planned, 0);
  EXPECT_NEAR(w.intervals[2].driven_m, 1.0, 1e-9);
  EXPECT_NEAR(w.intervals[3].driven_m, 2.0, 1e-9);
  // The curve: 2 m by the first point (half the final completeness), 5 m by the last.
  ASSERT_EQ(w.curve.size(), 3u);
  EXPECT_NEAR(w.curve[1].metres, 2.0, 1e-9);
  EXPECT_NEAR(w.curve[1].share, 0.5, 1e-9);
  EXPECT_NEAR(w.curve[2].metres, 5.0, 1e-9);
  EXPECT_NEAR(w.curve[2].share, 1.0, 1e-9);
}

TEST(WasteAccounting, AReturnIsOnlyAReturnAfterRevisitAfterS) {
  const EpisodeResult r = scripted();
  WasteOptions o = waste_opts();
  o.revisit_after_s = 15.0;  // robot 1 follows robot 0 by 10 s: new floor to it now
  const WasteReport w = account_waste(r, 2, {}, o);
  EXPECT_NEAR(w.robots[1].revisit_m, 0.0, 1e-9);
  EXPECT_NEAR(w.robots[1].taken_m, 2.0, 1e-9);
  EXPECT_TRUE(w.curve.empty());
}

// Asynchronous replanning: a robot keeps the rest of its plan into the next interval (a carried
// route); the view it takes there counts as taken where it was handed out, not twice.
TEST(WasteAccounting, AViewTakenAfterItsRouteWasCarriedOverIsTakenOnce) {
  EpisodeResult r;
  r.driven.push_back({0.0, 0, 0.0, 0.0, 0.0});
  drive(r, 0, {0.0, 0.0}, {3.0, 0.0}, 0.0, 15.0);
  IntervalRecord a;
  a.index = 0;
  a.t_start = 0.0;
  a.t_end = 10.0;
  a.robots = {{0, {0.0, 0.0, 0.0}, kSpeed}};
  a.routes.push_back({0, 3.0, {{1.0, 0.0, 0.0}, {3.0, 0.0, 0.0}}});
  IntervalRecord b = a;
  b.index = 1;
  b.t_start = 10.0;
  b.t_end = 15.0;
  b.routes = {{0, 1.0, {{3.0, 0.0, 0.0}}, true}};
  r.intervals = {a, b};
  const WasteReport w = account_waste(r, 1, {}, waste_opts());
  EXPECT_EQ(w.total.views_planned, 2);
  EXPECT_EQ(w.total.views_taken, 2);
  EXPECT_EQ(w.total.views_abandoned, 0);
  EXPECT_NEAR(w.total.taken_m, 3.0, 1e-9);
  EXPECT_NEAR(w.total.planned_m, 3.0, 1e-9);  // the carried rest is not planned again
  ASSERT_EQ(w.intervals.size(), 2u);
  EXPECT_EQ(w.intervals[0].views_taken, 2);
  EXPECT_EQ(w.intervals[1].views_planned, 0);
}

// One robot drives to (2, 0) for a view and back to (0, 0) for another, whose target was handed
// out first in the second interval (found later) or, when `known`, already in the first interval
// to an idle teammate (known when the floor was first driven).
EpisodeResult there_and_back(bool known) {
  EpisodeResult r;
  r.driven.push_back({0.0, 0, 0.0, 0.0, 0.0});
  r.driven.push_back({0.0, 1, 5.0, 5.0, 0.0});
  drive(r, 0, {0.0, 0.0}, {2.0, 0.0}, 0.0, 10.0);
  drive(r, 0, {2.0, 0.0}, {0.0, 0.0}, 10.0, 20.0);
  std::stable_sort(r.driven.begin(), r.driven.end(),
                   [](const PathSample& x, const PathSample& y) { return x.t < y.t; });
  const auto handed = [&](int interval, int robot, Pose2 view, Vec3 target) {
    TaskView tv;
    tv.view = view;
    tv.target = target;
    r.dispatched.push_back({interval, robot, tv});
  };
  IntervalRecord a;
  a.index = 0;
  a.t_start = 0.0;
  a.t_end = 10.0;
  a.robots = {{0, {0.0, 0.0, 0.0}, kSpeed}, {1, {5.0, 5.0, 0.0}, kSpeed}};
  a.routes.push_back({0, 2.0, {{2.0, 0.0, 0.0}}});
  handed(0, 0, {2.0, 0.0, 0.0}, {2.5, 0.0, 0.5});
  if (known) {  // the same target, from another pose, to the teammate (which never goes)
    a.routes.push_back({1, 6.0, {{0.0, 1.0, -1.5}}});
    handed(0, 1, {0.0, 1.0, -1.5}, {-0.4, 0.1, 0.5});
  }
  IntervalRecord b = a;
  b.index = 1;
  b.t_start = 10.0;
  b.t_end = 20.0;
  b.robots = {{0, {2.0, 0.0, 0.0}, kSpeed}, {1, {5.0, 5.0, 0.0}, kSpeed}};
  b.routes = {{0, 2.0, {{0.0, 0.0, kPi}}}};
  handed(1, 0, {0.0, 0.0, kPi}, {-0.5, 0.0, 0.5});
  r.intervals = {a, b};
  return r;
}

TEST(WasteAccounting, AReturnIsSplitByWhenItsViewWasFirstHandedOut) {
  for (const bool known : {false, true}) {
    SCOPED_TRACE(known ? "known when the floor was driven" : "found later");
    const WasteReport w = account_waste(there_and_back(known), 2, {}, waste_opts());
    const WasteTotals& t = w.robots[0];
    EXPECT_NEAR(t.driven_m, 4.0, 1e-9);
    // Floor first driven more than 5 s before: x < 1.5 m on the way back (cells of 0.3 m).
    EXPECT_GT(t.revisit_m, 1.0);
    EXPECT_LT(t.revisit_m, 1.8);
    EXPECT_NEAR(t.revisit_found_later_m + t.revisit_known_m, t.revisit_m, 1e-9);
    EXPECT_NEAR(known ? t.revisit_known_m : t.revisit_found_later_m, t.revisit_m, 1e-9);
    EXPECT_NEAR(w.total.revisit_known_m, t.revisit_known_m, 1e-9);
  }
  // A target farther than same_target_m from the one handed out before is another view.
  WasteOptions o = waste_opts();
  o.same_target_m = 0.05;
  const WasteReport w = account_waste(there_and_back(true), 2, {}, o);
  EXPECT_NEAR(w.robots[0].revisit_found_later_m, w.robots[0].revisit_m, 1e-9);
}

TEST(WasteAccounting, BadOptionsNameTheField) {
  WasteOptions o;
  o.cell_m = 0.0;
  EXPECT_NE(o.validate().find("cell_m"), std::string::npos);
  EXPECT_THROW(account_waste(EpisodeResult{}, 1, {}, o), InvalidArgument);
  o = WasteOptions{};
  o.same_target_m = -1.0;
  EXPECT_NE(o.validate().find("same_target_m"), std::string::npos);
}

}  // namespace
}  // namespace omtscan
