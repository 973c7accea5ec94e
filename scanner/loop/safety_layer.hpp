// The reactive safety layer under every plan, the same rule in the simulator (SimTeam, at each
// motion step) and on real robots (the Turtlebot control loop): a robot holds while a teammate is
// within a stop distance ahead of its next move (in the corridor its disc sweeps along its heading,
// grown by the teammate's disc and side_gap) and goes on when the way is clear; beyond the stop
// distance it may slow over a band (`slow_gap`). Of two robots each in the other's way, the lower
// id goes first when its path over the next pass_lookahead m keeps clear of the other (a
// crossing); head-on neither can and both hold. A robot held for deadlock_s by a teammate that
// stands still (parked, or holding itself) is reported so the caller stops it and the loop
// replans. Knows no ROS and no clock: callers pass positions, directions and dt.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "core/geometry.hpp"

namespace omtscan {

struct SafetyOptions {
  double radius = 0.18;   // m, every robot's disc
  double stop_gap = 0.1;  // m beyond touching (robots.stop_gap)
  /// m beyond touching that a move alongside a teammate keeps: a teammate whose centre is farther
  /// than 2 radius + side_gap from the line of the move is beside it, not in its way (two robots
  /// of a start cluster closer than the stop distance can still leave sideways).
  double side_gap = 0.05;
  double moving_lead_m = 0.0;    // m added to the stop distance when the teammate is moving
  double pass_lookahead = 1.5;   // m of its path the robot that goes first must have clear
  double slow_gap = 0.0;         // m beyond the stop distance over which the speed falls to 0
  double min_speed_scale = 0.2;  // the slowest a robot in the band drives (fraction of speed)
  double deadlock_s = 3.0;       // s held by a teammate that stands still before it is reported
  /// Throws InvalidArgument naming the violated constraint.
  void validate() const;
  double stop_distance(bool teammate_moving) const {
    return 2.0 * radius + stop_gap + (teammate_moving ? moving_lead_m : 0.0);
  }
};

/// A robot as the layer sees it.
struct SafetyAgent {
  Point2 position{};
  std::optional<Point2> direction;  // unit direction of its next move; none: it stands still
};

class SafetyLayer {
 public:
  /// The clearance of robot `i`'s path over the next `metres` from point `p` (its own position
  /// included), m; +inf without a path.
  using Clearance = std::function<double(std::size_t i, Point2 p, double metres)>;

  SafetyLayer(std::size_t robots, SafetyOptions options);

  const SafetyOptions& options() const { return options_; }
  /// Robot i's state now. A robot never set is not seen (no pose yet).
  void set(std::size_t i, const SafetyAgent& agent) {
    agents_.at(i) = agent;
    known_[i] = 1;
  }

  /// Whom robot i holds for now (-1: it goes), from every robot's last state; remembered.
  int decide(std::size_t i, const Clearance& clearance);
  /// decide() for every robot, on the same states.
  void decide_all(const Clearance& clearance);
  int blocker(std::size_t i) const { return blocker_.at(i); }
  /// The fraction of its speed robot i may drive at: 0 while held, falling from 1 to
  /// min_speed_scale over the slow band before the nearest teammate ahead, 1 otherwise.
  double speed_scale(std::size_t i) const;
  /// Books dt of robot i's last decision. True when it has now been held deadlock_s by a teammate
  /// that stands still: the caller stops it (its hold clock starts again).
  bool account(std::size_t i, double dt);
  double wait_s(std::size_t i) const { return wait_s_.at(i); }  // held in all, s
  /// A teammate whose disc is within `slack` of touching robot i's, -1 if none (what a bumper
  /// press next to a teammate was).
  int touching(std::size_t i, double slack) const;

 private:
  bool in_way(std::size_t i, std::size_t j) const;
  double corridor_half_width(bool teammate_moving) const {
    return 2.0 * options_.radius + options_.side_gap +
           (teammate_moving ? options_.moving_lead_m : 0.0);
  }

  SafetyOptions options_;
  std::vector<SafetyAgent> agents_;
  std::vector<char> known_;
  std::vector<int> blocker_;
  std::vector<double> held_s_;  // held without a break by a teammate that stands still
  std::vector<double> wait_s_;
};

}  // namespace omtscan
