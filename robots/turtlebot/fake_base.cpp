#include "robots/turtlebot/fake_base.hpp"

#include <algorithm>
#include <cmath>

namespace omtscan::turtlebot {

FakeBase::FakeBase(Pose2 start, const sim::DiscCollider& collider, FakeBaseOptions options)
    : collider_(&collider), options_(options), pose_(start) {}

void FakeBase::command(double v, double w, double now) {
  v_ = std::isfinite(v) ? std::clamp(v, -options_.max_linear, options_.max_linear) : 0.0;
  w_ = std::isfinite(w) ? std::clamp(w, -options_.max_angular, options_.max_angular) : 0.0;
  command_t_ = now;
}

bool FakeBase::step(double dt, double now) {
  if (dt <= 0.0) return false;
  const bool fresh = now - command_t_ <= options_.command_timeout_s;
  const double v = fresh ? v_ : 0.0, w = fresh ? w_ : 0.0;
  // Pan unit first: it never collides.
  const double turn = angle_diff(pan_target_, pan_);
  pan_ = wrap_angle(pan_ + std::clamp(turn, -options_.pan_rate * dt, options_.pan_rate * dt));
  // Midpoint heading for the translation of a unicycle.
  const double mid = pose_.theta + 0.5 * w * dt;
  const Point2 next{pose_.x + v * dt * std::cos(mid), pose_.y + v * dt * std::sin(mid)};
  pose_.theta = wrap_angle(pose_.theta + w * dt);
  if (v == 0.0) {
    bumper_ = false;
    return false;
  }
  if (collider_->collides(next, options_.radius)) {
    const bool fresh_hit = !bumper_;
    bumper_ = true;
    if (fresh_hit) ++collisions_;
    return fresh_hit;
  }
  // Into a teammate's disc (moving apart from one is always allowed).
  for (const Point2& t : teammates_) {
    const double d = distance(next, t);
    if (d < 2.0 * options_.radius && d < distance(pose_.position(), t)) {
      const bool fresh_hit = !bumper_;
      bumper_ = true;
      if (fresh_hit) ++robot_contacts_;
      return fresh_hit;
    }
  }
  bumper_ = false;
  odometer_ += distance(next, pose_.position());
  pose_.x = next.x;
  pose_.y = next.y;
  return false;
}

}  // namespace omtscan::turtlebot
