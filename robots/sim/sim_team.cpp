#include "robots/sim/sim_team.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace omtscan::sim {

TimedPath to_timed_path(const TimedTrajectory& trajectory) {
  TimedPath path;
  path.samples.reserve(trajectory.points.size());
  for (const TrajectoryPoint& p : trajectory.points) {
    // The follower needs strictly increasing times; the trajectory guarantees them except for
    // rounding at turns in place, which a tiny step keeps apart.
    double t = p.t;
    if (!path.samples.empty() && t <= path.samples.back().t) t = path.samples.back().t + 1e-6;
    path.samples.push_back({t, p.x, p.y, p.yaw, p.is_task()});
  }
  return path;
}

SimTeam::SimTeam(const std::vector<Pose2>& starts, const DepthCamera& camera,
                 const DiscCollider& collider, const SimTeamOptions& options, const Rng& rng)
    : options_(options),
      camera_(&camera),
      last_sweep_(starts.size()),
      touching_(starts.size() * starts.size(), 0) {
  if (!options.speeds.empty() && options.speeds.size() != starts.size()) {
    throw InvalidArgument("SimTeam: speeds must be empty or one per robot");
  }
  if (options.range_sensor.enabled) options.range_sensor.validate();
  for (std::size_t i = 0; i < starts.size(); ++i) {
    MotionOptions m = options.motion;
    if (!options.speeds.empty()) m.speed = options.speeds[i];
    speeds_.push_back(m.speed);
    robots_.push_back(std::make_unique<SimRobot>(static_cast<int>(i), starts[i], camera, collider,
                                                 rng.split("robot/" + std::to_string(i) + "/noise"),
                                                 m));
  }
}

RobotState SimTeam::state(int i) const {
  const SimRobot& r = *robots_.at(static_cast<std::size_t>(i));
  RobotState s;
  s.id = i;
  s.pose = r.pose();
  s.odometer_m = r.odometer();
  s.idle = r.idle() || r.blocked();
  s.responsive = !stale(i);
  s.speed = speeds_[static_cast<std::size_t>(i)];
  s.radius = options_.motion.radius;
  return s;
}

void SimTeam::follow(int i, const TimedTrajectory& plan) {
  if (plan.points.empty()) {
    stop(i);
    return;
  }
  robots_.at(static_cast<std::size_t>(i))->follow(to_timed_path(plan));
}

void SimTeam::stop(int i) {
  robots_.at(static_cast<std::size_t>(i))->stop();
}

void SimTeam::sweep(TeamStep& out) {
  const RangeSensorOptions& o = options_.range_sensor;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (stale(static_cast<int>(i))) continue;
    const Pose2 at = robots_[i]->pose();
    if (last_sweep_[i] && distance(*last_sweep_[i], at.position()) < o.trigger_distance) continue;
    last_sweep_[i] = at.position();
    out.scans.push_back({static_cast<int>(i), now_, Vec3{at.x, at.y, camera_->floor_z() + o.height},
                         range_sweep(camera_->caster(), camera_->floor_z(), at, o)});
  }
}

void SimTeam::robot_contacts(TeamStep& out) {
  const std::size_t n = robots_.size();
  const double reach = 2.0 * options_.motion.radius;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 a = robots_[i]->pose().position();
    for (std::size_t j = i + 1; j < n; ++j) {
      const Point2 b = robots_[j]->pose().position();
      const double d = distance(a, b);
      char& was = touching_[i * n + j];
      const bool now = d < reach;
      if (now && !was) {
        out.events.push_back(
            {RobotEvent::Kind::kRobotContact, static_cast<int>(i), now_, (a + b) * 0.5,
             fmt::format("robots {} and {} overlap ({:.2f} m apart, discs need {:.2f} m); "
                         "the simulator lets them pass",
                         i, j, d, reach),
             d > 0.0 ? std::optional<Point2>((b - a) / d) : std::nullopt});
      }
      was = now ? 1 : 0;
    }
  }
}

TeamStep SimTeam::advance(double dt) {
  TeamStep out;
  const int steps = std::max(1, static_cast<int>(std::lround(dt / options_.motion.dt)));
  for (int k = 0; k < steps; ++k) {
    std::vector<SimRobot*> moving;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      if (!stale(static_cast<int>(i))) moving.push_back(robots_[i].get());
    }
    StepAllResult r = step_all(moving);
    now_ += options_.motion.dt;
    for (DepthCapture& c : r.frames) out.frames.push_back(std::move(c.frame));
    for (const CollisionEvent& c : r.collisions) {
      out.events.push_back({RobotEvent::Kind::kCollision, c.robot, c.t, c.attempted,
                            "disc would overlap the ground truth; robot stopped",
                            c.contact_direction});
    }
    robot_contacts(out);
    if (options_.range_sensor.enabled) sweep(out);
  }
  return out;
}

}  // namespace omtscan::sim
