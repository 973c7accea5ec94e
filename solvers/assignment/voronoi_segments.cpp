#include "solvers/assignment/voronoi_segments.hpp"

namespace omtscan {

AssignmentResult VoronoiSegmentsAssigner::solve(const AssignmentGeodesics& geo) const {
  std::vector<Cell> sources;
  std::vector<int> robot_of_source;
  for (std::size_t r = 0; r < geo.robots(); ++r) {
    if (const auto& c = geo.robot_cell(r)) {
      sources.push_back(*c);
      robot_of_source.push_back(static_cast<int>(r));
    }
  }
  const GeodesicField field = geodesic_field(geo.oracle().grid(), sources);
  std::vector<int> label(geo.tasks(), -1);
  for (std::size_t t = 0; t < geo.tasks(); ++t) {
    const auto& c = geo.task_cell(t);
    if (!c) continue;
    const int s = field.source[*c];
    if (s >= 0) label[t] = robot_of_source[static_cast<std::size_t>(s)];
  }
  AssignmentResult result;
  result.assignment = Assignment::from_labels(label, geo.robots());
  result.summary = SolveSummary::success("", 1);
  return result;
}

}  // namespace omtscan
