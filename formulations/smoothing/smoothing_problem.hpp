// The path-smoothing problem of one robot (DESIGN.md section 5, "Path and camera"): the raw route
// from the robot through its task points, sampled uniformly with the task points kept as samples,
// the outside distance field eta, the task anchor weight lambda and the clearance the robot needs.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "formulations/grid/distance_field.hpp"
#include "formulations/grid/geodesic.hpp"

namespace omtscan {

/// A task view on the route: which sample it is, where it was (the anchor p_t0) and where the
/// camera must look there.
struct SmoothingTask {
  std::size_t sample = 0;
  Point2 anchor{};
  double theta = 0.0;
};

struct SmoothingProblem {
  /// The raw route p_0 .. p_{N-1}; p_0 is the robot and stays fixed. Also the warm start.
  std::vector<Point2> polyline;
  /// Task samples in route order (non-decreasing sample indices).
  std::vector<SmoothingTask> tasks;
  /// Outside distance field eta (metres to the nearest occupied cell), bilinear.
  std::shared_ptr<const DistanceField> eta;
  /// Optional: the traversable grid the route was planned on (1 = the robot may be there), on the
  /// same geometry as eta. With it, a cell must be traversable as well as clear (unknown space has
  /// a large eta but is not safe to enter).
  std::shared_ptr<const TraversableGrid> traversable;
  double lambda = 10.0;     // weight of sum |p_t - p_t0|^2
  double eta_floor = 0.01;  // eta below this counts as this (keeps 1/eta finite), m
  double clearance = 0.18;  // robot radius: no cell with eta below it may be entered, m
  /// Extra distance the continuous constraint eta(p_i) >= clearance + margin asks for, so that the
  /// cell containing p_i (whose centre is up to 0.71 cells away) also has eta >= clearance.
  double clearance_margin = 0.09;
  double speed = 0.3;             // robot speed for the time parameterisation, m/s
  double max_yaw_rate = kPi / 2;  // camera yaw-rate limit, rad/s
  double start_yaw = 0.0;         // camera yaw at p_0, rad
  /// Optional: free cells not yet seen at every height (1), same geometry as eta. With it and a
  /// look_ahead > 0 the camera looks along the path where it enters them (look_ahead_keys).
  std::shared_ptr<const Grid2D<std::uint8_t>> unseen;
  double look_ahead = 0.0;  // m

  std::size_t size() const { return polyline.size(); }
  /// Empty when the problem is well formed, else the first broken field and why
  /// ("SmoothingProblem.tasks[2].sample: ...").
  std::string validate() const;
  /// Throws InvalidArgument with validate()'s message when the problem is not well formed.
  void require_valid() const;
};

/// How build_smoothing_problem samples the route and fills the problem's scalars.
struct SmoothingSettings {
  double spacing = 0.1;  // target distance between samples, m
  double lambda = 10.0;
  double eta_floor = 0.01;
  double clearance = 0.18;
  std::optional<double> clearance_margin;  // default 0.9 eta cells
  double speed = 0.3;
  double max_yaw_rate = kPi / 2;
  /// The traversable mask for the problem (share one among robots); when null, a copy of the
  /// oracle's grid is used if its geometry matches eta's.
  std::shared_ptr<const TraversableGrid> traversable;
};

/// The route robot -> views[0] -> views[1] -> ... as concatenated grid shortest paths
/// (GeodesicOracle::path), each leg resampled uniformly (leg length / round(length / spacing)) so
/// that every task point is exactly a sample. Throws InvalidArgument for an unreachable view or
/// bad settings; the camera starts at robot.theta.
SmoothingProblem build_smoothing_problem(const Pose2& robot, std::span<const Pose2> views,
                                         const GeodesicOracle& oracle,
                                         std::shared_ptr<const DistanceField> eta,
                                         const SmoothingSettings& settings = {});

/// Points at equal arc-length steps along `line` (first and last kept): round(L / spacing)
/// pieces, at least one when L > 0; just the first point when L == 0.
std::vector<Point2> resample_polyline(std::span<const Point2> line, double spacing);

/// The lower bound of the clearance constraint per sample: clearance + margin, lowered to the raw
/// route's own eta where the route is already closer (so the raw route is always feasible).
std::vector<double> clearance_bounds(const SmoothingProblem& problem);

}  // namespace omtscan
