#include "scanner/mapping/planning_maps.hpp"

#include "core/error.hpp"

namespace omtscan {

PlanningMaps PlanningMaps::build(const ScanState& state, const ValidnessMap& validness,
                                 const MapOptions& options) {
  PlanningMaps m;
  m.state = &state;
  m.validness = &validness;
  m.options = options;
  m.floor = Traversability2D::build(state, options);
  if (!(validness.geometry() == m.floor.geometry())) {
    throw InvalidArgument("PlanningMaps: the validness map is not up to date with the scan state");
  }
  return m;
}

ScanMaps::ScanMaps(ScanStateOptions state_options, MapOptions map_options)
    : state_(std::move(state_options)), options_(map_options), validness_(map_options) {}

MapChange ScanMaps::integrate(const DepthFrame& frame) {
  MapChange change = state_.integrate(frame);
  pending_.merge(change);
  // The validness map is brought up to date at sync(), once for every frame since the last: the
  // same voxels change in frame after frame, and each changed voxel costs a walk over every bin.
  if (pending_.occupancy.size() + pending_.tsdf_blocks.size() > kCompactAt) pending_.compact();
  return change;
}

void ScanMaps::mark_footprint(Point2 centre, double radius) {
  pending_.merge(state_.mark_footprint(centre, radius));
}

void ScanMaps::mark_path(const std::vector<Point2>& path, double radius) {
  pending_.merge(state_.mark_path(path, radius));
}

void ScanMaps::mark_contact(Point2 at) {
  pending_.merge(state_.mark_contact(at));
}

bool ScanMaps::mark_obstacle(Point2 at) {
  bool fresh = false;
  pending_.merge(state_.mark_obstacle(at, &fresh));
  return fresh;
}

void ScanMaps::sync() {
  if (pending_.empty() && validness_.geometry() == state_.floor_geometry()) return;
  last_stats_ = validness_.update(state_, pending_);
  pending_ = MapChange{};
}

PlanningMaps ScanMaps::planning_maps() {
  sync();
  return PlanningMaps::build(state_, validness_, options_);
}

}  // namespace omtscan
