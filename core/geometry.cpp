#include "core/geometry.hpp"

namespace omtscan {

double wrap_angle(double a) {
  if (!std::isfinite(a)) return a;
  double w = std::fmod(a + kPi, kTwoPi);
  if (w <= 0.0) w += kTwoPi;  // fmod keeps the sign of a; map to (0, 2pi]
  return w - kPi;
}

std::vector<double> unwrap_angles(std::span<const double> angles) {
  std::vector<double> out(angles.begin(), angles.end());
  for (std::size_t i = 1; i < out.size(); ++i) {
    out[i] = out[i - 1] + angle_diff(angles[i], out[i - 1]);
  }
  return out;
}

Pose2 Pose2::compose(const Pose2& o) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {x + c * o.x - s * o.y, y + s * o.x + c * o.y, wrap_angle(theta + o.theta)};
}

Pose2 Pose2::inverse() const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {-c * x - s * y, s * x - c * y, wrap_angle(-theta)};
}

Point2 Pose2::transform(Point2 p) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {x + c * p.x - s * p.y, y + s * p.x + c * p.y};
}

Point2 Pose2::inverse_transform(Point2 p) const {
  const double c = std::cos(theta), s = std::sin(theta);
  const double dx = p.x - x, dy = p.y - y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

}  // namespace omtscan
