#include "scanner/mapping/uncertainty_map.hpp"

#include <algorithm>

namespace omtscan {

namespace {

// Layers whose voxel centres lie in [z_lo, z_hi].
std::pair<int, int> layers(const ScanState& s, double z_lo, double z_hi) {
  const double res = s.resolution(), inv = s.occupancy().inv_resolution();
  return {voxel_coord(z_lo - 0.5 * res + 1e-9, inv), voxel_coord(z_hi - 0.5 * res + 1e-9, inv)};
}

}  // namespace

double voxel_uncertainty(VoxelState state, double weight) {
  switch (state) {
    case VoxelState::kUnknown:
      return 1.0;
    case VoxelState::kFree:
      return 0.0;
    case VoxelState::kOccupied:
      return 1.0 / (1.0 + std::max(0.0, weight));
  }
  return 1.0;
}

double UncertaintyMap::at(const VoxelIndex& v) const {
  const VoxelState st = state_->occupancy().state(v);
  return voxel_uncertainty(st, st == VoxelState::kOccupied ? state_->surface_weight(v) : 0.0);
}

Grid2D<float> UncertaintyMap::project(double z_lo, double z_hi, bool max) const {
  const GridGeometry g = state_->floor_geometry();
  Grid2D<float> out(g, 1.0f);
  const VoxelBox& box = state_->occupancy().states().box();
  const auto [z0, z1] = layers(*state_, z_lo, z_hi);
  if (z1 < z0) return out;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      double acc = 0.0;
      for (int z = z0; z <= z1; ++z) {
        const double u = at({box.lo.x + i, box.lo.y + j, z});
        acc = max ? std::max(acc, u) : acc + u;
      }
      out[Cell{i, j}] = static_cast<float>(max ? acc : acc / (z1 - z0 + 1));
    }
  return out;
}

double UncertaintyMap::total(double z_lo, double z_hi) const {
  const VoxelBox& box = state_->occupancy().states().box();
  const auto [z0, z1] = layers(*state_, z_lo, z_hi);
  double sum = 0.0;
  for (int z = std::max(z0, box.lo.z); z <= std::min(z1, box.hi.z - 1); ++z)
    for (int y = box.lo.y; y < box.hi.y; ++y)
      for (int x = box.lo.x; x < box.hi.x; ++x) sum += at({x, y, z});
  return sum;
}

}  // namespace omtscan
