// Which query points have a point of a cloud near them: a uniform hash grid with cells `distance`
// wide, so that a neighbour within `distance` lies in the 27 cells around a query. Used by the
// completeness metric (run/metrics.hpp) and by the oracle's ground-truth re-scoring.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/vec3.hpp"

namespace omtscan {

/// The key of cell (x, y, z) of a uniform hash grid (21 bits per axis, wrapping).
std::uint64_t spatial_cell_key(long x, long y, long z);

/// Per query: 1 when some point of `cloud` lies within `distance` of it, else 0.
std::vector<char> has_point_within(std::span<const Vec3> queries, std::span<const Vec3> cloud,
                                   double distance);

}  // namespace omtscan
