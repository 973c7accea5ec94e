#include "scanner/loop/scan_loop.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/enum_names.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "scanner/mapping/planning_maps.hpp"
#include "scanner/mapping/traversability.hpp"
#include "scanner/mapping/voxel_grid.hpp"
#include "scanner/tasks/importance.hpp"

namespace omtscan {

std::string to_string(Termination t) {
  switch (t) {
    case Termination::kNoTaskAboveThreshold:
      return "no task above threshold";
    case Termination::kIntervalCap:
      return "interval cap";
    case Termination::kTimeCap:
      return "simulated time cap";
    case Termination::kNoActiveRobot:
      return "no active robot";
    case Termination::kStopped:
      return "stopped";
  }
  return "?";
}

std::string to_string(RobotEvent::Kind k) {
  switch (k) {
    case RobotEvent::Kind::kCollision:
      return "collision";
    case RobotEvent::Kind::kStale:
      return "stale";
    case RobotEvent::Kind::kRecovered:
      return "recovered";
    case RobotEvent::Kind::kWarning:
      return "warning";
    case RobotEvent::Kind::kBlocked:
      return "blocked";
    case RobotEvent::Kind::kRobotContact:
      return "robot contact";
    case RobotEvent::Kind::kDeadlock:
      return "deadlock";
  }
  return "?";
}

int EpisodeResult::count(RobotEvent::Kind kind) const {
  return static_cast<int>(std::count_if(events.begin(), events.end(),
                                        [kind](const RobotEvent& e) { return e.kind == kind; }));
}

TimedTrajectory turn_in_place(Pose2 at, double yaw_rate) {
  TimedTrajectory t;
  const int steps = 12;  // 30 degrees per point: each turn between points is the short way
  for (int k = 0; k <= steps; ++k) {
    const double yaw = at.theta + kTwoPi * k / steps;
    t.points.push_back({kTwoPi * k / steps / yaw_rate, at.x, at.y, yaw, -1});
  }
  return t;
}

namespace {
const EnumNames<IntervalEnd>& interval_end_names() {
  static const EnumNames<IntervalEnd> names("loop.interval_end",
                                            {{IntervalEnd::kFirstFinished, "first_finished"},
                                             {IntervalEnd::kAllFinished, "all_finished"},
                                             {IntervalEnd::kEachFinished, "each_finished"}});
  return names;
}
}  // namespace

IntervalEnd parse_interval_end(const std::string& name) {
  return interval_end_names().parse(name);
}
std::string to_string(IntervalEnd e) {
  return interval_end_names().name(e);
}
std::vector<std::string> interval_end_choices() {
  return interval_end_names().names();
}

ScanLoopOptions ScanLoopOptions::from_config(const ResolvedConfig& config) {
  const ParamSet& loop = config.params("loop");
  const ParamSet& robots = config.params("robots");
  ScanLoopOptions o;
  o.horizon_s = loop.get_double("horizon_s");
  o.max_sim_time_s = loop.get_double("max_sim_time_s");
  o.max_intervals = static_cast<int>(loop.get_int("max_intervals"));
  o.dt = loop.get_double("dt");
  o.initial_scan = loop.get_bool("initial_scan");
  o.interval_end = parse_interval_end(loop.get_string("interval_end"));
  o.keep_margin = loop.get_double("keep_margin");
  o.recheck_views_s = loop.get_double("recheck_views_s");
  o.view_threshold = loop.get_double("termination_threshold");
  o.radius = robots.get_double("radius");
  o.yaw_rate = robots.get_double("max_yaw_rate_deg") * kPi / 180.0;
  o.teammate_filter = robots.get_bool("physical");
  o.camera_replan = robots.get_bool("physical");
  o.unseen_look_m = robots.get_bool("physical") ? loop.get_double("unseen_look_m") : 0.0;
  o.voxel_cell_reach = loop.get_bool("voxel_cell_reach");
  o.body_height = robots.get_double("height");
  if (const std::string why = o.validate(); !why.empty())
    throw ConfigError({config.sources.empty() ? std::string() : config.sources.back()}, "loop",
                      why);
  return o;
}

std::string ScanLoopOptions::validate() const {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(horizon_s)) return fmt::format("horizon_s must be > 0 (is {})", horizon_s);
  if (!positive(max_sim_time_s))
    return fmt::format("max_sim_time_s must be > 0 (is {})", max_sim_time_s);
  if (max_intervals < 1) return fmt::format("max_intervals must be >= 1 (is {})", max_intervals);
  if (!positive(dt)) return fmt::format("dt must be > 0 (is {})", dt);
  if (dt > horizon_s) return fmt::format("dt ({}) must not exceed horizon_s ({})", dt, horizon_s);
  if (!positive(radius)) return fmt::format("radius must be > 0 (is {})", radius);
  if (!positive(yaw_rate)) return fmt::format("yaw_rate must be > 0 (is {})", yaw_rate);
  if (!positive(body_height)) return fmt::format("body_height must be > 0 (is {})", body_height);
  if (!std::isfinite(keep_margin))
    return fmt::format("keep_margin must be finite (is {})", keep_margin);
  if (!(std::isfinite(recheck_views_s) && recheck_views_s >= 0.0))
    return fmt::format("recheck_views_s must be >= 0 (is {})", recheck_views_s);
  if (!(std::isfinite(view_threshold) && view_threshold >= 0.0))
    return fmt::format("view_threshold must be >= 0 (is {})", view_threshold);
  if (!(std::isfinite(unseen_look_m) && unseen_look_m >= 0.0))
    return fmt::format("unseen_look_m must be >= 0 (is {})", unseen_look_m);
  if (!(std::isfinite(teammate_margin) && teammate_margin >= 0.0))
    return fmt::format("teammate_margin must be >= 0 (is {})", teammate_margin);
  return {};
}

ScanLoop::ScanLoop(ScanLoopOptions options, IntervalPlanner& planner, RobotTeam& team,
                   ScanMaps& maps, LoopObserver* observer)
    : options_(options), planner_(planner), team_(team), maps_(maps), observer_(observer) {
  if (const std::string why = options_.validate(); !why.empty())
    throw InvalidArgument("scan loop options: " + why);
}

ScanLoop::~ScanLoop() = default;

void ScanLoop::record_poses() {
  const double now = team_.now();
  for (int i = 0; i < team_.size(); ++i) {
    const RobotState s = team_.state(i);
    auto& h = pose_history_[static_cast<std::size_t>(i)];
    if (s.responsive) h.emplace_back(now, s.pose.position());
    // A few seconds are enough: frames and sweeps arrive within a step or two of their stamp.
    constexpr double kKeep = 5.0;
    while (h.size() > 2 && h.front().first < now - kKeep) h.erase(h.begin());
  }
}

// Every robot's body at time t: its position interpolated between the recorded poses around t
// (the nearest one outside them; a robot without any is left out).
std::vector<TeammateBody> ScanLoop::bodies_at(double t) const {
  std::vector<TeammateBody> out;
  for (int i = 0; i < team_.size(); ++i) {
    const auto& h = pose_history_[static_cast<std::size_t>(i)];
    if (h.empty()) continue;
    Point2 p = h.back().second;
    if (t <= h.front().first) {
      p = h.front().second;
    } else {
      for (std::size_t k = 1; k < h.size(); ++k) {
        if (h[k].first < t) continue;
        const double span = h[k].first - h[k - 1].first;
        const double a = span > 0.0 ? (t - h[k - 1].first) / span : 1.0;
        p = h[k - 1].second + (h[k].second - h[k - 1].second) * a;
        break;
      }
    }
    out.push_back({i, p, team_.state(i).radius, 0.0, options_.body_height});
  }
  return out;
}

void ScanLoop::fuse(TeamStep& step, EpisodeResult& result) {
  if (options_.teammate_filter) {
    record_poses();
    for (DepthFrame& f : step.frames) {
      result.teammate_pixels_dropped +=
          drop_teammate_pixels(f, bodies_at(f.stamp_s), options_.teammate_margin);
    }
    for (RangeScan& scan : step.scans) {
      result.teammate_hits_dropped += drop_teammate_hits(
          scan.hits, scan.origin, scan.robot, bodies_at(scan.t), options_.teammate_margin);
    }
  }
  const MapOptions& mo = maps_.options();
  for (DepthFrame& f : step.frames) {
    const MapChange change = maps_.integrate(f);
    if (options_.camera_replan) {
      const OccupancyMap& occ = maps_.state().occupancy();
      for (const VoxelIndex& v : change.occupancy) {
        if (occ.state(v) != VoxelState::kOccupied) continue;
        const Vec3 c = occ.center_of(v);
        if (c.z >= mo.band_min && c.z <= mo.band_max) fresh_voxels_.push_back({c.x, c.y});
      }
    }
    ++result.frames;
    if (f.robot >= 0 && static_cast<std::size_t>(f.robot) < result.frames_per_robot.size()) {
      ++result.frames_per_robot[static_cast<std::size_t>(f.robot)];
    }
  }
  // Range hits inside the obstacle band: occupied floor cells (what the camera at h_s misses
  // close by). Hits below it are the floor, above it nothing a robot can touch.
  for (const RangeScan& scan : step.scans) {
    for (const Vec3& h : scan.hits) {
      if (h.z < mo.band_min || h.z > mo.band_max) continue;
      if (maps_.mark_obstacle({h.x, h.y})) fresh_hits_.push_back({h.x, h.y});
      if (scan.robot >= 0 && scan.robot < team_.size() &&
          distance(Point2{h.x, h.y}, Point2{scan.origin.x, scan.origin.y}) <
              kOwnSweepLookahead + options_.radius) {
        sweep_hits_[static_cast<std::size_t>(scan.robot)].push_back({h.x, h.y});
      }
    }
  }
  for (RobotEvent& e : step.events) {
    if (e.kind == RobotEvent::Kind::kCollision) {
      log::warn("robot {} collided at ({:.2f}, {:.2f}), t = {:.1f} s: {}", e.robot, e.where.x,
                e.where.y, e.t, e.what);
      if (e.robot >= 0 && e.robot < team_.size()) mark_bumper(team_.state(e.robot), e);
    }
    result.events.push_back(std::move(e));
  }
  // Known free: where the robots stand and drive (the camera cannot see the floor beside them).
  const double now = team_.now();
  for (int i = 0; i < team_.size(); ++i) {
    const RobotState s = team_.state(i);
    if (!s.responsive) continue;
    const Point2 p = s.pose.position();
    PathSample sample{now, i, s.pose.x, s.pose.y, s.pose.theta};
    if (result.driven.empty() || distance(last_footprint_[static_cast<std::size_t>(i)], p) > 0.05) {
      maps_.mark_footprint(p, s.radius);
      last_footprint_[static_cast<std::size_t>(i)] = p;
    }
    result.driven.push_back(sample);
  }
}

// The obstacle a robot ran into is on its disc's edge towards the bumper side that touched (or,
// when the team cannot tell, towards the attempted position): an arc of bumper points there
// becomes occupied floor, so the next plan goes around it instead of into it.
void ScanLoop::mark_bumper(const RobotState& robot, const RobotEvent& collision) {
  Point2 dir = collision.contact_direction.value_or(collision.where - robot.pose.position());
  const double len = dir.norm();
  dir = len > 1e-6 ? dir / len : Point2{std::cos(robot.pose.theta), std::sin(robot.pose.theta)};
  const double heading = std::atan2(dir.y, dir.x);
  const Point2 centre = robot.pose.position();
  for (double off : {-0.7, -0.35, 0.0, 0.35, 0.7}) {
    const double a = heading + off;
    maps_.mark_contact(centre + Point2{std::cos(a), std::sin(a)} * (robot.radius + 0.02));
  }
}

std::optional<ScanLoop::PathConflict> ScanLoop::blocking_hit(int i) const {
  const auto k = static_cast<std::size_t>(i);
  const TimedTrajectory& plan = plans_[k];
  const double t = team_.now() - plan_t0_[k];
  const std::vector<Point2>& own = sweep_hits_[k];
  Point2 from = team_.state(i).pose.position();
  double ahead = 0.0;
  // Newly marked cells anywhere along the rest of the path; the robot's own latest sweep (exact
  // surface points, finer than the cells the route keeps its clearance from) over the next metre.
  // A camera voxel stands for a surface anywhere in its cell: the disc can touch it from as far
  // as the radius plus half the cell's diagonal, the clearance routes keep from cell centres
  // (nav_clearance). Range hits and the own sweep are surface points: the radius.
  const double voxel_reach = options_.voxel_cell_reach
                                 ? nav_clearance(options_.radius, maps_.state().resolution())
                                 : options_.radius;
  const auto conflict = [&](const std::vector<Point2>& hits, Point2 a, Point2 b,
                            double r) -> std::optional<PathConflict> {
    // Within the radius of the segment is within its bounding box grown by the radius: most
    // hits fail that cheaper test.
    const double g = r + 1e-9;  // g: no rounding decides
    const double x0 = std::min(a.x, b.x) - g, x1 = std::max(a.x, b.x) + g;
    const double y0 = std::min(a.y, b.y) - g, y1 = std::max(a.y, b.y) + g;
    for (Point2 h : hits) {
      if (h.x < x0 || h.x > x1 || h.y < y0 || h.y > y1) continue;
      if (distance_to_segment(h, a, b) < r) return PathConflict{h, a, b};
    }
    return std::nullopt;
  };
  for (const TrajectoryPoint& q : plan.points) {
    if (q.t <= t) continue;
    const Point2 to{q.x, q.y};
    if (auto c = conflict(fresh_hits_, from, to, options_.radius)) return c;
    if (auto c = conflict(fresh_voxels_, from, to, voxel_reach)) {
      c->mapped = true;
      return c;
    }
    if (ahead < kOwnSweepLookahead) {
      if (auto c = conflict(own, from, to, options_.radius)) return c;
    }
    ahead += distance(from, to);
    from = to;
  }
  return std::nullopt;
}

void ScanLoop::execute(double horizon, const std::vector<bool>& planned, EpisodeResult& result) {
  const double t0 = team_.now();
  double next_recheck = t0 + options_.recheck_views_s;
  double next_look = t0;
  fresh_hits_.clear();  // the plan knew those
  fresh_voxels_.clear();
  for (auto& hits : sweep_hits_) hits.clear();
  while (team_.now() - t0 < horizon - 1e-9) {
    TeamStep step = team_.advance(options_.dt);
    fuse(step, result);
    // An obstacle the plan did not know on a robot's way: stop it there and replan for everyone.
    bool blocked = false;
    bool any_hits = !fresh_hits_.empty() || !fresh_voxels_.empty();
    for (const auto& hits : sweep_hits_) any_hits = any_hits || !hits.empty();
    if (any_hits) {
      for (int i = 0; i < team_.size(); ++i) {
        const auto k = static_cast<std::size_t>(i);
        if (!planned[k] || stale_[k] || team_.state(i).idle) continue;
        if (const std::optional<PathConflict> c = blocking_hit(i)) {
          team_.stop(i);
          blocked = true;
          // The route's clearance is kept from cell centres; the surface it would touch may lie in
          // a cell already occupied. Occupy the floor just off that surface towards the path, so
          // that the next route keeps off it (a gap too narrow for the disc closes, rightly).
          const Point2 h = c->hit;
          const Point2 q = closest_point_on_segment(h, c->from, c->to);
          const double d = distance(h, q);
          // A camera voxel is in the map already, and marking beside it would narrow doorways.
          if (d > 1e-9 && !c->mapped)
            maps_.mark_contact(h + (q - h) * (std::min(kContactInset, 0.5 * d) / d));
          result.events.push_back(
              {RobotEvent::Kind::kBlocked, i, team_.now(), h,
               "an obstacle seen on the planned path (range sensor or camera); stopped, replanning",
               std::nullopt});
          log::info("robot {}: obstacle at ({:.2f}, {:.2f}) on its path, t = {:.1f} s; replanning",
                    i, h.x, h.y, team_.now());
        }
      }
    }
    fresh_hits_.clear();
    fresh_voxels_.clear();
    for (auto& hits : sweep_hits_) hits.clear();
    if (blocked) break;
    // Looks are decided every kLookCheck_s (a robot drives 6 cm meanwhile at 0.3 m/s).
    if (options_.unseen_look_m > 0.0 && team_.now() + 1e-9 >= next_look) {
      next_look += kLookCheck_s;
      look_before_unseen(planned, result);
    }
    // A view covered on the way (loop.recheck_views_s): the robot stops there, done.
    if (options_.recheck_views_s > 0.0 && team_.now() + 1e-9 >= next_recheck) {
      next_recheck += options_.recheck_views_s;
      for (int i = 0; i < team_.size(); ++i) {
        const auto k = static_cast<std::size_t>(i);
        if (!planned[k] || stale_[k] || team_.state(i).idle) continue;
        const std::optional<Pose2> v = next_view(i);
        if (!v) continue;
        if (view_importance(maps_.state(), maps_.options(), *v).importance >
            options_.view_threshold)
          continue;
        team_.stop(i);
        ++result.covered_view_stops;
        log::debug("robot {}: its next view ({:.2f}, {:.2f}) was covered on the way, t = {:.1f} s",
                   i, v->x, v->y, team_.now());
      }
    }
    bool any_finished = false, any_busy = false, any_moving = false;
    for (int i = 0; i < team_.size(); ++i) {
      const RobotState s = team_.state(i);
      if (!s.responsive && !stale_[static_cast<std::size_t>(i)]) {
        stale_[static_cast<std::size_t>(i)] = true;
        team_.stop(i);
        result.events.push_back({RobotEvent::Kind::kStale, i, team_.now(), s.pose.position(),
                                 "pose stopped updating; stopped and dropped from planning",
                                 std::nullopt});
        log::warn("robot {} stopped reporting its pose; replanning without it", i);
      } else if (s.responsive && stale_[static_cast<std::size_t>(i)]) {
        stale_[static_cast<std::size_t>(i)] = false;
        result.events.push_back({RobotEvent::Kind::kRecovered, i, team_.now(), s.pose.position(),
                                 "pose is back", std::nullopt});
      }
      if (!planned[static_cast<std::size_t>(i)] || stale_[static_cast<std::size_t>(i)]) continue;
      // A plan with nothing to drive or turn (a task view where the robot already stands, as it
      // stands: teammates may hide what it is for) is done at once; replanning for it alone would
      // give the same plan again, step after step.
      const bool instant = plans_[static_cast<std::size_t>(i)].duration() <= options_.dt;
      if (s.idle && !instant) {
        any_finished = true;
      } else {
        any_busy = true;
        any_moving = any_moving || !s.idle;
      }
    }
    // The paper replans as soon as any robot has done its tasks (each_finished too, but then only
    // for the robots without work); all_finished once every robot that had to move is done.
    const bool all_end = options_.interval_end == IntervalEnd::kAllFinished;
    if (!any_busy || (any_finished && !all_end) || (all_end && !any_moving)) break;
    if (observer_ && observer_->should_stop()) break;
  }
}

std::optional<Point2> ScanLoop::unseen_ahead(int i, const RobotState& s) {
  const auto k = static_cast<std::size_t>(i);
  const TimedTrajectory& plan = plans_[k];
  if (plan.points.size() < 2) return std::nullopt;
  const ScanState& state = maps_.state();
  const MapOptions& mo = maps_.options();
  const double res = state.resolution(), inv = 1.0 / res;
  const double tau = s.plan_time_s >= 0.0 ? s.plan_time_s : team_.now() - plan_t0_[k];
  // The disc's columns at points every half cell along the next unseen_look_m of the plan, from
  // where the robot stands (its own cells are footprints): every column whose cell the disc can
  // touch, centres within the radius plus half the cell's diagonal.
  const double reach =
      options_.voxel_cell_reach ? nav_clearance(s.radius, res) : s.radius + 0.5 * res;
  std::optional<Point2> first;
  std::unordered_set<std::uint64_t> visited;  // every column tested once
  visited.reserve(256);
  std::vector<std::uint64_t> found;  // the unseen ones
  const auto check = [&](Point2 c) {
    const int x0 = voxel_coord(c.x - reach, inv), x1 = voxel_coord(c.x + reach, inv);
    const int y0 = voxel_coord(c.y - reach, inv), y1 = voxel_coord(c.y + reach, inv);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const Point2 centre{(x + 0.5) * res, (y + 0.5) * res};
        if (distance(centre, c) > reach) continue;
        const std::uint64_t key =
            (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) |
            static_cast<std::uint32_t>(y);
        if (!visited.insert(key).second || looked_at_.count(key) || state.footprint(x, y) ||
            !column_unseen(state, mo, x, y))
          continue;
        found.push_back(key);
        if (!first) first = c;  // the camera looks along the path, to where the disc meets it
      }
    }
  };
  Point2 from = s.pose.position();
  double ahead = 0.0;
  // A column met within kNear of the robot is looked at along the path from kNear on (the
  // direction to a point under the robot means nothing).
  constexpr double kNear = 0.5;
  std::optional<Point2> beyond;
  for (const TrajectoryPoint& q : plan.points) {
    if (q.t <= tau) continue;
    const Point2 to{q.x, q.y};
    const double len = distance(from, to);
    const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * res))));
    for (int j = 1; j <= n && ahead + len * j / n <= options_.unseen_look_m; ++j) {
      const Point2 c = from + (to - from) * (static_cast<double>(j) / n);
      check(c);
      if (!beyond && ahead + len * j / n >= kNear) beyond = c;
    }
    ahead += len;
    from = to;
    if (ahead >= options_.unseen_look_m) break;
  }
  if (!first) return std::nullopt;
  // One look covers the stretch: every unseen column on it counts as looked at (a look from
  // close cannot see a column's foot either, and looking again would not either).
  looked_at_.insert(found.begin(), found.end());
  if (distance(*first, s.pose.position()) >= kNear) return first;
  if (beyond) return beyond;
  return from;
}

void ScanLoop::look_before_unseen(const std::vector<bool>& planned, EpisodeResult& result) {
  const CameraModel& camera = maps_.options().camera;
  // Inside this half angle of the camera's axis, and beyond its near range, the next frames see
  // the column anyway: no look.
  const double half = 0.5 * camera.hfov() * 0.8;
  for (int i = 0; i < team_.size(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!planned[k] || stale_[k]) continue;
    const RobotState s = team_.state(i);
    if (s.idle || s.looking) continue;
    const std::optional<Point2> at = unseen_ahead(i, s);
    if (!at) continue;
    const Point2 d = *at - s.pose.position();
    if (d.norm() < 1e-3) continue;  // its plan ends where it stands
    const double yaw = std::atan2(d.y, d.x);
    if (std::abs(angle_diff(yaw, s.pose.theta)) < half && d.norm() > maps_.options().min_range)
      continue;
    if (!team_.look(i, yaw)) continue;
    ++result.unseen_looks;
    log::debug("robot {}: floor by ({:.2f}, {:.2f}) ahead not seen at every height; looking", i,
               at->x, at->y);
  }
}

TimedTrajectory ScanLoop::rest_of_plan(int i) const {
  const auto k = static_cast<std::size_t>(i);
  const TimedTrajectory& plan = plans_[k];
  const RobotState s = team_.state(i);
  if (plan.points.size() < 2 || s.idle) return {};
  const double tau = s.plan_time_s >= 0.0 ? s.plan_time_s : team_.now() - plan_t0_[k];
  const std::vector<TrajectoryPoint>& pts = plan.points;
  // The first point not passed; a task view passed in time that the robot has not taken yet
  // (its camera still turning to it) is not passed.
  std::size_t from = static_cast<std::size_t>(
      std::upper_bound(pts.begin(), pts.end(), tau,
                       [](double v, const TrajectoryPoint& q) { return v < q.t; }) -
      pts.begin());
  if (s.plan_views_reached >= 0) {
    int views = 0;
    for (std::size_t j = 0; j < from; ++j) {
      if (!pts[j].is_task()) continue;
      if (views++ == s.plan_views_reached) {
        from = j;
        break;
      }
    }
  }
  if (from >= pts.size()) return {};
  TimedTrajectory rest;
  // It starts where the robot stands: at the pending view itself, or where the plan is at tau.
  const bool at_view = pts[from].t <= tau;
  TrajectoryPoint first = at_view ? pts[from] : plan.at(tau);
  const double t0 = at_view ? pts[from].t : tau;
  first.x = s.pose.x;
  first.y = s.pose.y;
  first.t = 0.0;
  rest.points.push_back(first);
  for (std::size_t j = at_view ? from + 1 : from; j < pts.size(); ++j) {
    TrajectoryPoint q = pts[j];
    q.t = std::max(q.t - t0, rest.points.back().t);
    rest.points.push_back(q);
  }
  const bool views_left = std::any_of(rest.points.begin(), rest.points.end(),
                                      [](const TrajectoryPoint& q) { return q.is_task(); });
  if (rest.points.size() < 2 || !views_left) return {};
  return rest;
}

std::optional<Pose2> ScanLoop::next_view(int i) const {
  const TimedTrajectory rest = rest_of_plan(i);
  for (const TrajectoryPoint& q : rest.points)
    if (q.is_task()) return Pose2{q.x, q.y, wrap_angle(q.yaw)};
  return std::nullopt;
}

PlannedRoute planned_route(int robot, const TimedTrajectory& trajectory) {
  PlannedRoute r;
  r.robot = robot;
  for (std::size_t k = 0; k < trajectory.points.size(); ++k) {
    const TrajectoryPoint& q = trajectory.points[k];
    if (k > 0) {
      const TrajectoryPoint& p = trajectory.points[k - 1];
      r.length_m += distance(Point2{p.x, p.y}, Point2{q.x, q.y});
    }
    if (q.is_task()) r.views.push_back({q.x, q.y, wrap_angle(q.yaw)});
  }
  return r;
}

void ScanLoop::initial_scan(EpisodeResult& result) {
  std::vector<bool> planned(static_cast<std::size_t>(team_.size()), false);
  double longest = 0.0;
  for (int i = 0; i < team_.size(); ++i) {
    const RobotState s = team_.state(i);
    if (!s.responsive) continue;
    const TimedTrajectory t = turn_in_place(s.pose, options_.yaw_rate);
    team_.follow(i, t);
    planned[static_cast<std::size_t>(i)] = true;
    longest = std::max(longest, t.duration());
  }
  // Everyone turns fully: run until all are idle (bounded by the turn time plus slack).
  const double t0 = team_.now();
  while (team_.now() - t0 < longest + 5.0) {
    TeamStep step = team_.advance(options_.dt);
    fuse(step, result);
    bool busy = false;
    for (int i = 0; i < team_.size(); ++i)
      busy = busy || (planned[static_cast<std::size_t>(i)] && !team_.state(i).idle);
    if (!busy) break;
  }
}

EpisodeResult ScanLoop::run() {
  EpisodeResult result;
  const std::size_t n = static_cast<std::size_t>(team_.size());
  result.frames_per_robot.assign(n, 0);
  last_footprint_.assign(n, Point2{1e18, 1e18});
  stale_.assign(n, false);
  plans_.assign(n, TimedTrajectory{});
  plan_t0_.assign(n, 0.0);
  fresh_hits_.clear();
  fresh_voxels_.clear();
  sweep_hits_.assign(n, {});
  pose_history_.assign(n, {});
  // Every robot's start is known free, whatever the camera saw.
  {
    TeamStep none;
    fuse(none, result);
  }
  if (options_.initial_scan) initial_scan(result);

  bool last_all_instant = false;
  int still_intervals = 0;  // in a row: no robot drove, no frame fused (kStillIntervals)
  for (int interval = 0;; ++interval) {
    if (observer_ && observer_->should_stop()) {
      result.termination = Termination::kStopped;
      break;
    }
    if (interval >= options_.max_intervals) {
      result.termination = Termination::kIntervalCap;
      result.termination_detail = fmt::format("{} intervals", options_.max_intervals);
      break;
    }
    if (team_.now() >= options_.max_sim_time_s) {
      result.termination = Termination::kTimeCap;
      result.termination_detail = fmt::format("{:.0f} s simulated", team_.now());
      break;
    }
    std::vector<PlannerRobot> robots;  // the active robots, by team id
    for (int i = 0; i < team_.size(); ++i) {
      const RobotState s = team_.state(i);
      if (!s.responsive || stale_[static_cast<std::size_t>(i)]) continue;
      PlannerRobot r{i, s.pose, s.speed, {}};
      if (options_.interval_end == IntervalEnd::kEachFinished) r.committed = rest_of_plan(i);
      if (options_.interval_end == IntervalEnd::kFirstFinished && options_.keep_margin >= 0.0)
        r.previous = rest_of_plan(i);
      robots.push_back(std::move(r));
    }
    if (robots.empty()) {
      result.termination = Termination::kNoActiveRobot;
      break;
    }
    IntervalRecord rec;
    rec.index = interval;
    rec.t_start = team_.now();
    rec.frames_total = result.frames;  // so far; updated once the interval has been executed
    rec.active_robots = static_cast<int>(robots.size());
    rec.robots = robots;
    const auto t_maps = std::chrono::steady_clock::now();
    const PlanningMaps maps = maps_.planning_maps();
    const double maps_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_maps)
            .count();
    IntervalPlan plan = planner_.plan(maps, robots, interval);
    plan.times.maps_ms += maps_ms;
    // Plans are by team id; one for a robot that was not asked for is dropped (a planner bug).
    std::erase_if(plan.plans, [&](const RobotPlan& p) {
      const bool active = std::any_of(robots.begin(), robots.end(),
                                      [&](const PlannerRobot& r) { return r.id == p.robot; });
      if (!active)
        plan.notes.push_back(
            fmt::format("plan for robot {}, not an active robot: dropped", p.robot));
      return !active;
    });
    rec.tasks = static_cast<int>(plan.tasks.tasks.size());
    rec.unreachable = plan.unreachable_tasks;
    for (const auto& t : plan.tasks.tasks) rec.importance_sum += t.importance;
    rec.tasks_per_robot.assign(n, 0);
    std::vector<bool> planned(n, false);
    for (const RobotPlan& p : plan.plans) {
      const int i = p.robot;
      rec.tasks_per_robot[static_cast<std::size_t>(i)] = static_cast<int>(p.tasks.size());
      rec.assigned += static_cast<int>(p.tasks.size());
      planned[static_cast<std::size_t>(i)] = true;
    }
    rec.times = plan.times;
    rec.objective = plan.objective;
    rec.fallbacks = plan.fallbacks;
    rec.notes = plan.notes;
    rec.coordination = plan.coordination;
    if (plan.coordination) result.coordination_replans += plan.coordination->replans;
    result.planning_time_ms += plan.times.total_ms();
    if (observer_) observer_->on_plan(rec, plan, maps);
    if (plan.plans.empty()) {
      result.termination = Termination::kNoTaskAboveThreshold;
      result.termination_detail =
          plan.no_tasks()
              ? "no task view above the importance threshold"
              : fmt::format("{} task views above the threshold, none reachable by a robot",
                            plan.tasks.tasks.size());
      rec.t_end = team_.now();
      rec.frames_total = result.frames;
      result.intervals.push_back(rec);
      if (observer_) observer_->on_interval(rec);
      break;
    }
    // Plans with nothing to drive or turn, twice in a row: the robots stand at their views and
    // what those views are for stays hidden (behind a teammate, say); nothing will change.
    const bool all_instant = std::all_of(
        plan.plans.begin(), plan.plans.end(),
        [&](const RobotPlan& p) { return p.smoothing.trajectory.duration() <= options_.dt; });
    if (all_instant && last_all_instant) {
      result.termination = Termination::kNoTaskAboveThreshold;
      result.termination_detail =
          "only task views where the robots stand are left, twice in a row (nothing to drive)";
      rec.t_end = team_.now();
      rec.frames_total = result.frames;
      result.intervals.push_back(rec);
      if (observer_) observer_->on_interval(rec);
      break;
    }
    last_all_instant = all_instant;
    for (const RobotPlan& p : plan.plans) {
      const int i = p.robot;
      rec.routes.push_back(planned_route(i, p.smoothing.trajectory));
      rec.routes.back().carried = p.carried;
      team_.follow(i, p.smoothing.trajectory);
      plans_[static_cast<std::size_t>(i)] = p.smoothing.trajectory;
      plan_t0_[static_cast<std::size_t>(i)] = team_.now();
      for (int t : p.tasks)
        result.dispatched.push_back({interval, i, plan.tasks.tasks[static_cast<std::size_t>(t)]});
    }
    for (int i = 0; i < team_.size(); ++i) {
      if (!planned[static_cast<std::size_t>(i)]) team_.stop(i);  // robots without tasks wait
    }
    const double t_plan = team_.now();
    const auto driven = [&] {
      double sum = 0.0;
      for (int i = 0; i < team_.size(); ++i) sum += team_.state(i).odometer_m;
      return sum;
    };
    const double driven_before = driven();
    const int frames_before = result.frames;
    execute(options_.horizon_s, planned, result);
    rec.t_end = team_.now();
    const bool still = driven() - driven_before < 0.01 && result.frames == frames_before;
    still_intervals = still ? still_intervals + 1 : 0;
    // The planned waits that fell before the interval ended (a replan drops the rest).
    for (const RobotPlan& p : plan.plans) {
      for (const CoordinationWait& w : p.waits) {
        const double done = std::min(w.duration, rec.t_end - (t_plan + w.t));
        if (done <= 1e-9) continue;
        result.waits.push_back({w.robot, w.where, t_plan + w.t, done});
        result.planned_wait_s += done;
      }
    }
    rec.frames_total = result.frames;
    result.intervals.push_back(rec);
    result.last_plan = std::move(plan);
    if (observer_) observer_->on_interval(result.intervals.back());
    if (still_intervals >= kStillIntervals) {
      result.termination = Termination::kNoTaskAboveThreshold;
      result.termination_detail = fmt::format(
          "the tasks left are out of reach: no robot drove and no frame was fused for {} "
          "intervals in a row",
          kStillIntervals);
      break;
    }
  }
  for (int i = 0; i < team_.size(); ++i) team_.stop(i);
  result.sim_time_s = team_.now();
  return result;
}

}  // namespace omtscan
