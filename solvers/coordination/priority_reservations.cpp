#include "solvers/coordination/priority_reservations.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "core/error.hpp"

namespace omtscan {

const EnumNames<CoordinationPriority>& coordination_priority_names() {
  static const EnumNames<CoordinationPriority> names(
      "coordination priority",
      {{CoordinationPriority::kLongestFirst, "longest_first"}, {CoordinationPriority::kId, "id"}});
  return names;
}

std::string PriorityReservationsOptions::validate() const {
  if (restarts < 0) return fmt::format("restarts must be >= 0 (is {})", restarts);
  if (max_expansions < 1) return fmt::format("max_expansions must be >= 1 (is {})", max_expansions);
  return {};
}

PriorityReservations::PriorityReservations(PriorityReservationsOptions options)
    : options_(options) {
  if (const std::string why = options_.validate(); !why.empty())
    throw InvalidArgument("priority_reservations: " + why);
}

namespace {

// A reserved robot: its centre at every checked instant 0..K and the box it sweeps.
struct Reserved {
  std::size_t index = 0;  // in the problem
  std::vector<Point2> at;
  Point2 lo{}, hi{};
};

Reserved reserve(const CoordinationProblem& problem, std::size_t i, const TimedTrajectory& t) {
  Reserved r;
  r.index = i;
  const int steps = problem.steps();
  r.at.reserve(static_cast<std::size_t>(steps) + 1);
  r.lo = r.hi = problem.robots[i].position;
  for (int k = 0; k <= steps; ++k) {
    const Point2 p = position_at(problem.robots[i], t, k * problem.time_step);
    r.at.push_back(p);
    r.lo = {std::min(r.lo.x, p.x), std::min(r.lo.y, p.y)};
    r.hi = {std::max(r.hi.x, p.x), std::max(r.hi.y, p.y)};
  }
  return r;
}

// Whether robot `self` may stand at p at instant k, given the reservations near it.
class Clearance {
 public:
  Clearance(const CoordinationProblem& problem, std::size_t self,
            const std::vector<Reserved>& reserved, Point2 lo, Point2 hi) {
    for (const Reserved& r : reserved) {
      const double keep = problem.keep_apart(self, r.index);
      if (r.hi.x + keep < lo.x || r.lo.x - keep > hi.x || r.hi.y + keep < lo.y ||
          r.lo.y - keep > hi.y)
        continue;
      near_.push_back(&r);
      keep2_.push_back(keep * keep - 1e-12);
    }
  }
  bool empty() const { return near_.empty(); }
  bool free(Point2 p, int k) const {
    for (std::size_t n = 0; n < near_.size(); ++n) {
      if (squared_distance(p, near_[n]->at[static_cast<std::size_t>(k)]) < keep2_[n]) return false;
    }
    return true;
  }

 private:
  std::vector<const Reserved*> near_;
  std::vector<double> keep2_;
};

struct Retimed {
  bool ok = false;
  TimedTrajectory trajectory;
  std::vector<CoordinationWait> waits;
  double wait_s = 0.0;
};

// The trajectory `t` with a wait of `duration` inserted at each own time `tau` (sorted).
TimedTrajectory insert_waits(const TimedTrajectory& t,
                             const std::vector<std::pair<double, double>>& waits) {
  TimedTrajectory out;
  double shift = 0.0;
  std::size_t w = 0;
  const auto hold = [&](TrajectoryPoint q, double duration) {
    q.t += shift + duration;
    q.task = -1;
    out.points.push_back(q);
    shift += duration;
  };
  for (const TrajectoryPoint& p : t.points) {
    while (w < waits.size() && waits[w].first < p.t - 1e-12) {
      TrajectoryPoint q = t.at(waits[w].first);
      q.t += shift;
      out.points.push_back(q);
      hold(t.at(waits[w].first), waits[w].second);
      ++w;
    }
    TrajectoryPoint q = p;
    q.t += shift;
    out.points.push_back(q);
    if (w < waits.size() && std::abs(waits[w].first - p.t) <= 1e-12) {
      hold(p, waits[w].second);
      ++w;
    }
  }
  return out;
}

// The schedule along the robot's own path that gets furthest within the horizon (earliest
// arrival when it gets to the end), waiting as late as possible before each conflict.
Retimed retime(const CoordinationProblem& problem, std::size_t self,
               const std::vector<Reserved>& reserved) {
  const CoordinationRobot& robot = problem.robots[self];
  const TimedTrajectory& traj = robot.trajectory;
  const double dt = problem.time_step;
  const int K = problem.steps();
  const double D = traj.duration();
  const int M = static_cast<int>(std::ceil(D / dt - 1e-9));
  const int J = std::min(M, K);  // the furthest sample the horizon reaches
  std::vector<Point2> P(static_cast<std::size_t>(J) + 1);
  Point2 lo = robot.position, hi = robot.position;
  for (int j = 0; j <= J; ++j) {
    P[static_cast<std::size_t>(j)] = position_at(robot, traj, std::min(j * dt, D));
    const Point2 p = P[static_cast<std::size_t>(j)];
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  Retimed out;
  const Clearance clear(problem, self, reserved, lo, hi);
  if (clear.empty()) {
    out.ok = true;
    out.trajectory = traj;
    return out;
  }
  // par[k][j]: 0 unreachable, 1 reached by waiting (or the start), 2 by moving.
  const std::size_t W = static_cast<std::size_t>(J) + 1;
  std::vector<std::uint8_t> par((static_cast<std::size_t>(K) + 1) * W, 0);
  const auto at = [&](int k, int j) -> std::uint8_t& {
    return par[static_cast<std::size_t>(k) * W + static_cast<std::size_t>(j)];
  };
  if (!clear.free(P[0], 0)) return out;
  at(0, 0) = 1;
  int last_layer = 0;
  for (int k = 1; k <= K; ++k) {
    bool any = false;
    for (int j = 0; j <= std::min(k, J); ++j) {
      const bool by_wait = at(k - 1, j) != 0;
      const bool by_move = j > 0 && at(k - 1, j - 1) != 0;
      if (!by_wait && !by_move) continue;
      if (!clear.free(P[static_cast<std::size_t>(j)], k)) continue;
      at(k, j) = by_wait ? 1 : 2;
      any = true;
    }
    if (!any) return out;  // every schedule along the path runs into a reservation
    last_layer = k;
  }
  int j = J;
  while (j >= 0 && at(last_layer, j) == 0) --j;
  if (j < 0) return out;
  // Back from (K, j): schedule[k] = the sample at instant k.
  std::vector<int> schedule(static_cast<std::size_t>(K) + 1);
  for (int k = K; k >= 0; --k) {
    schedule[static_cast<std::size_t>(k)] = j;
    if (k > 0 && at(k, j) == 2) --j;
  }
  std::vector<std::pair<double, double>> waits;  // own time, duration
  for (int k = 1; k <= K; ++k) {
    const int s = schedule[static_cast<std::size_t>(k)];
    if (s != schedule[static_cast<std::size_t>(k) - 1] || s >= M) continue;
    const double tau = s * dt;
    // The schedule never goes back: wait steps at one sample are consecutive.
    if (!waits.empty() && std::abs(waits.back().first - tau) < 1e-12) {
      waits.back().second += dt;
    } else {
      waits.emplace_back(tau, dt);
      out.waits.push_back({robot.id, P[static_cast<std::size_t>(s)], (k - 1) * dt, 0.0});
    }
    out.waits.back().duration += dt;
    out.wait_s += dt;
  }
  out.trajectory = waits.empty() ? traj : insert_waits(traj, waits);
  out.ok = true;
  return out;
}

// Replanned in space-time on the free cells: the earliest place the robot can reach, never
// closer to a reservation than it must keep, and then stay on until the horizon. Each search
// step lasts m instants and hops to any free cell within the distance the robot covers meanwhile
// (so the detour goes at the robot's speed), along a straight segment over free cells.
std::optional<TimedTrajectory> detour(const CoordinationProblem& problem, std::size_t self,
                                      const std::vector<Reserved>& reserved, int max_nodes) {
  if (!problem.free) return std::nullopt;
  const TraversableGrid& grid = *problem.free;
  const CoordinationRobot& robot = problem.robots[self];
  const GridGeometry& g = grid.geometry();
  const double dt = problem.time_step;
  const int K = problem.steps();
  const int m =
      std::max(1, static_cast<int>(std::ceil(2.0 * g.resolution / (robot.speed * dt) - 1e-9)));
  const int layers = K / m;
  if (layers < 1) return std::nullopt;
  const double hop = robot.speed * m * dt;
  const double reach = hop * layers + g.resolution;
  const Clearance clear(problem, self, reserved, robot.position - Point2{reach, reach},
                        robot.position + Point2{reach, reach});
  const auto start = g.checked_cell(robot.position);
  if (!start) return std::nullopt;
  std::vector<std::pair<int, int>> offsets;
  const int span = static_cast<int>(std::floor(hop / g.resolution));
  for (int dy = -span; dy <= span; ++dy)
    for (int dx = -span; dx <= span; ++dx)
      if (std::hypot(dx, dy) * g.resolution <= hop + 1e-9) offsets.emplace_back(dx, dy);
  const auto segment_free = [&](Point2 p, Point2 q) {
    const int n = 1 + static_cast<int>(std::ceil(2.0 * distance(p, q) / g.resolution));
    for (int s = 0; s <= n; ++s) {
      const auto c = g.checked_cell(p + (q - p) * (static_cast<double>(s) / n));
      if (!c || grid[*c] == 0) return false;
    }
    return true;
  };
  // Whether the robot may go from p (at instant k0 - 1) to q (at k0 - 1 + m) in a straight line.
  const auto move_clear = [&](Point2 p, Point2 q, int k0) {
    for (int s = 1; s <= m; ++s)
      if (!clear.free(p + (q - p) * (static_cast<double>(s) / m), k0 - 1 + s)) return false;
    return true;
  };
  const auto parks_from = [&](Point2 p, int k) {
    for (; k <= K; ++k)
      if (!clear.free(p, k)) return false;
    return true;
  };
  struct Node {
    std::size_t cell;
    Point2 at;
    int parent;
  };
  std::vector<Node> nodes{{g.index(*start), robot.position, -1}};
  std::vector<int> frontier{0};
  std::vector<int> seen(grid.size(), -1);
  for (int l = 1; l <= layers; ++l) {
    std::vector<int> next;
    const int k0 = (l - 1) * m + 1, k1 = l * m;
    for (int f : frontier) {
      const Node node = nodes[static_cast<std::size_t>(f)];
      const Cell c = g.cell_of_index(node.cell);
      for (const auto& [dx, dy] : offsets) {
        const Cell n{c.ix + dx, c.iy + dy};
        if (!g.in_bounds(n) || grid[n] == 0) continue;
        const std::size_t idx = g.index(n);
        if (seen[idx] == l) continue;
        // Staying keeps the exact position (the start is not a cell centre).
        const Point2 q = (dx == 0 && dy == 0) ? node.at : g.cell_center(n);
        if (!segment_free(node.at, q) || !move_clear(node.at, q, k0)) continue;
        seen[idx] = l;
        nodes.push_back({idx, q, f});
        next.push_back(static_cast<int>(nodes.size()) - 1);
        if (parks_from(q, k1)) {
          std::vector<Point2> chain;
          for (int at = static_cast<int>(nodes.size()) - 1; at >= 0;
               at = nodes[static_cast<std::size_t>(at)].parent)
            chain.push_back(nodes[static_cast<std::size_t>(at)].at);
          std::reverse(chain.begin(), chain.end());
          TimedTrajectory t;
          // A robot making way looks where it goes; one leaving its path keeps its yaw.
          const Point2 way = chain.back() - chain.front();
          const double yaw = robot.trajectory.points.empty() ? std::atan2(way.y, way.x)
                                                             : robot.trajectory.points.front().yaw;
          for (std::size_t s = 0; s < chain.size(); ++s)
            t.points.push_back({static_cast<double>(s) * m * dt, chain[s].x, chain[s].y, yaw, -1});
          return t;
        }
        if (static_cast<int>(nodes.size()) >= max_nodes) return std::nullopt;
      }
    }
    if (next.empty()) return std::nullopt;
    frontier = std::move(next);
  }
  return std::nullopt;
}

// Where a robot without work goes to be out of the moving robots' ways: the nearest free cell
// (8-connected, no corner cutting, within kMakeWayReach of path) whose centre keeps two radii and
// the margin from every point the moving robots' trajectories pass within the horizon, and from
// every other robot and every place already chosen; the way there avoids the other robots too
// (beside its own start: comes no closer to any than it stands). Timed at its speed, the camera
// looking where it goes.
std::optional<TimedTrajectory> make_way(const CoordinationProblem& problem, std::size_t self,
                                        const std::vector<Point2>& swept,
                                        const std::vector<Point2>& others) {
  constexpr double kMakeWayReach = 6.0;  // m of path searched
  if (!problem.free) return std::nullopt;
  const TraversableGrid& grid = *problem.free;
  const GridGeometry& g = grid.geometry();
  const CoordinationRobot& robot = problem.robots[self];
  const auto start = g.checked_cell(robot.position);
  if (!start) return std::nullopt;
  const double keep = 2.0 * robot.radius + problem.safety_margin;
  const auto near_any = [&](Point2 c, const std::vector<Point2>& pts, double d) {
    for (Point2 q : pts)
      if (squared_distance(c, q) < d * d) return true;
    return false;
  };
  // Beside its start a robot in a crowd may pass teammates closer than `keep`, but never closer
  // than it stands now (what keep_apart asks): it leaves the crowd, it does not push into it.
  const auto approaches = [&](Point2 from, Point2 to, const std::vector<Point2>& pts) {
    for (Point2 q : pts)  // the closest point of the step, not only its end
      if (distance_to_segment(q, from, to) < std::min(keep, distance(robot.position, q) - 1e-6))
        return true;
    return false;
  };
  std::vector<int> parent(grid.size(), -2);
  std::vector<double> dist(grid.size(), 0.0);
  std::vector<std::size_t> queue{g.index(*start)};
  parent[queue.front()] = -1;
  constexpr int kDx[] = {1, -1, 0, 0, 1, 1, -1, -1};
  constexpr int kDy[] = {0, 0, 1, -1, 1, -1, 1, -1};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t ci = queue[head];
    const Cell c = g.cell_of_index(ci);
    const Point2 p = g.cell_center(c);
    if (head > 0 && !near_any(p, swept, keep + g.resolution) && !near_any(p, others, keep)) {
      std::vector<Point2> chain;
      for (int at = static_cast<int>(ci); at >= 0; at = parent[static_cast<std::size_t>(at)])
        chain.push_back(g.cell_center(g.cell_of_index(static_cast<std::size_t>(at))));
      chain.back() = robot.position;  // the start is where the robot stands, not its cell centre
      std::reverse(chain.begin(), chain.end());
      const Point2 way = chain.back() - chain.front();
      const double yaw = std::atan2(way.y, way.x);
      TimedTrajectory t;
      double now = 0.0;
      t.points.push_back({0.0, chain[0].x, chain[0].y, yaw, -1});
      for (std::size_t k = 1; k < chain.size(); ++k) {
        now += distance(chain[k - 1], chain[k]) / robot.speed;
        t.points.push_back({now, chain[k].x, chain[k].y, yaw, -1});
      }
      return t;
    }
    for (int a = 0; a < 8; ++a) {
      const Cell n{c.ix + kDx[a], c.iy + kDy[a]};
      if (!g.in_bounds(n) || grid[n] == 0) continue;
      if (a >= 4 && (grid[Cell{c.ix + kDx[a], c.iy}] == 0 || grid[Cell{c.ix, c.iy + kDy[a]}] == 0))
        continue;
      const std::size_t ni = g.index(n);
      if (parent[ni] != -2) continue;
      const double d = dist[ci] + g.resolution * (a >= 4 ? std::sqrt(2.0) : 1.0);
      if (d > kMakeWayReach) continue;
      const Point2 q = g.cell_center(n);
      if (distance(q, robot.position) > robot.radius + g.resolution) {
        if (near_any(q, others, keep)) continue;
      } else if (approaches(head == 0 ? robot.position : p, q, others)) {
        continue;
      }
      parent[ni] = static_cast<int>(ci);
      dist[ni] = d;
      queue.push_back(ni);
    }
  }
  return std::nullopt;
}

struct Attempt {
  CoordinationResult result;
  int unresolved = 0;
  int needed_help = -1;  // problem index of the first robot that needed a detour or kept a conflict
};

Attempt run_order(const CoordinationProblem& problem, const std::vector<std::size_t>& order,
                  const PriorityReservationsOptions& options) {
  Attempt out;
  CoordinationResult& r = out.result;
  const std::size_t n = problem.robots.size();
  r.trajectories.assign(n, {});
  std::vector<Reserved> reserved;
  reserved.reserve(n);
  std::vector<std::size_t> movable;
  for (std::size_t i = 0; i < n; ++i) {
    if (problem.robots[i].moving()) continue;
    if (problem.robots[i].movable) {
      movable.push_back(i);
      continue;
    }
    reserved.push_back(reserve(problem, i, {}));
    r.order.push_back(problem.robots[i].id);
  }
  // Robots without work reserve next: where they stand, or - when a moving robot's trajectory
  // comes over them - a way out of it, which the moving robots then wait for.
  std::vector<Point2> swept;
  for (std::size_t i : order) {
    const CoordinationRobot& m = problem.robots[i];
    for (double t = 0.0; t <= problem.horizon_s + 1e-9; t += problem.time_step)
      swept.push_back(position_at(m, m.trajectory, t));
  }
  std::vector<Point2> taken;  // where every robot but the one at hand stands or goes
  for (std::size_t i = 0; i < n; ++i) taken.push_back(problem.robots[i].position);
  for (std::size_t i : movable) {
    r.order.push_back(problem.robots[i].id);
    const CoordinationRobot& b = problem.robots[i];
    const double keep = 2.0 * b.radius + problem.safety_margin;
    bool in_way = false;
    for (Point2 q : swept) in_way = in_way || squared_distance(q, b.position) < keep * keep;
    if (in_way && options.replan) {
      std::vector<Point2> others;
      for (std::size_t j = 0; j < taken.size(); ++j)
        if (j != i) others.push_back(taken[j]);
      if (std::optional<TimedTrajectory> w = make_way(problem, i, swept, others)) {
        taken[i] = {w->points.back().x, w->points.back().y};
        r.trajectories[i] = std::move(*w);
        ++r.replans;
      }
    }
    reserved.push_back(reserve(problem, i, r.trajectories[i]));
  }
  for (std::size_t i : order) {
    const CoordinationRobot& robot = problem.robots[i];
    r.order.push_back(robot.id);
    Retimed t = retime(problem, i, reserved);
    if (t.ok) {
      r.trajectories[i] = std::move(t.trajectory);
      r.waits.insert(r.waits.end(), t.waits.begin(), t.waits.end());
      r.wait_s += t.wait_s;
    } else {
      if (out.needed_help < 0) out.needed_help = static_cast<int>(i);
      std::optional<TimedTrajectory> d;
      if (options.replan) d = detour(problem, i, reserved, options.max_expansions);
      if (d) {
        r.trajectories[i] = std::move(*d);
        ++r.replans;
      } else {
        r.trajectories[i] = robot.trajectory;  // left to the reactive safety layer
        ++out.unresolved;
      }
    }
    reserved.push_back(reserve(problem, i, r.trajectories[i]));
  }
  // What the whole schedule leaves (a way out of a crowd counts too): the order with fewer wins.
  const int left =
      static_cast<int>(footprint_conflicts(problem, r.trajectories, problem.time_step).size());
  out.unresolved = std::max(out.unresolved, left);
  return out;
}

bool better(const Attempt& a, const Attempt& b) {
  if (a.unresolved != b.unresolved) return a.unresolved < b.unresolved;
  if (a.result.replans != b.result.replans) return a.result.replans < b.result.replans;
  return a.result.wait_s < b.result.wait_s - 1e-9;
}

}  // namespace

CoordinationResult PriorityReservations::solve(const CoordinationProblem& problem) const {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < problem.robots.size(); ++i)
    if (problem.robots[i].moving()) order.push_back(i);
  const auto& robots = problem.robots;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (options_.priority == CoordinationPriority::kLongestFirst) {
      const double da = robots[a].trajectory.duration(), db = robots[b].trajectory.duration();
      if (std::abs(da - db) > 1e-9) return da > db;
    }
    return robots[a].id < robots[b].id;
  });
  Attempt best = run_order(problem, order, options_);
  Attempt last = best;
  int tries = 1;
  for (int restart = 0; restart < options_.restarts && last.needed_help >= 0; ++restart) {
    // The robot that needed help goes first; the others keep their relative order.
    const auto help = static_cast<std::size_t>(last.needed_help);
    std::erase(order, help);
    order.insert(order.begin(), help);
    last = run_order(problem, order, options_);
    ++tries;
    if (better(last, best)) best = last;
  }
  CoordinationResult r = std::move(best.result);
  r.summary = SolveSummary::success(
      "priority_reservations", tries,
      fmt::format("{} waits ({:.1f} robot-s), {} detours, {} left to the safety layer; {} orders "
                  "tried",
                  r.waits.size(), r.wait_s, r.replans, best.unresolved, tries));
  if (best.unresolved > 0) r.summary.status = SolveStatus::kApproximate;
  return r;
}

}  // namespace omtscan
