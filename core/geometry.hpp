// Planar geometry vocabulary: points, SE(2) poses (views), angle wrapping and unwrapping.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <vector>

namespace omtscan {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct Point2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Point2 operator+(Point2 o) const { return {x + o.x, y + o.y}; }
  constexpr Point2 operator-(Point2 o) const { return {x - o.x, y - o.y}; }
  constexpr Point2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Point2 operator/(double s) const { return {x / s, y / s}; }
  constexpr Point2& operator+=(Point2 o) {
    x += o.x;
    y += o.y;
    return *this;
  }
  constexpr Point2& operator-=(Point2 o) {
    x -= o.x;
    y -= o.y;
    return *this;
  }
  constexpr bool operator==(const Point2&) const = default;

  constexpr double dot(Point2 o) const { return x * o.x + y * o.y; }
  constexpr double cross(Point2 o) const { return x * o.y - y * o.x; }
  constexpr double squared_norm() const { return x * x + y * y; }
  // sqrt of the square, not std::hypot: metre-scale values neither overflow nor underflow, and
  // hypot was 3 % of an episode.
  double norm() const { return std::sqrt(x * x + y * y); }
};

constexpr Point2 operator*(double s, Point2 p) {
  return p * s;
}
inline double distance(Point2 a, Point2 b) {
  return (a - b).norm();
}
constexpr double squared_distance(Point2 a, Point2 b) {
  return (a - b).squared_norm();
}
/// The point of the segment a-b nearest to p (a when a == b).
inline Point2 closest_point_on_segment(Point2 p, Point2 a, Point2 b) {
  const Point2 ab = b - a;
  const double len2 = ab.squared_norm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + ab * s;
}
/// Distance from p to the segment a-b.
inline double distance_to_segment(Point2 p, Point2 a, Point2 b) {
  return distance(p, closest_point_on_segment(p, a, b));
}

/// Wraps an angle to (-pi, pi].
double wrap_angle(double a);

/// Signed smallest rotation from a to b, in (-pi, pi].
inline double angle_diff(double to, double from) {
  return wrap_angle(to - from);
}

/// Unwraps a sequence of angles so consecutive values differ by at most pi (like numpy.unwrap).
/// The first value is kept as given.
std::vector<double> unwrap_angles(std::span<const double> angles);

/// A planar pose in SE(2): a view (x, y, theta) of a robot camera.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  constexpr Point2 position() const { return {x, y}; }
  Point2 heading() const { return {std::cos(theta), std::sin(theta)}; }

  /// Composition this * other (other expressed in this pose's frame).
  Pose2 compose(const Pose2& other) const;
  Pose2 inverse() const;
  /// Maps a point from this pose's frame to the world frame.
  Point2 transform(Point2 local) const;
  /// Maps a world point into this pose's frame.
  Point2 inverse_transform(Point2 world) const;

  bool operator==(const Pose2&) const = default;
};

inline Pose2 operator*(const Pose2& a, const Pose2& b) {
  return a.compose(b);
}

}  // namespace omtscan
