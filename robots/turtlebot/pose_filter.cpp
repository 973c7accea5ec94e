#include "robots/turtlebot/pose_filter.hpp"

#include <cmath>

namespace omtscan::turtlebot {

std::string to_string(PoseVerdict v) {
  switch (v) {
    case PoseVerdict::kAccepted:
      return "accepted";
    case PoseVerdict::kFirst:
      return "first pose";
    case PoseVerdict::kNotFinite:
      return "not finite";
    case PoseVerdict::kJump:
      return "jump";
    case PoseVerdict::kOutOfOrder:
      return "out of order";
    case PoseVerdict::kFuture:
      return "stamped in the future";
    case PoseVerdict::kReanchored:
      return "re-anchored";
  }
  return "?";
}

PoseVerdict PoseFilter::offer(double t, const Pose2& p, double now) {
  if (!std::isfinite(t) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta)) {
    ++rejected_;
    return PoseVerdict::kNotFinite;
  }
  if (t > now + options_.max_future_s) {
    ++rejected_;
    return PoseVerdict::kFuture;
  }
  if (!last_) {
    last_ = p;
    last_t_ = t;
    return PoseVerdict::kFirst;
  }
  if (t < last_t_) {
    ++rejected_;
    return PoseVerdict::kOutOfOrder;  // an older pose than the one we act on
  }
  const double d = distance(p.position(), last_->position());
  if (d <= options_.speed * (t - last_t_) + options_.max_jump_m) {
    odometer_ += d;
    last_ = p;
    last_t_ = t;
    candidate_.reset();
    candidate_count_ = 0;
    return PoseVerdict::kAccepted;
  }
  ++rejected_;
  // A jump. Consecutive poses consistent with each other (not with the old pose) re-anchor.
  if (candidate_ && distance(p.position(), candidate_->position()) <=
                        options_.speed * (t - candidate_t_) + options_.max_jump_m) {
    ++candidate_count_;
  } else {
    candidate_count_ = 1;
  }
  candidate_ = p;
  candidate_t_ = t;
  if (candidate_count_ >= options_.recovery_samples) {
    last_ = p;
    last_t_ = t;
    candidate_.reset();
    candidate_count_ = 0;
    return PoseVerdict::kReanchored;
  }
  return PoseVerdict::kJump;
}

}  // namespace omtscan::turtlebot
