// What a robot's pose stream is allowed to say. A pose with a NaN or infinite value is rejected; so
// is one farther from the last accepted pose than the robot could have driven since (speed * gap +
// max_jump), or stamped in the future (clocks out of sync, or a stamp from another clock would
// otherwise pin the stream). After rejections, `recovery_samples` consecutive poses that agree with
// each other re-anchor the stream (a relocalisation). A robot is stale when no pose was accepted
// for stale_after_s. Knows no ROS: times are seconds of whatever clock the caller uses.
#pragma once

#include <optional>
#include <string>

#include "core/geometry.hpp"

namespace omtscan::turtlebot {

struct PoseFilterOptions {
  double speed = 0.3;       // m/s the robot can drive
  double max_jump_m = 0.5;  // slack on top of speed * gap
  int recovery_samples = 5;
  double stale_after_s = 1.0;
  double max_future_s = 0.5;  // a pose stamped later than now + this is rejected (clock skew)
};

enum class PoseVerdict { kAccepted, kFirst, kNotFinite, kJump, kOutOfOrder, kFuture, kReanchored };
std::string to_string(PoseVerdict v);
inline bool accepted(PoseVerdict v) {
  return v == PoseVerdict::kAccepted || v == PoseVerdict::kFirst || v == PoseVerdict::kReanchored;
}

class PoseFilter {
 public:
  explicit PoseFilter(PoseFilterOptions options = {}) : options_(options) {}

  /// Judges the pose stamped `t`, offered at time `now` of the same clock.
  PoseVerdict offer(double t, const Pose2& pose, double now);

  bool has_pose() const { return last_.has_value(); }
  const Pose2& pose() const { return *last_; }  // requires has_pose()
  double stamp() const { return last_t_; }
  bool stale(double now) const { return !last_ || now - last_t_ > options_.stale_after_s; }
  /// Path length over accepted poses (re-anchoring jumps are not counted).
  double odometer() const { return odometer_; }
  int rejected() const { return rejected_; }

 private:
  PoseFilterOptions options_;
  std::optional<Pose2> last_;
  double last_t_ = 0.0;
  double odometer_ = 0.0;
  int rejected_ = 0;
  // Candidate for re-anchoring: poses that agree with each other since the last acceptance.
  std::optional<Pose2> candidate_;
  double candidate_t_ = 0.0;
  int candidate_count_ = 0;
};

}  // namespace omtscan::turtlebot
