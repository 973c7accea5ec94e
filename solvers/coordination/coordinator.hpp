// The coordinator family (between smoothing and execution): makes the robots' timed trajectories
// safe to execute together. Back-ends (none, priority_reservations) are created by name from
// coordinator_registry() (solvers/registries.hpp). Coordinator::coordinate() is the one entry
// point: it validates, runs the back-end (and its fallbacks) and checks the result.
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "core/geometry.hpp"
#include "core/solve_status.hpp"
#include "formulations/coordination/coordination_problem.hpp"

namespace omtscan {

/// A planned wait: robot `robot` stands at `where` from t for `duration` s (times from now).
struct CoordinationWait {
  int robot = -1;
  Point2 where{};
  double t = 0.0;
  double duration = 0.0;
};

struct CoordinationResult {
  /// One per problem robot, in its order: the trajectory to follow (empty: stands still). A
  /// retimed trajectory has the same points with waits inserted; a replanned one (a detour in
  /// space-time, out of another's way; also given to a movable robot standing in a path) keeps
  /// none of the robot's task views; a truncated one is a prefix of the original (task views
  /// after its end are left for the next interval).
  std::vector<TimedTrajectory> trajectories;
  std::vector<CoordinationWait> waits;
  std::vector<int> order;    // team ids in priority order: immovable, movable, then moving ones
  int replans = 0;           // robots given a space-time detour
  int conflicts_before = 0;  // pairs whose footprints overlap with the input trajectories
  int conflicts = 0;         // pairs whose footprints still overlap (left to the safety layer)
  double wait_s = 0.0;       // planned waiting, robot-seconds within the horizon
  SolveSummary summary;
};

class Coordinator {
 public:
  virtual ~Coordinator() = default;
  virtual std::string_view name() const = 0;

  /// Never throws for an ordinary failure. An invalid problem gives kInvalidInput with the
  /// validation message. The result is checked (one trajectory per robot; a still robot stays
  /// still; every trajectory starts now at its robot, its times never decrease and its task
  /// views are a prefix of the input's, in order), else kFailed with what is wrong; then
  /// conflicts_before and conflicts are counted. A result that is not usable passes to the
  /// declared fallbacks (priority_reservations -> none), recorded in the summary.
  CoordinationResult coordinate(const CoordinationProblem& problem) const;

  void set_fallbacks(std::vector<std::unique_ptr<Coordinator>> chain) {
    fallbacks_ = std::move(chain);
  }

 protected:
  /// The back-end proper. The problem is valid here.
  virtual CoordinationResult solve(const CoordinationProblem& problem) const = 0;

 private:
  CoordinationResult coordinate_alone(const CoordinationProblem& problem) const;

  std::vector<std::unique_ptr<Coordinator>> fallbacks_;
};

/// Empty when `result` is a valid answer to `problem` (see Coordinator::coordinate), else what is
/// wrong.
std::string check_coordination(const CoordinationProblem& problem,
                               const CoordinationResult& result);

}  // namespace omtscan
