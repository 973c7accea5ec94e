// Small synthetic floor plans with a robot and its task views, shared by the smoothing tests, the
// `omtscan smooth-demo` picture and the benchmark: an L-shaped corridor with a 90-degree turn, a
// passage squeezing between two boxes, an open room, and a random room with many robots.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/grid2d.hpp"
#include "formulations/grid/distance_field.hpp"
#include "formulations/grid/geodesic.hpp"
#include "formulations/smoothing/smoothing_problem.hpp"

namespace omtscan {

struct SmoothingScene {
  std::string name;
  Grid2D<std::uint8_t> occupied;             // 1 = obstacle
  std::shared_ptr<const DistanceField> eta;  // distance to obstacles
  /// Traversable = eta >= radius + inflation (inflation keeps the grid route's own cells clear).
  std::shared_ptr<const GeodesicOracle> oracle;
  std::vector<Pose2> robots;              // one problem per robot
  std::vector<std::vector<Pose2>> views;  // views[r]: robot r's tasks in route order
  SmoothingSettings settings;

  /// The smoothing problem of robot r.
  SmoothingProblem problem(std::size_t r = 0) const;
};

/// Builds eta and the oracle of a scene from its occupancy (traversable: eta >= radius +
/// inflation).
void finish_scene(SmoothingScene& scene, double inflation = 0.15);

/// L-shaped corridor, 1.2 m wide, 90-degree turn; one robot, three views. `origin` shifts it.
SmoothingScene corridor_turn_scene(Point2 origin = {});
/// A 6 x 4 m room with two boxes 0.9 m apart; the route squeezes between them.
SmoothingScene two_boxes_scene(Point2 origin = {});
/// An 8 x 6 m room with one pillar and views far from walls (clearance constraints stay inactive).
SmoothingScene open_room_scene(Point2 origin = {});
/// A 16 x 16 m room with random boxes and `robots` robots whose routes have about `samples`
/// samples each (random reachable views added until then), from a fixed seed.
SmoothingScene random_room_scene(std::uint64_t seed, int robots = 10, std::size_t samples = 200);

}  // namespace omtscan
