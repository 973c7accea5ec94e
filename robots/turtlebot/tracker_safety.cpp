#include "robots/turtlebot/tracker_safety.hpp"

#include <cmath>
#include <optional>

namespace omtscan::turtlebot {

SafetyOutcome apply_safety(SafetyLayer& layer, std::size_t self, const Pose2& base,
                           TrajectoryTracker& tracker, TrackerCommand& cmd, double dt,
                           bool responsive) {
  SafetyOutcome out;
  // A base about to drive forward moves along its heading; one turning on the spot does not move.
  std::optional<Point2> dir;
  if (responsive && cmd.v > 1e-3) dir = Point2{std::cos(base.theta), std::sin(base.theta)};
  layer.set(self, {base.position(), dir});
  if (!responsive) return out;
  out.blocker = layer.decide(self, [&](std::size_t, Point2 q, double metres) {
    return tracker.clearance_ahead(base.position(), q, metres);
  });
  tracker.hold(out.blocker >= 0);
  out.scale = layer.speed_scale(self);
  cmd.v *= out.scale;  // the same curvature, slower (0 while held)
  cmd.w *= out.scale;
  if (layer.account(self, dt)) {
    tracker.stop();  // the loop sees an idle robot and replans
    cmd.v = cmd.w = 0.0;
    out.deadlock = true;
  }
  return out;
}

}  // namespace omtscan::turtlebot
