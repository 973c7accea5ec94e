// The coordination problem (between smoothing and execution): every robot's timed trajectory for
// the interval, and the robots that stand still. A solution retimes (waits inserted) or replaces
// trajectories so that no two robots' footprints - discs grown by a safety margin - overlap at
// any time within the horizon. Positions are sampled every time_step; between samples a robot
// moves at most speed * time_step, which the margin covers.
#pragma once

#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "formulations/grid/geodesic.hpp"
#include "formulations/smoothing/camera_trajectory.hpp"

namespace omtscan {

struct CoordinationRobot {
  int id = 0;            // team id
  Point2 position{};     // where it stands now
  double radius = 0.18;  // m
  double speed = 0.3;    // m/s
  /// What it is to follow from now (t = 0, its first point at `position`); empty: it stands still
  /// for the whole horizon (idle, stalled or without tasks) and holds its cells.
  TimedTrajectory trajectory;
  /// Standing still but free to be sent out of the way (an active robot without tasks); false: it
  /// holds its cells whatever happens (stalled, unresponsive).
  bool movable = false;
  bool moving() const { return !trajectory.points.empty(); }
};

struct CoordinationProblem {
  std::vector<CoordinationRobot> robots;
  double safety_margin = 0.15;  // m between two discs, beyond touching
  double time_step = 0.1;       // s between checked instants
  double horizon_s = 20.0;      // s checked from now (the loop replans at least this often)
  /// Cells a robot's disc may occupy (for replanning in space-time); may be null (waits only).
  const TraversableGrid* free = nullptr;

  /// Empty when well formed, else the broken field and why.
  std::string validate() const;
  /// Throws InvalidArgument with validate()'s message when the problem is not well formed.
  void require_valid() const;

  /// The least centre distance robots a and b (indices) must keep: two radii plus the margin, or,
  /// for two that stand closer now (a start cluster), what they have now (they may not close in).
  double keep_apart(std::size_t a, std::size_t b) const;
  int steps() const;  // checked instants after now: ceil(horizon_s / time_step)
};

/// Where a robot is at time t (s from now): on its trajectory, parked at its end after it, or at
/// `position` when it stands still.
Point2 position_at(const CoordinationRobot& robot, const TimedTrajectory& trajectory, double t);

/// Two robots' footprints overlapping: the first checked instant of each such pair.
struct FootprintConflict {
  int a = -1, b = -1;  // team ids, a < b
  double t = 0.0;      // s from now
  Point2 where{};      // midpoint of the two centres
  double gap = 0.0;    // centre distance minus keep_apart (< 0)
};

/// Every pair of robots whose footprints overlap at some checked instant when robot k follows
/// trajectories[k] (one per robot; empty: stands still), checked every time_step over the
/// horizon against keep_apart; the first instant per pair, by time.
std::vector<FootprintConflict> footprint_conflicts(const CoordinationProblem& problem,
                                                   const std::vector<TimedTrajectory>& trajectories,
                                                   double time_step);

}  // namespace omtscan
