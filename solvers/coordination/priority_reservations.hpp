// Prioritised planning over space-time (Erdmann & Lozano-Perez 1987; cf. Silver's cooperative A*
// and Phillips & Likhachev's SIPP): robots in priority order reserve their timed footprints. The
// robots that stand still reserve their discs first, for the whole horizon (a robot parked on a
// doorway is an obstacle, not a gap). Each moving robot then keeps its path and is retimed: an
// exact search over (progress along its own path, time) finds the schedule that goes furthest
// within the horizon, waiting at the latest safe point before each conflict and arriving as
// early as possible. When no schedule along its path stays clear (another robot's reserved path
// runs over the one it stands on: head-on in a corridor), it is replanned in space-time: a
// breadth-first search over (grid cell, time) for the earliest cell it can reach and stay on
// safely, its task views left for the next interval. A robot that needed a detour or kept a
// conflict is moved to the front and the order tried again (at most `restarts` times); the
// attempt with the fewest conflicts left, then detours, then waiting, is kept. Movable robots
// without work (CoordinationRobot::movable) reserve right after the immovable ones: where they
// stand, or - when a moving robot's trajectory comes over them - a way to the nearest free cell
// clear of every moving trajectory and every other robot, which the moving robots then wait
// for (so a robot parked in the only doorway, or boxed in a start cluster, lets the others
// through). Priorities and tie-breaks are
// deterministic.
#pragma once

#include <string>

#include "core/enum_names.hpp"
#include "solvers/coordination/coordinator.hpp"

namespace omtscan {

enum class CoordinationPriority {
  kLongestFirst,  // the robot with the longest trajectory first (ties: lower id)
  kId,            // lower team id first
};
const EnumNames<CoordinationPriority>& coordination_priority_names();  // longest_first, id

struct PriorityReservationsOptions {
  CoordinationPriority priority = CoordinationPriority::kLongestFirst;
  bool replan = true;            // space-time detours when waiting cannot clear a conflict
  int restarts = 3;              // reorderings tried after a robot needed a detour or conflicts
  int max_expansions = 200000;   // cap on the space-time search's nodes per robot
  std::string validate() const;  // "" when valid, else the violated constraint
};

class PriorityReservations final : public Coordinator {
 public:
  explicit PriorityReservations(PriorityReservationsOptions options = {});
  std::string_view name() const override { return "priority_reservations"; }
  const PriorityReservationsOptions& options() const { return options_; }

 protected:
  CoordinationResult solve(const CoordinationProblem& problem) const override;

 private:
  PriorityReservationsOptions options_;
};

}  // namespace omtscan
