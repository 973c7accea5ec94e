// Saved assignment problems: a traversability grid, robots and task views, as YAML or JSON (the
// same structure; JSON is read by the YAML parser). Every fault in a file is an InputError naming
// the file, the line and column, and what was expected.
//
//   grid:
//     origin: [0.0, 0.0]      # world position of the lower-left corner of cell (0, 0), metres
//     resolution: 0.1         # cell edge, metres, in [1e-4, 100]
//     rows:                   # top row first (largest y); '.' free, '#' blocked; equal lengths
//       - "........"
//       - "..##...."
//   snap_radius: 0.5          # optional: how far off the free space a robot or task may stand
//   robots:
//     - {pose: [x, y, theta], speed: 0.3}       # speed optional (0.3 m/s)
//   tasks:
//     - {view: [x, y, theta], importance: 2.0}  # importance optional (1)
//   capacities: [6, 6]        # optional: overrides C_r = (K / R) * (v_r / v_max)
// Coordinates (origin, poses, views) must lie within 1e6 m of 0.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "formulations/assignment/assignment_problem.hpp"
#include "formulations/grid/geodesic.hpp"

namespace omtscan {

struct SavedAssignmentProblem {
  TraversableGrid grid;
  double snap_radius = 0.5;
  std::vector<AssignmentRobot> robots;
  std::vector<AssignmentTask> tasks;
  std::vector<double> capacities;

  /// The problem over `oracle`, which must be built from `grid` (and outlive the problem).
  AssignmentProblem problem(const GeodesicOracle& oracle) const;
};

/// Reads a .yaml, .yml or .json file. Throws InputError.
SavedAssignmentProblem read_assignment_problem(const std::filesystem::path& file);
/// Parses text; `name` stands for the file in messages.
SavedAssignmentProblem parse_assignment_problem(const std::string& text, const std::string& name);

/// The problem as YAML or JSON text (doubles in shortest round-trip form).
std::string format_assignment_problem_yaml(const SavedAssignmentProblem& p);
std::string format_assignment_problem_json(const SavedAssignmentProblem& p);
/// Writes YAML or JSON by the file's extension, atomically. Throws Error for another extension.
void write_assignment_problem(const std::filesystem::path& file, const SavedAssignmentProblem& p);

}  // namespace omtscan
