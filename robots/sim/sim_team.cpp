#include "robots/sim/sim_team.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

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

namespace {
// The safety layer's options for a team (radius, stop gap, moving lead, deadlock time).
SafetyOptions safety_options(const SimTeamOptions& o) {
  if (!(o.stop_gap >= 0.0 && std::isfinite(o.stop_gap)))
    throw InvalidArgument("SimTeam: stop_gap must be >= 0");
  if (!(o.moving_lead_s >= 0.0 && std::isfinite(o.moving_lead_s)))
    throw InvalidArgument("SimTeam: moving_lead_s must be >= 0");
  if (!(o.deadlock_s > 0.0)) throw InvalidArgument("SimTeam: deadlock_s must be > 0");
  SafetyOptions s;
  s.radius = o.motion.radius;
  s.stop_gap = o.stop_gap;
  s.moving_lead_m = o.motion.speed * o.moving_lead_s;
  s.deadlock_s = o.deadlock_s;
  return s;
}
}  // namespace

SimTeam::SimTeam(const std::vector<Pose2>& starts, const DepthCamera& camera,
                 const DiscCollider& collider, const SimTeamOptions& options, const Rng& rng)
    : options_(options),
      camera_(&camera),
      last_sweep_(starts.size()),
      touching_(starts.size() * starts.size(), 0),
      safety_(starts.size(), safety_options(options)) {
  if (!options.speeds.empty() && options.speeds.size() != starts.size()) {
    throw InvalidArgument("SimTeam: speeds must be empty or one per robot");
  }
  if (options.range_sensor.enabled) options.range_sensor.validate();
  if (options.physical && !(options.body_height > 0.0 && std::isfinite(options.body_height)))
    throw InvalidArgument("SimTeam: body_height must be > 0");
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
  s.wait_s = safety_.wait_s(static_cast<std::size_t>(i));
  s.radius = options_.motion.radius;
  s.looking = r.motion().looking();
  if (!r.idle()) {
    s.plan_time_s = r.motion().path_time();
    s.plan_views_reached = r.motion().task_views_reached();
  }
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

bool SimTeam::look(int i, double yaw) {
  SimRobot& r = *robots_.at(static_cast<std::size_t>(i));
  if (r.idle() || r.blocked()) return false;
  r.look(yaw);
  return true;
}

void SimTeam::sweep(TeamStep& out) {
  const RangeSensorOptions& o = options_.range_sensor;
  const std::vector<TeammateBody> seen = bodies();
  std::vector<std::size_t> due;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (stale(static_cast<int>(i))) continue;
    const Pose2 at = robots_[i]->pose();
    if (last_sweep_[i] && distance(*last_sweep_[i], at.position()) < o.trigger_distance) continue;
    last_sweep_[i] = at.position();
    due.push_back(i);
  }
  // The sweeps only read the scene: cast on both cores, handed out in robot order.
  std::vector<RangeScan> scans(due.size());
  tbb::parallel_for(std::size_t{0}, due.size(), [&](std::size_t k) {
    const std::size_t i = due[k];
    const Pose2 at = robots_[i]->pose();
    scans[k] = {
        static_cast<int>(i), now_, Vec3{at.x, at.y, camera_->floor_z() + o.height},
        range_sweep(camera_->caster(), camera_->floor_z(), at, o, seen, static_cast<int>(i))};
  });
  for (RangeScan& scan : scans) out.scans.push_back(std::move(scan));
}

void SimTeam::hold_for_teammates(TeamStep& out) {
  const std::size_t n = robots_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 at = robots_[i]->pose().position();
    safety_.set(i, {at, stale(static_cast<int>(i)) ? std::nullopt
                                                   : robots_[i]->motion().motion_direction()});
  }
  safety_.decide_all([this](std::size_t i, Point2 p, double metres) {
    return robots_[i]->motion().clearance_ahead(p, metres);
  });
  for (std::size_t i = 0; i < n; ++i) {
    const int b = safety_.blocker(i);
    robots_[i]->hold(b >= 0);
    if (!safety_.account(i, options_.motion.dt)) continue;
    // Held too long by a teammate that stands still: stop and let the loop replan.
    robots_[i]->hold(false);
    robots_[i]->stop();
    const Point2 p = robots_[i]->pose().position();
    out.events.push_back({RobotEvent::Kind::kDeadlock, static_cast<int>(i), now_, p,
                          fmt::format("robot {} waited {:.1f} s for robot {}, which stands "
                                      "still; stopped to replan",
                                      i, options_.deadlock_s, b),
                          std::nullopt, b});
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
