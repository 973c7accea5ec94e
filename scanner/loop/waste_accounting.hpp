// Where the metres go (issue 19): an episode's drive split by what it was for. Every metre a robot
// drove is one of
//   - revisit: over floor some robot had driven over more than revisit_after_s before (returning
//     through space already scanned, crossing a teammate's region again);
//   - towards a task view it then took (reached within the pose tolerance before the next plan);
//   - towards a task view it never took (dropped when the interval ended or a replan came);
//   - other: with no task view ahead (making way for a teammate, after its last view);
// so that driven = revisit + taken + abandoned + other, per robot and per run. Per interval and
// robot: planned and driven length, task views planned, taken and abandoned, idle robot-seconds.
// A return is further split by the view it heads for: found later (no view of a target within
// same_target_m of its target had been handed out when that floor was first driven: the return
// is for something the team could not have known when it was there) or known (one had: a plan
// that took it then would have saved the return).
// A pure function of the loop's record (EpisodeResult); knows no files and no clock.
#pragma once

#include <string>
#include <vector>

#include "scanner/loop/scan_loop.hpp"

namespace omtscan {

struct WasteOptions {
  double view_tolerance_m = 0.05;      // a task view is taken when the robot stands this close ...
  double view_tolerance_rad = 0.1745;  // ... with its camera this close to the view's yaw (10 deg)
  double cell_m = 0.3;                 // floor cells for "driven over before" (about a body)
  double revisit_after_s = 10.0;       // driven over this long before counts as a return
  double same_target_m = 0.3;  // views whose targets are this close count as one (replanned)
  /// "" when valid, else the violated constraint naming the field.
  std::string validate() const;
};

/// One robot in one interval.
struct IntervalWaste {
  int interval = 0;
  int robot = 0;
  double planned_m = 0.0;  // length of the plan handed to it (0 without one)
  double driven_m = 0.0;   // driven before the next plan
  int views_planned = 0, views_taken = 0, views_abandoned = 0;
  double idle_s = 0.0;  // neither driving nor turning (no plan, done early, waiting)
};

struct WasteTotals {
  double driven_m = 0.0;
  double taken_m = 0.0;                // towards task views then taken, over new floor
  double abandoned_m = 0.0;            // towards task views never taken, over new floor
  double revisit_m = 0.0;              // over floor driven before
  double revisit_found_later_m = 0.0;  // ... towards a view first handed out after that floor
  double revisit_known_m = 0.0;        // ... towards a view handed out before it (the rest of
                                       // revisit_m: no view ahead)
  double other_m = 0.0;                // no task view ahead, over new floor
  int views_planned = 0, views_taken = 0, views_abandoned = 0;
  double idle_s = 0.0;     // robot-seconds
  double planned_m = 0.0;  // summed over every plan handed out
};

/// A point of the completeness-per-metre curve: the team's metres so far and the completeness
/// then, as a share of the final completeness.
struct MetreCurvePoint {
  double metres = 0.0;
  double share = 0.0;  // completeness / final completeness, in [0, 1] (0 when the final is 0)
};

struct WasteReport {
  std::vector<IntervalWaste> intervals;  // by interval, then robot
  std::vector<WasteTotals> robots;       // per robot
  WasteTotals total;
  std::vector<MetreCurvePoint> curve;
};

/// The split of `result`'s drive. `completeness` holds (time, completeness %) pairs in time order
/// (the episode's timeline; may be empty: no curve). Throws InvalidArgument for bad options.
WasteReport account_waste(const EpisodeResult& result, int robots,
                          const std::vector<std::pair<double, double>>& completeness,
                          const WasteOptions& options = {});

}  // namespace omtscan
