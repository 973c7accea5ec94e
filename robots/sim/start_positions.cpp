#include "robots/sim/start_positions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace omtscan::sim {

void StartPlacementOptions::validate() const {
  auto positive = [](double v, const char* field) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw InvalidArgument(std::string("StartPlacementOptions.") + field +
                            " must be finite and > 0");
    }
  };
  positive(spread, "spread");
  positive(robot_radius, "robot_radius");
  if (!(clearance_radius >= robot_radius) || !std::isfinite(clearance_radius)) {
    throw InvalidArgument("StartPlacementOptions.clearance_radius must be >= robot_radius");
  }
  if (min_clearance_radius &&
      (!(*min_clearance_radius >= robot_radius) || !std::isfinite(*min_clearance_radius))) {
    throw InvalidArgument("StartPlacementOptions.min_clearance_radius must be >= robot_radius");
  }
  if (!(separation >= 0.0) || !std::isfinite(separation)) {
    throw InvalidArgument("StartPlacementOptions.separation must be finite and >= 0");
  }
  if (attempts_per_robot < 1)
    throw InvalidArgument("StartPlacementOptions.attempts_per_robot must be >= 1");
  if (restarts < 1) throw InvalidArgument("StartPlacementOptions.restarts must be >= 1");
}

std::vector<Pose2> place_robots(int count, Point2 start, const GroundTruthMap& map,
                                const DiscCollider& collider, const StartPlacementOptions& o,
                                Rng& rng) {
  if (count < 1)
    throw InvalidArgument("place_robots: count must be >= 1, got " + std::to_string(count));
  o.validate();
  const ReachableArea reach = reachable_free_area(map, start, o.robot_radius, o.spread);
  if (!reach.start_found) {
    throw Error(
        fmt::format("cannot place robots: no free floor with {:.2f} m clearance within {:.2f} m "
                    "of the start point ({:.2f}, {:.2f})",
                    o.robot_radius, o.spread, start.x, start.y));
  }
  const double min_gap = 2.0 * o.robot_radius + o.separation;
  std::size_t best = 0;
  // The preferred clearance first; when the robots do not fit, less, down to the minimum.
  const double lowest =
      std::min(o.clearance_radius, o.min_clearance_radius.value_or(o.clearance_radius));
  for (double clearance = o.clearance_radius;; clearance = std::max(lowest, clearance - 0.05)) {
    for (int restart = 0; restart < o.restarts; ++restart) {
      std::vector<Pose2> placed;
      while (static_cast<int>(placed.size()) < count) {
        bool ok = false;
        for (int attempt = 0; attempt < o.attempts_per_robot && !ok; ++attempt) {
          const double r = o.spread * std::sqrt(rng.uniform());
          const double a = rng.uniform(-kPi, kPi);
          const Point2 p{start.x + r * std::cos(a), start.y + r * std::sin(a)};
          const auto cell = map.geometry().checked_cell(p);
          if (!cell || !reach.centres[*cell]) continue;
          bool apart = true;
          for (const Pose2& q : placed) apart = apart && distance(p, q.position()) >= min_gap;
          if (!apart || collider.collides(p, clearance)) continue;
          placed.push_back({p.x, p.y, o.random_yaw ? rng.uniform(-kPi, kPi) : 0.0});
          ok = true;
        }
        if (!ok) break;
      }
      if (static_cast<int>(placed.size()) == count) return placed;
      best = std::max(best, placed.size());
    }
    if (clearance <= lowest) break;
  }
  throw Error(
      fmt::format("cannot place {} robots within {:.2f} m of ({:.2f}, {:.2f}) with {:.2f} m "
                  "clearance and {:.2f} m apart: at most {} fitted in {} tries",
                  count, o.spread, start.x, start.y, lowest, min_gap, best, o.restarts));
}

}  // namespace omtscan::sim
