#include <gtest/gtest.h>

#include <vector>

#include "core/geometry.hpp"

namespace omtscan {
namespace {

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);   // pi stays pi
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);  // -pi maps to pi: the interval is (-pi, pi]
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(kPi + 0.1), -kPi + 0.1, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi - 0.1), kPi - 0.1, 1e-12);
  EXPECT_NEAR(wrap_angle(10 * kTwoPi + 0.3), 0.3, 1e-9);
  for (double a = -50.0; a < 50.0; a += 0.37) {
    const double w = wrap_angle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-9);
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-9);
  }
}

TEST(AngleDiff, TakesTheShortWayAcrossPi) {
  EXPECT_NEAR(angle_diff(-kPi + 0.1, kPi - 0.1), 0.2, 1e-12);
  EXPECT_NEAR(angle_diff(kPi - 0.1, -kPi + 0.1), -0.2, 1e-12);
}

TEST(UnwrapAngles, RemovesJumpsAcrossPlusMinusPi) {
  const std::vector<double> wrapped{3.0, -3.0, -2.5, 2.9, 0.0};
  const std::vector<double> u = unwrap_angles(wrapped);
  ASSERT_EQ(u.size(), wrapped.size());
  EXPECT_DOUBLE_EQ(u[0], 3.0);
  for (std::size_t i = 1; i < u.size(); ++i) {
    EXPECT_LE(std::abs(u[i] - u[i - 1]), kPi + 1e-12);
    EXPECT_NEAR(wrap_angle(u[i]), wrap_angle(wrapped[i]), 1e-12);
  }
  EXPECT_NEAR(u[1], -3.0 + kTwoPi, 1e-12);
}

TEST(UnwrapAngles, FollowsSeveralFullTurns) {
  std::vector<double> wrapped;
  for (int i = 0; i <= 100; ++i) wrapped.push_back(wrap_angle(0.3 * i));  // 30 rad: ~4.8 turns
  const std::vector<double> u = unwrap_angles(wrapped);
  for (int i = 0; i <= 100; ++i) EXPECT_NEAR(u[i], 0.3 * i, 1e-9);
  EXPECT_TRUE(unwrap_angles(std::vector<double>{}).empty());
}

TEST(Pose2, CompositionMatchesPointTransforms) {
  const Pose2 a{1.0, 2.0, 0.5}, b{-0.3, 0.7, 2.9};
  const Point2 p{0.25, -1.5};
  const Point2 direct = (a * b).transform(p);
  const Point2 chained = a.transform(b.transform(p));
  EXPECT_NEAR(direct.x, chained.x, 1e-12);
  EXPECT_NEAR(direct.y, chained.y, 1e-12);
  EXPECT_NEAR((a * b).theta, wrap_angle(0.5 + 2.9), 1e-12);
}

TEST(Pose2, InverseUndoes) {
  const Pose2 a{1.0, -2.0, 3.0};
  const Pose2 id = a * a.inverse();
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.y, 0.0, 1e-12);
  EXPECT_NEAR(id.theta, 0.0, 1e-12);
  const Point2 w{4.0, 5.0};
  const Point2 back = a.transform(a.inverse_transform(w));
  EXPECT_NEAR(back.x, w.x, 1e-12);
  EXPECT_NEAR(back.y, w.y, 1e-12);
}

TEST(Pose2, QuarterTurnRotatesAxes) {
  const Pose2 a{0.0, 0.0, kPi / 2};
  const Point2 p = a.transform({1.0, 0.0});
  EXPECT_NEAR(p.x, 0.0, 1e-12);
  EXPECT_NEAR(p.y, 1.0, 1e-12);
  EXPECT_NEAR(a.heading().y, 1.0, 1e-12);
}

TEST(Point2, Arithmetic) {
  const Point2 a{3, 4};
  EXPECT_DOUBLE_EQ(a.norm(), 5.0);
  EXPECT_DOUBLE_EQ(a.dot({1, 0}), 3.0);
  EXPECT_DOUBLE_EQ(a.cross({1, 0}), -4.0);
  EXPECT_DOUBLE_EQ(distance({0, 0}, a), 5.0);
  EXPECT_EQ((a + Point2{1, 1}), (Point2{4, 5}));
}

}  // namespace
}  // namespace omtscan
