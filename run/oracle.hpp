// The offline coverage oracle (issue 19): with the scene known, which views would a scan need, and
// what could any view see at all? Candidate views on a lattice of the floor a robot's centre can
// reach (spacing m, `yaws` camera yaws each) capture noise-free frames; a ground-truth surface
// sample counts as validly scanned by a view when one of its points within [d_min, d_max] of the
// camera lies within the metrics' inlier distance of it and the ray meets it at no more than
// max_angle from its normal. Greedy weighted set cover (formulations/coverage/set_cover.hpp) then
// picks views by what they validly scan until target_pct of the scannable surface is covered as
// the completeness metric counts it (any point of a frame within the inlier distance, at any
// range and angle; if valid scans cannot get there, views are added by that measure too). The
// union of what all candidates validly scan is the observable surface: the honest ceiling for a
// camera at a fixed height.
#pragma once

#include <string>
#include <vector>

#include "core/solve_status.hpp"
#include "formulations/coverage/set_cover.hpp"
#include "robots/sim/depth_camera.hpp"
#include "robots/sim/ground_truth.hpp"
#include "scanner/tasks/task_source.hpp"

namespace omtscan {

struct OracleOptions {
  double target_pct = 80.0;     // of the scannable surface area
  double spacing = 0.4;         // m between candidate positions
  int yaws = 12;                // camera yaws per position
  double max_angle_deg = 60.0;  // incidence limit
  double min_gain = 0.05;       // m^2: views that add less are not taken
  /// Views are chosen by what they validly scan first (false), or straight by what the
  /// completeness metric counts (true: fewer views for the same completeness).
  bool cover_by_metric = false;
  double d_min = 0.5;  // valid range, m (maps.d_min, maps.d_max)
  double d_max = 3.0;
  double inlier_distance = 0.15;  // m, as the completeness metric (QualityOptions)
  /// Candidate frames are cast this many times coarser than the camera's simulation size (4:
  /// 40 x 30 rays, a ray every 8 cm at 3 m, well inside the inlier distance of 0.15 m).
  int coarsen = 4;
  /// "" when valid, else the violated constraint naming the field.
  std::string validate() const;
};

struct OracleCover {
  std::vector<TaskView> views;  // chosen, in the order chosen; importance: surface added, m^2
  int candidates = 0;
  double covered_pct = 0.0;      // of the scannable area, by the chosen views
  double observable_pct = 0.0;   // of the scannable area, by all candidates
  std::vector<char> observable;  // per scannable sample: some candidate scans it
  /// Per chosen view: the scannable samples its frame covers as the completeness metric counts
  /// it (the oracle task source's ground-truth re-scoring).
  std::vector<std::vector<std::uint32_t>> view_samples;
  SolveSummary summary;
};

/// The candidate views and what each validly scans, as a set cover problem over the scannable
/// samples (weights: their areas; target: target_pct of the scannable area).
struct OracleCandidates {
  std::vector<Pose2> views;
  SetCoverProblem problem;                       // what each view validly scans
  std::vector<std::vector<std::uint32_t>> seen;  // what the completeness metric would count
};
OracleCandidates oracle_candidates(const sim::SurfaceSamples& scannable,
                                   const sim::DepthCamera& camera,
                                   const Grid2D<std::uint8_t>& centres,
                                   const OracleOptions& options);

/// The oracle's views for a scene: `scannable` its ground-truth samples, `camera` a noise-free
/// camera over it, `centres` where a robot's centre can get to from the starts. Deterministic
/// (candidates are evaluated in parallel, each into its own slot). Throws InvalidArgument for bad
/// options.
OracleCover oracle_cover(const sim::SurfaceSamples& scannable, const sim::DepthCamera& camera,
                         const Grid2D<std::uint8_t>& centres, const OracleOptions& options);

/// Completeness against the observable surface only: the covered share of the samples marked in
/// `observable` (one per sample of `scannable`), %; 0 when none is observable.
double observable_completeness_pct(const sim::SurfaceSamples& scannable,
                                   const std::vector<char>& observable,
                                   const std::vector<Vec3>& reconstructed, double inlier_distance);

}  // namespace omtscan
