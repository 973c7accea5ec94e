// The simulated team behind the scan loop's RobotTeam interface: SimRobots on one scene, stepped
// together at the motion dt, frames ray-cast in parallel, range sweeps at their rate, collisions
// with the scene and contacts between robots reported as events. A fault
// can be injected (a robot whose pose stops updating) to exercise the loop's recovery.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/rng.hpp"
#include "robots/sim/depth_camera.hpp"
#include "robots/sim/ground_truth.hpp"
#include "robots/sim/range_sensor.hpp"
#include "robots/sim/sim_robot.hpp"
#include "robots/sim/timed_path.hpp"
#include "scanner/loop/robot.hpp"
#include "scanner/loop/safety_layer.hpp"

namespace omtscan::sim {

struct SimTeamOptions {
  MotionOptions motion{};             // speed, yaw rate, dt, radius, triggers (all robots)
  RangeSensorOptions range_sensor{};  // every robot's lidar (casts on the camera's scene)
  std::vector<double> speeds;         // optional per-robot speeds (heterogeneous teams)
  int stale_robot = -1;               // fault injection: this robot's pose stops updating ...
  double stale_after_s = 0.0;         // ... from this time on (it also stops moving)
  /// Physical robots: every robot's body (its disc up to body_height) is seen by the others'
  /// cameras and lidars, and a robot cannot move into another (it stops; a kRobotContact event
  /// with both ids). Off: robots are invisible to each other and pass through each other (the
  /// event then records where discs begin to overlap).
  bool physical = false;
  double body_height = 0.5;  // m above the floor
  /// The reactive safety layer (physical teams): a robot holds while a teammate is within
  /// 2 radii + stop_gap (plus moving_lead_s of its travel when the teammate is moving) and its next
  /// move
  /// would bring it closer, and goes on when the way is clear. Of two robots each in the other's
  /// way, the lower id goes first if its next 1.5 m keep clear of the other, which holds (a
  /// crossing); head-on neither can and both hold. A robot held for deadlock_s by a
  /// teammate that stands still (parked, or holding itself) is stopped (a kDeadlock event) so that
  /// the loop replans.
  bool safety_layer = true;  // off: only the bodies stop robots (the last resort, in tests)
  double stop_gap = 0.1;     // m (robots.stop_gap)
  double deadlock_s = 3.0;   // s
  /// s of a moving teammate's travel added to the stop distance: without coordination a robot
  /// that yields at a crossing then stops clear of the other's way; with the coordination stage
  /// (whose reservations keep robots apart in time) 0, so that only contact close ahead stops.
  double moving_lead_s = 1.0;
};

/// The loop's trajectory as the simulator's timed path (task points become task-view samples).
TimedPath to_timed_path(const TimedTrajectory& trajectory);

class SimTeam : public RobotTeam {
 public:
  /// `camera` and `collider` must outlive the team. `rng` seeds one noise stream per robot.
  SimTeam(const std::vector<Pose2>& starts, const DepthCamera& camera, const DiscCollider& collider,
          const SimTeamOptions& options, const Rng& rng);
  ~SimTeam() override;

  int size() const override { return static_cast<int>(robots_.size()); }
  RobotState state(int i) const override;
  double now() const override { return now_; }
  void follow(int i, const TimedTrajectory& plan) override;
  void stop(int i) override;
  bool look(int i, double yaw) override;
  TeamStep advance(double dt) override;

  const SimRobot& robot(int i) const { return *robots_[static_cast<std::size_t>(i)]; }

 private:
  class TeamCollider;
  void sweep(TeamStep& out);  // range sweeps of the robots whose sensor is due
  // Not physical: robots do not block each other (they pass through); where two discs begin to
  // overlap a kRobotContact event records what a real team would have bumped into.
  void robot_contacts(TeamStep& out);
  /// Every robot's body where it stands now (physical teams; empty otherwise).
  std::vector<TeammateBody> bodies() const;
  /// The reactive safety layer, before each motion step (physical teams).
  void hold_for_teammates(TeamStep& out);
  bool stale(int i) const { return i == options_.stale_robot && now_ >= options_.stale_after_s; }
  SimTeamOptions options_;
  const DepthCamera* camera_;
  std::vector<std::unique_ptr<TeamCollider>> colliders_;  // per robot: the scene, and teammates
  std::vector<std::optional<Point2>> last_sweep_;         // per robot: where it last swept
  std::vector<std::unique_ptr<SimRobot>> robots_;
  std::vector<double> speeds_;
  std::vector<char> touching_;  // R x R, pair (i, j) with i < j overlapping at the last step
  SafetyLayer safety_;          // the reactive layer's state (physical teams)
  double now_ = 0.0;
};

}  // namespace omtscan::sim
