#include "scanner/loop/waste_accounting.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "core/error.hpp"

namespace omtscan {

std::string WasteOptions::validate() const {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(view_tolerance_m)) return "view_tolerance_m must be > 0";
  if (!positive(view_tolerance_rad)) return "view_tolerance_rad must be > 0";
  if (!positive(cell_m)) return "cell_m must be > 0";
  if (!(std::isfinite(revisit_after_s) && revisit_after_s >= 0.0))
    return "revisit_after_s must be >= 0";
  if (!(std::isfinite(same_target_m) && same_target_m >= 0.0)) return "same_target_m must be >= 0";
  return {};
}

namespace {

constexpr double kStill = 1e-6;  // m or rad per step below which a robot neither drove nor turned

// The interval a moment belongs to: the one with t_start < t <= t_end; -1 before the first
// (the initial turn) or after the last.
int interval_at(const std::vector<IntervalRecord>& intervals, double t) {
  const auto it = std::lower_bound(intervals.begin(), intervals.end(), t,
                                   [](const IntervalRecord& r, double v) { return r.t_end < v; });
  if (it == intervals.end() || !(t > it->t_start)) return -1;
  return static_cast<int>(it - intervals.begin());
}

struct RouteProgress {
  const PlannedRoute* route = nullptr;
  std::vector<double> reached_at;   // per view: when first taken (+inf: never)
  std::vector<double> first_known;  // per view: when a view of its target was first handed out
  /// The interval whose route holds the views: this one, or for a route carried over
  /// (asynchronous replanning) the interval that first handed them out.
  int origin = -1;
};

}  // namespace

WasteReport account_waste(const EpisodeResult& result, int robots,
                          const std::vector<std::pair<double, double>>& completeness,
                          const WasteOptions& options) {
  if (const std::string err = options.validate(); !err.empty())
    throw InvalidArgument("waste accounting: " + err);
  if (robots < 0) throw InvalidArgument("waste accounting: robots must be >= 0");
  const auto n = static_cast<std::size_t>(robots);
  const std::vector<IntervalRecord>& intervals = result.intervals;
  constexpr double kNever = std::numeric_limits<double>::infinity();

  // Routes by (interval, robot).
  std::vector<std::vector<RouteProgress>> progress(intervals.size(), std::vector<RouteProgress>(n));
  for (std::size_t k = 0; k < intervals.size(); ++k) {
    for (const PlannedRoute& r : intervals[k].routes) {
      if (r.robot < 0 || static_cast<std::size_t>(r.robot) >= n) continue;
      RouteProgress& p = progress[k][static_cast<std::size_t>(r.robot)];
      p.route = &r;
      const RouteProgress* before =
          k > 0 ? &progress[k - 1][static_cast<std::size_t>(r.robot)] : nullptr;
      if (r.carried && before && before->route) {
        p.origin = before->origin;  // the same views, handed out earlier
      } else {
        p.origin = static_cast<int>(k);
        p.reached_at.assign(r.views.size(), kNever);
      }
    }
  }
  // When each view's target was first handed out (to any robot): its target is that of the
  // dispatched task view at the same pose (its position when the record holds none).
  {
    struct Handed {
      Vec3 target;
      double t;
      double* first_known;
    };
    std::vector<Handed> handed;
    for (std::size_t k = 0; k < intervals.size(); ++k) {
      for (std::size_t r = 0; r < n; ++r) {
        RouteProgress& p = progress[k][r];
        if (!p.route || p.origin != static_cast<int>(k)) continue;
        p.first_known.assign(p.route->views.size(), intervals[k].t_start);
        for (std::size_t v = 0; v < p.route->views.size(); ++v) {
          const Pose2& view = p.route->views[v];
          Vec3 target{view.x, view.y, 0.0};
          for (const DispatchedView& d : result.dispatched)
            if (d.interval == intervals[k].index && d.robot == static_cast<int>(r) &&
                distance(d.view.view.position(), view.position()) < 1e-9 &&
                std::abs(angle_diff(d.view.view.theta, view.theta)) < 1e-9) {
              target = d.view.target;
              break;
            }
          handed.push_back({target, intervals[k].t_start, &p.first_known[v]});
        }
      }
    }
    for (Handed& h : handed)
      for (const Handed& o : handed)
        if (o.t < *h.first_known && (o.target - h.target).norm() <= options.same_target_m)
          *h.first_known = o.t;
  }
  // The route whose views robot r heads for in interval k (null: none).
  const auto views_of = [&](int k, std::size_t r) -> RouteProgress* {
    RouteProgress& p = progress[static_cast<std::size_t>(k)][r];
    return p.route ? &progress[static_cast<std::size_t>(p.origin)][r] : nullptr;
  };
  // Pass 1: when each view was taken (the robot at it, in the interval it was planned for).
  for (const PathSample& s : result.driven) {
    if (s.robot < 0 || static_cast<std::size_t>(s.robot) >= n) continue;
    // A sample at an interval's end is also where the next plan starts.
    const int k = interval_at(intervals, s.t);
    for (int j : {k, k + 1}) {
      if (j < 0 || j >= static_cast<int>(intervals.size())) continue;
      const IntervalRecord& rec = intervals[static_cast<std::size_t>(j)];
      if (j == k + 1 && !(std::abs(rec.t_start - s.t) < 1e-9)) continue;
      RouteProgress* p = views_of(j, static_cast<std::size_t>(s.robot));
      if (!p) continue;
      for (std::size_t v = 0; v < p->reached_at.size(); ++v) {
        if (p->reached_at[v] < kNever) continue;
        const Pose2& view = p->route->views[v];
        if (distance(Point2{s.x, s.y}, view.position()) <= options.view_tolerance_m &&
            std::abs(angle_diff(s.yaw, view.theta)) <= options.view_tolerance_rad)
          p->reached_at[v] = s.t;
      }
    }
  }

  WasteReport out;
  out.robots.assign(n, WasteTotals{});
  // Rows for every active robot of every interval.
  std::vector<std::vector<int>> row_of(intervals.size(), std::vector<int>(n, -1));
  for (std::size_t k = 0; k < intervals.size(); ++k) {
    for (const PlannerRobot& r : intervals[k].robots) {
      if (r.id < 0 || static_cast<std::size_t>(r.id) >= n) continue;
      IntervalWaste w;
      w.interval = intervals[k].index;
      w.robot = r.id;
      const RouteProgress& p = progress[k][static_cast<std::size_t>(r.id)];
      // A carried route's views (and its length) count where they were first handed out.
      if (p.route && p.origin == static_cast<int>(k)) {
        w.planned_m = p.route->length_m;
        w.views_planned = static_cast<int>(p.reached_at.size());
        for (double t : p.reached_at) (t < kNever ? w.views_taken : w.views_abandoned) += 1;
      }
      row_of[k][static_cast<std::size_t>(r.id)] = static_cast<int>(out.intervals.size());
      out.intervals.push_back(w);
    }
  }

  // Pass 2: every step of every robot, in time order.
  struct CellKey {
    long long x, y;
    bool operator==(const CellKey&) const = default;
  };
  struct CellHash {
    std::size_t operator()(const CellKey& c) const {
      return std::hash<long long>()(c.x * 73856093LL ^ c.y * 19349663LL);
    }
  };
  std::unordered_map<CellKey, double, CellHash> first_visit;
  const auto cell_of = [&](double x, double y) {
    return CellKey{static_cast<long long>(std::floor(x / options.cell_m)),
                   static_cast<long long>(std::floor(y / options.cell_m))};
  };
  std::vector<const PathSample*> last(n, nullptr);
  // The team's metres so far at each moment the curve needs (timeline order = time order).
  std::size_t next_point = 0;
  double team_m = 0.0;
  const double final_pct = completeness.empty() ? 0.0 : completeness.back().second;
  const auto curve_point = [&](double pct) {
    out.curve.push_back({team_m, final_pct > 0.0 ? std::clamp(pct / final_pct, 0.0, 1.0) : 0.0});
  };
  if (!completeness.empty()) out.curve.push_back({0.0, 0.0});
  for (const PathSample& s : result.driven) {
    while (next_point < completeness.size() && completeness[next_point].first < s.t - 1e-9)
      curve_point(completeness[next_point++].second);
    if (s.robot < 0 || static_cast<std::size_t>(s.robot) >= n) continue;
    const auto r = static_cast<std::size_t>(s.robot);
    const PathSample* a = last[r];
    last[r] = &s;
    const CellKey cell = cell_of(s.x, s.y);
    if (!a) {
      first_visit.try_emplace(cell, s.t);
      continue;
    }
    const double ds = distance(Point2{a->x, a->y}, Point2{s.x, s.y});
    const double turn = std::abs(angle_diff(s.yaw, a->yaw));
    const int k = interval_at(intervals, s.t);
    IntervalWaste* row = nullptr;
    if (k >= 0 && row_of[static_cast<std::size_t>(k)][r] >= 0)
      row = &out.intervals[static_cast<std::size_t>(row_of[static_cast<std::size_t>(k)][r])];
    WasteTotals& mine = out.robots[r];
    if (ds <= kStill && turn <= kStill) {
      if (row) {
        row->idle_s += s.t - a->t;
        mine.idle_s += s.t - a->t;
      }
      continue;
    }
    if (ds <= kStill) continue;  // a turn in place
    team_m += ds;
    mine.driven_m += ds;
    if (row) row->driven_m += ds;
    const auto [it, fresh] = first_visit.try_emplace(cell, s.t);
    if (!fresh && it->second < s.t - options.revisit_after_s) {
      mine.revisit_m += ds;
      // The view it heads for: the first not taken yet.
      if (const RouteProgress* p = k >= 0 ? views_of(k, r) : nullptr) {
        for (std::size_t v = 0; v < p->reached_at.size(); ++v) {
          if (p->reached_at[v] <= a->t) continue;
          (p->first_known[v] > it->second ? mine.revisit_found_later_m : mine.revisit_known_m) +=
              ds;
          break;
        }
      }
      continue;
    }
    // New floor: what the robot was heading for.
    double* bucket = &mine.other_m;
    if (k >= 0) {
      // The first view not taken yet; one the robot passed by without taking it does not count
      // when it took a later one (it was heading there).
      static const RouteProgress kNone;
      const RouteProgress* heading = views_of(k, r);
      const RouteProgress& p = heading ? *heading : kNone;
      for (double t : p.reached_at) {
        if (t <= a->t) continue;  // taken already
        bucket = &mine.abandoned_m;
        if (std::any_of(p.reached_at.begin(), p.reached_at.end(),
                        [&](double u) { return u > a->t && u < kNever; }))
          bucket = &mine.taken_m;
        break;
      }
    }
    *bucket += ds;
  }
  while (next_point < completeness.size()) curve_point(completeness[next_point++].second);

  for (const IntervalWaste& w : out.intervals) {
    WasteTotals& mine = out.robots[static_cast<std::size_t>(w.robot)];
    mine.views_planned += w.views_planned;
    mine.views_taken += w.views_taken;
    mine.views_abandoned += w.views_abandoned;
    mine.planned_m += w.planned_m;
  }
  for (const WasteTotals& m : out.robots) {
    out.total.driven_m += m.driven_m;
    out.total.taken_m += m.taken_m;
    out.total.abandoned_m += m.abandoned_m;
    out.total.revisit_m += m.revisit_m;
    out.total.revisit_found_later_m += m.revisit_found_later_m;
    out.total.revisit_known_m += m.revisit_known_m;
    out.total.other_m += m.other_m;
    out.total.views_planned += m.views_planned;
    out.total.views_taken += m.views_taken;
    out.total.views_abandoned += m.views_abandoned;
    out.total.idle_s += m.idle_s;
    out.total.planned_m += m.planned_m;
  }
  return out;
}

}  // namespace omtscan
