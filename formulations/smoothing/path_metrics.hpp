// Shape measures of a sampled path, for results, tests and pictures.
#pragma once

#include <span>

#include "core/geometry.hpp"
#include "formulations/grid/distance_field.hpp"

namespace omtscan {

/// Total length, m.
double path_length(std::span<const Point2> path);
/// The largest discrete curvature over interior samples: the turning angle at p_i divided by the
/// mean length of its two segments, 1/m. Zero-length segments are skipped.
double max_curvature(std::span<const Point2> path);
/// The smallest eta (bilinear, unfloored) over the samples, m.
double min_clearance(const DistanceField& eta, std::span<const Point2> path);

}  // namespace omtscan
