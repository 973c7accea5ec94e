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

// What one robot's moves are checked against: the scene, and (physical teams) every teammate's
// disc where it stands now. Remembers which teammate a refused move would have touched.
class SimTeam::TeamCollider final : public DiscCollider {
 public:
  TeamCollider(const DiscCollider& scene, const SimTeam& team, int self)
      : scene_(&scene), team_(&team), self_(self) {}
  bool collides(Point2 centre, double radius) const override {
    return scene_->collides(centre, radius) || teammate_at(centre, radius) >= 0;
  }
  /// The teammate a disc at `centre` would overlap (physical teams), else -1.
  int teammate_at(Point2 centre, double radius) const {
    if (!team_->options_.physical) return -1;
    const double reach = radius + team_->options_.motion.radius;
    for (std::size_t j = 0; j < team_->robots_.size(); ++j) {
      if (static_cast<int>(j) == self_) continue;
      if (distance(centre, team_->robots_[j]->pose().position()) < reach)
        return static_cast<int>(j);
    }
    return -1;
  }
  bool scene_collides(Point2 centre, double radius) const {
    return scene_->collides(centre, radius);
  }

 private:
  const DiscCollider* scene_;
  const SimTeam* team_;
  int self_;
};

SimTeam::SimTeam(const std::vector<Pose2>& starts, const DepthCamera& camera,
                 const DiscCollider& collider, const SimTeamOptions& options, const Rng& rng)
    : options_(options),
      camera_(&camera),
      last_sweep_(starts.size()),
      touching_(starts.size() * starts.size(), 0),
      held_s_(starts.size(), 0.0),
      wait_s_(starts.size(), 0.0) {
  if (!options.speeds.empty() && options.speeds.size() != starts.size()) {
    throw InvalidArgument("SimTeam: speeds must be empty or one per robot");
  }
  if (options.range_sensor.enabled) options.range_sensor.validate();
  if (options.physical && !(options.body_height > 0.0 && std::isfinite(options.body_height)))
    throw InvalidArgument("SimTeam: body_height must be > 0");
  if (!(options.stop_gap >= 0.0 && std::isfinite(options.stop_gap)))
    throw InvalidArgument("SimTeam: stop_gap must be >= 0");
  if (!(options.moving_lead_s >= 0.0 && std::isfinite(options.moving_lead_s)))
    throw InvalidArgument("SimTeam: moving_lead_s must be >= 0");
  if (!(options.deadlock_s > 0.0)) throw InvalidArgument("SimTeam: deadlock_s must be > 0");
  for (std::size_t i = 0; i < starts.size(); ++i)
    colliders_.push_back(std::make_unique<TeamCollider>(collider, *this, static_cast<int>(i)));
  for (std::size_t i = 0; i < starts.size(); ++i) {
    MotionOptions m = options.motion;
    if (!options.speeds.empty()) m.speed = options.speeds[i];
    speeds_.push_back(m.speed);
    robots_.push_back(
        std::make_unique<SimRobot>(static_cast<int>(i), starts[i], camera, *colliders_[i],
                                   rng.split("robot/" + std::to_string(i) + "/noise"), m));
  }
}

SimTeam::~SimTeam() = default;

std::vector<TeammateBody> SimTeam::bodies() const {
  std::vector<TeammateBody> out;
  if (!options_.physical) return out;
  const double z0 = camera_->floor_z();
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    out.push_back({static_cast<int>(i), robots_[i]->pose().position(), options_.motion.radius, z0,
                   z0 + options_.body_height});
  }
  return out;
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
  s.wait_s = wait_s_[static_cast<std::size_t>(i)];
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
  const std::vector<TeammateBody> seen = bodies();
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (stale(static_cast<int>(i))) continue;
    const Pose2 at = robots_[i]->pose();
    if (last_sweep_[i] && distance(*last_sweep_[i], at.position()) < o.trigger_distance) continue;
    last_sweep_[i] = at.position();
    out.scans.push_back(
        {static_cast<int>(i), now_, Vec3{at.x, at.y, camera_->floor_z() + o.height},
         range_sweep(camera_->caster(), camera_->floor_z(), at, o, seen, static_cast<int>(i))});
  }
}

void SimTeam::hold_for_teammates(TeamStep& out) {
  const std::size_t n = robots_.size();
  // A teammate on the move is given a second of its travel more: a robot that yields at a crossing
  // then stops clear of the other's way, not in it.
  const double reach_still = 2.0 * options_.motion.radius + options_.stop_gap;
  const double reach_moving = reach_still + options_.motion.speed * options_.moving_lead_s;
  constexpr double kPassLookahead = 1.5;  // m of its path the robot that goes first must have clear
  std::vector<std::optional<Point2>> dir(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!stale(static_cast<int>(i))) dir[i] = robots_[i]->motion().motion_direction();
  }
  // j is in i's way: within reach, and i is about to move closer to it (at close range a move
  // well to the side still brings the discs together).
  const auto in_way = [&](std::size_t i, std::size_t j) {
    if (!dir[i]) return false;
    const Point2 v = robots_[j]->pose().position() - robots_[i]->pose().position();
    return v.norm() < (dir[j] ? reach_moving : reach_still) && dir[i]->dot(v) > 0.0;
  };
  std::vector<int> blocker(n, -1);  // whom each robot holds for this step, -1: it goes
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n && blocker[i] < 0; ++j) {
      if (j == i || !in_way(i, j)) continue;
      // Each in the other's way: the lower id goes first, if its way ahead keeps clear of the
      // other (which then holds where it is); head-on neither can, and both hold.
      const bool mutual = in_way(j, i);
      if (mutual && i < j &&
          robots_[i]->motion().clearance_ahead(robots_[j]->pose().position(), kPassLookahead) >=
              reach_still)
        continue;
      blocker[i] = static_cast<int>(j);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const int b = blocker[i];
    robots_[i]->hold(b >= 0);
    if (b < 0) {
      held_s_[i] = 0.0;
      continue;
    }
    wait_s_[i] += options_.motion.dt;
    // Waiting for a teammate that is on its way clears by itself; waiting for one that stands
    // still (parked, or holding itself: head-on) does not.
    const auto bj = static_cast<std::size_t>(b);
    const bool stuck = !dir[bj] || blocker[bj] >= 0;
    held_s_[i] = stuck ? held_s_[i] + options_.motion.dt : 0.0;
    if (held_s_[i] > options_.deadlock_s) {
      // Stop and let the loop replan.
      robots_[i]->hold(false);
      robots_[i]->stop();
      held_s_[i] = 0.0;
      const Point2 p = robots_[i]->pose().position();
      out.events.push_back({RobotEvent::Kind::kDeadlock, static_cast<int>(i), now_, p,
                            fmt::format("robot {} waited {:.1f} s for robot {}, which stands "
                                        "still; stopped to replan",
                                        i, options_.deadlock_s, b),
                            std::nullopt, b});
    }
  }
}

void SimTeam::robot_contacts(TeamStep& out) {
  if (options_.physical) return;  // they cannot overlap; a refused move is the contact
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
             d > 0.0 ? std::optional<Point2>((b - a) / d) : std::nullopt, static_cast<int>(j)});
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
    if (options_.physical && options_.safety_layer) hold_for_teammates(out);
    StepAllResult r = step_all(moving, [this] { return bodies(); });
    now_ += options_.motion.dt;
    for (DepthCapture& c : r.frames) out.frames.push_back(std::move(c.frame));
    for (const CollisionEvent& c : r.collisions) {
      // The scene or a teammate: whichever the refused move would have entered (the scene wins).
      const TeamCollider& tc = *colliders_[static_cast<std::size_t>(c.robot)];
      const int other = tc.scene_collides(c.attempted, options_.motion.radius)
                            ? -1
                            : tc.teammate_at(c.attempted, options_.motion.radius);
      if (other >= 0) {
        // A teammate in the way: a contact between robots, not an obstacle of the scene.
        const Point2 a = robots_[static_cast<std::size_t>(c.robot)]->pose().position();
        const Point2 b = robots_[static_cast<std::size_t>(other)]->pose().position();
        const double d = distance(a, b);
        out.events.push_back(
            {RobotEvent::Kind::kRobotContact, c.robot, c.t, (a + b) * 0.5,
             fmt::format("robots {} and {} touch ({:.2f} m apart); robot {} stopped", c.robot,
                         other, d, c.robot),
             d > 0.0 ? std::optional<Point2>((b - a) / d) : std::nullopt, other});
        continue;
      }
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
