#include "scanner/loop/safety_layer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace omtscan {

void SafetyOptions::validate() const {
  const auto check = [](bool ok, const char* what) {
    if (!ok) throw InvalidArgument(std::string("SafetyOptions: ") + what);
  };
  check(radius > 0.0 && std::isfinite(radius), "radius must be > 0");
  check(stop_gap >= 0.0 && std::isfinite(stop_gap), "stop_gap must be >= 0");
  check(side_gap >= 0.0 && std::isfinite(side_gap), "side_gap must be >= 0");
  check(moving_lead_m >= 0.0 && std::isfinite(moving_lead_m), "moving_lead_m must be >= 0");
  check(pass_lookahead >= 0.0 && std::isfinite(pass_lookahead), "pass_lookahead must be >= 0");
  check(slow_gap >= 0.0 && std::isfinite(slow_gap), "slow_gap must be >= 0");
  check(min_speed_scale > 0.0 && min_speed_scale <= 1.0, "min_speed_scale must be in (0, 1]");
  check(deadlock_s > 0.0 && std::isfinite(deadlock_s), "deadlock_s must be > 0");
}

SafetyLayer::SafetyLayer(std::size_t robots, SafetyOptions options)
    : options_(options),
      agents_(robots),
      known_(robots, 0),
      blocker_(robots, -1),
      held_s_(robots, 0.0),
      wait_s_(robots, 0.0) {
  options_.validate();
}

namespace {
// A teammate at offset v from a robot moving along unit direction d lies in the corridor the
// robot's disc sweeps ahead (grown by the teammate's disc and `side`): ahead, and nearer the line
// of the move than that half-width. Driving straight on never brings the discs closer than the
// teammate's distance from the line, so one beside the corridor is no reason to stop.
bool in_corridor(Point2 d, Point2 v, double half_width) {
  return d.dot(v) > 0.0 && std::abs(d.x * v.y - d.y * v.x) < half_width;
}
}  // namespace

// j is in i's way: within the stop distance and in the corridor of i's next move (wider by the
// moving lead for a teammate on the move: where it will be is not where it is). Two robots that
// already stand closer than the corridor's half-width (a start cluster) may still move apart or
// alongside, closing in by no more than kCreep, and never nearer than kCreep beyond touching: the
// coordination stage lets such a pair keep the distance it has (keep_apart), and the two rules
// must agree or the pair waits for ever.
bool SafetyLayer::in_way(std::size_t i, std::size_t j) const {
  constexpr double kCreep = 0.005;  // m
  const SafetyAgent& a = agents_[i];
  if (!a.direction || !known_[j]) return false;
  const Point2 v = agents_[j].position - a.position;
  const double d = v.norm();
  const bool moving = agents_[j].direction.has_value();
  if (d >= options_.stop_distance(moving)) return false;
  const double touch = 2.0 * options_.radius;
  const double half =
      std::min(corridor_half_width(moving), std::max(d - kCreep, touch + 2.0 * kCreep));
  return in_corridor(*a.direction, v, half);
}

int SafetyLayer::decide(std::size_t i, const Clearance& clearance) {
  int b = -1;
  for (std::size_t j = 0; j < agents_.size() && b < 0; ++j) {
    if (j == i || !in_way(i, j)) continue;
    // Each in the other's way: the lower id goes first, if its way ahead keeps clear of the
    // other (which then holds where it is); head-on neither can, and both hold.
    if (in_way(j, i) && i < j &&
        clearance(i, agents_[j].position, options_.pass_lookahead) >= options_.stop_distance(false))
      continue;
    b = static_cast<int>(j);
  }
  blocker_[i] = b;
  return b;
}

void SafetyLayer::decide_all(const Clearance& clearance) {
  for (std::size_t i = 0; i < agents_.size(); ++i) decide(i, clearance);  // reads no blocker
}

double SafetyLayer::speed_scale(std::size_t i) const {
  if (blocker_.at(i) >= 0) return 0.0;
  const SafetyAgent& a = agents_[i];
  if (!a.direction || options_.slow_gap <= 0.0) return 1.0;
  double scale = 1.0;
  for (std::size_t j = 0; j < agents_.size(); ++j) {
    if (j == i || !known_[j]) continue;
    const Point2 v = agents_[j].position - a.position;
    if (!in_corridor(*a.direction, v, corridor_half_width(agents_[j].direction.has_value())))
      continue;  // behind or beside
    const double into =
        (v.norm() - options_.stop_distance(agents_[j].direction.has_value())) / options_.slow_gap;
    if (into < 1.0) scale = std::min(scale, std::max(options_.min_speed_scale, into));
  }
  return scale;
}

int SafetyLayer::touching(std::size_t i, double slack) const {
  for (std::size_t j = 0; j < agents_.size(); ++j) {
    if (j == i || !known_[j]) continue;
    if (distance(agents_[j].position, agents_.at(i).position) < 2.0 * options_.radius + slack)
      return static_cast<int>(j);
  }
  return -1;
}

bool SafetyLayer::account(std::size_t i, double dt) {
  const int b = blocker_.at(i);
  if (b < 0) {
    held_s_[i] = 0.0;
    return false;
  }
  wait_s_[i] += dt;
  // Waiting for a teammate that is on its way clears by itself; waiting for one that stands still
  // (parked, or holding itself: head-on) does not.
  const auto bj = static_cast<std::size_t>(b);
  const bool stuck = !agents_[bj].direction || blocker_[bj] >= 0;
  held_s_[i] = stuck ? held_s_[i] + dt : 0.0;
  if (held_s_[i] <= options_.deadlock_s) return false;
  held_s_[i] = 0.0;
  return true;
}

}  // namespace omtscan
