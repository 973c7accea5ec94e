// The reactive safety layer's rule (scanner/loop/safety_layer.hpp), shared by the simulator's team
// and the ROS tracker: who holds for whom, the slow band, deadlock detection, contacts.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "scanner/loop/safety_layer.hpp"

namespace omtscan {
namespace {

SafetyOptions opts() {
  SafetyOptions o;
  o.radius = 0.18;
  o.stop_gap = 0.1;  // stop distance 0.46 m
  o.slow_gap = 0.4;
  o.deadlock_s = 1.0;
  return o;
}

const SafetyLayer::Clearance kNoPath = [](std::size_t, Point2, double) {
  return std::numeric_limits<double>::infinity();
};

TEST(SafetyLayer, ValidateNamesTheViolatedConstraint) {
  SafetyOptions o = opts();
  o.stop_gap = -0.1;
  EXPECT_THROW(
      {
        try {
          o.validate();
        } catch (const InvalidArgument& e) {
          EXPECT_NE(std::string(e.what()).find("stop_gap"), std::string::npos);
          throw;
        }
      },
      InvalidArgument);
  o = opts();
  o.min_speed_scale = 0.0;
  EXPECT_THROW(SafetyLayer(2, o), InvalidArgument);
}

TEST(SafetyLayer, HeadOnBothHoldAndAreReportedAfterDeadlockS) {
  SafetyLayer l(2, opts());
  l.set(0, {{0.0, 0.0}, Point2{1.0, 0.0}});
  l.set(1, {{0.4, 0.0}, Point2{-1.0, 0.0}});
  // Robot 0's path runs through robot 1: it cannot go first.
  const auto through = [](std::size_t, Point2 p, double) { return distance(p, {0.4, 0.0}); };
  l.decide_all(through);
  EXPECT_EQ(l.blocker(0), 1);
  EXPECT_EQ(l.blocker(1), 0);
  EXPECT_EQ(l.speed_scale(0), 0.0);
  int reported = 0;
  for (int k = 0; k < 25; ++k) reported += l.account(0, 0.05) ? 1 : 0;  // 1.25 s
  EXPECT_EQ(reported, 1);
  EXPECT_NEAR(l.wait_s(0), 1.25, 1e-9);
}

TEST(SafetyLayer, AtACrossingTheLowerIdGoesWhenItsWayIsClear) {
  SafetyLayer l(2, opts());
  l.set(0, {{-0.3, 0.0}, Point2{1.0, 0.0}});
  l.set(1, {{0.0, -0.3}, Point2{0.0, 1.0}});
  l.decide_all(kNoPath);  // robot 0's way keeps clear of robot 1
  EXPECT_EQ(l.blocker(0), -1);
  EXPECT_EQ(l.blocker(1), 0);
  // Robot 1 waits for a robot on the move: no deadlock however long.
  for (int k = 0; k < 100; ++k) EXPECT_FALSE(l.account(1, 0.05));
}

TEST(SafetyLayer, BehindBesideFarOrUnknownTeammatesDoNotHold) {
  SafetyLayer l(5, opts());
  l.set(0, {{-0.3, 0.0}, Point2{1.0, 0.0}});
  l.set(1, {{-0.8, 0.0}, std::nullopt});   // behind
  l.set(2, {{2.0, 0.0}, std::nullopt});    // far ahead
  l.set(3, {{-0.3, 0.45}, std::nullopt});  // beside, 0.45 m off the heading
  // Robot 4 was never set (no pose yet): unseen, though its default place (0, 0) is 0.3 m ahead.
  EXPECT_EQ(l.decide(0, kNoPath), -1);
  EXPECT_EQ(l.speed_scale(0), 1.0);
  EXPECT_EQ(l.touching(0, 0.05), -1);
  // Once known there, it holds robot 0 and touches it.
  l.set(4, {{0.0, 0.0}, std::nullopt});
  EXPECT_EQ(l.decide(0, kNoPath), 4);
  EXPECT_EQ(l.touching(0, 0.05), 4);
}

// A robot 0.45 m from a parked teammate (inside the 0.46 m stop distance: a start cluster) is
// held only by moves that would bring the discs together; it leaves sideways (the grd deadlock
// loop of session 10: every move that was not straight away counted as in the way).
TEST(SafetyLayer, ARobotInsideTheStopDistanceStillLeavesAlongsideItsTeammate) {
  SafetyLayer l(2, opts());
  const auto heading = [&](double deg) {
    const double a = deg * 3.141592653589793 / 180.0;
    l.set(0, {{0.0, 0.0}, Point2{std::cos(a), std::sin(a)}});
    return l.decide(0, kNoPath);
  };
  l.set(1, {{0.0, 0.45}, std::nullopt});  // parked 0.45 m off, along +y
  EXPECT_EQ(heading(0.0), -1);            // alongside: the discs stay 0.45 m apart
  EXPECT_EQ(heading(5.0), -1);            // closest approach 0.448 m
  EXPECT_EQ(heading(-60.0), -1);          // away
  EXPECT_EQ(heading(30.0), 1);            // closest approach 0.39 m: into the corridor
  EXPECT_EQ(heading(90.0), 1);            // straight at it
  // Closer than the corridor's half-width (0.41 m): it may still go alongside, closing in by
  // at most a few millimetres, but not at an angle that closes the gap.
  l.set(1, {{0.0, 0.39}, std::nullopt});
  EXPECT_EQ(heading(0.0), -1);
  EXPECT_EQ(heading(15.0), 1);  // closest approach 0.377 m
  // Almost touching: only away or exactly alongside.
  l.set(1, {{0.0, 0.37}, std::nullopt});
  EXPECT_EQ(heading(3.0), 1);
  EXPECT_EQ(heading(-3.0), -1);
  // The slow band ignores a teammate beside the corridor too.
  l.set(1, {{0.3, 0.6}, std::nullopt});
  EXPECT_EQ(heading(0.0), -1);
  EXPECT_EQ(l.speed_scale(0), 1.0);
}

TEST(SafetyLayer, TheSlowBandScalesTheSpeedDownToTheStopDistance) {
  SafetyLayer l(2, opts());
  double last = 1.0;
  for (double d = 1.0; d > 0.47; d -= 0.05) {
    l.set(0, {{0.0, 0.0}, Point2{1.0, 0.0}});
    l.set(1, {{d, 0.0}, std::nullopt});
    ASSERT_EQ(l.decide(0, kNoPath), -1) << d;
    const double s = l.speed_scale(0);
    EXPECT_LE(s, last + 1e-12) << d;
    EXPECT_GE(s, opts().min_speed_scale);
    last = s;
  }
  EXPECT_LT(last, 0.3);
  l.set(1, {{0.45, 0.0}, std::nullopt});
  EXPECT_EQ(l.decide(0, kNoPath), 1);
  EXPECT_EQ(l.speed_scale(0), 0.0);
}

TEST(SafetyLayer, TouchingFindsADiscWithinSlack) {
  SafetyLayer l(2, opts());
  l.set(0, {{0.0, 0.0}, std::nullopt});
  l.set(1, {{0.40, 0.0}, std::nullopt});
  EXPECT_EQ(l.touching(0, 0.05), 1);
  EXPECT_EQ(l.touching(0, 0.01), -1);
}

}  // namespace
}  // namespace omtscan
