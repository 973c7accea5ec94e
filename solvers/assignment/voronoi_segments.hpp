// voronoi_segments (SEG baseline): a multi-source geodesic Dijkstra from the robots' cells
// (formulations/grid/geodesic.hpp, geodesic_field with nearest-source labels) splits the free
// space into geodesic Voronoi regions; each robot gets the tasks in its own region. Tasks no robot
// reaches stay unassigned. Two robots on one cell: the lower index takes the region. No capacities.
#pragma once

#include "solvers/assignment/assigner.hpp"

namespace omtscan {

class VoronoiSegmentsAssigner final : public Assigner {
 public:
  std::string_view name() const override { return "voronoi_segments"; }

 protected:
  AssignmentResult solve(const AssignmentGeodesics& geo) const override;
};

}  // namespace omtscan
