#include "run/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "robots/sim/ground_truth.hpp"

namespace omtscan {

std::uint64_t spatial_cell_key(long x, long y, long z) {
  auto u = [](long v) {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(static_cast<std::int32_t>(v))) &
           0x1FFFFF;
  };
  return (u(x) << 42) | (u(y) << 21) | u(z);
}

double covered_area_fraction(const sim::SurfaceSamples& samples, std::span<const Vec3> points,
                             double distance) {
  if (samples.samples.empty() || !(samples.total_area > 0)) return 0.0;
  // Uniform grid with cells of `distance`: a neighbour within `distance` lies in the 27 cells
  // around.
  const double inv = 1.0 / distance;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> grid;
  grid.reserve(points.size());
  auto cell = [&](double v) { return static_cast<long>(std::floor(v * inv)); };
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    grid[spatial_cell_key(cell(points[i].x), cell(points[i].y), cell(points[i].z))].push_back(i);
  }
  const double d2 = distance * distance;
  double covered = 0.0;
  for (const auto& s : samples.samples) {
    const long cx = cell(s.point.x), cy = cell(s.point.y), cz = cell(s.point.z);
    bool hit = false;
    for (long dx = -1; dx <= 1 && !hit; ++dx)
      for (long dy = -1; dy <= 1 && !hit; ++dy)
        for (long dz = -1; dz <= 1 && !hit; ++dz) {
          auto it = grid.find(spatial_cell_key(cx + dx, cy + dy, cz + dz));
          if (it == grid.end()) continue;
          for (std::uint32_t i : it->second) {
            if ((points[i] - s.point).squared_norm() <= d2) {
              hit = true;
              break;
            }
          }
        }
    if (hit) covered += s.area;
  }
  return covered / samples.total_area;
}

ReconstructionQuality reconstruction_quality(const sim::SurfaceSamples& gt_scannable,
                                             const sim::SurfaceSamples& gt_all,
                                             std::span<const Vec3> reconstructed,
                                             const sim::RayCaster& caster,
                                             const QualityOptions& options) {
  ReconstructionQuality q;
  q.reconstructed_points = reconstructed.size();
  q.completeness_pct =
      100.0 * covered_area_fraction(gt_scannable, reconstructed, options.inlier_distance);
  q.completeness_all_pct =
      100.0 * covered_area_fraction(gt_all, reconstructed, options.inlier_distance);
  if (!reconstructed.empty()) {
    // TSDF zero crossings sit on a regular voxel lattice, so each point stands for about the same
    // surface area: the plain mean is the area-weighted one.
    const std::vector<double> d =
        sim::surface_distances(caster, reconstructed, options.accuracy_cap);
    double sum = 0.0;
    for (double v : d) sum += std::min(v, options.accuracy_cap);
    q.accuracy_m = sum / static_cast<double>(d.size());
  }
  return q;
}

EnergyMetrics energy_metrics(std::span<const double> lengths, double area_m2) {
  EnergyMetrics e;
  if (lengths.empty()) return e;
  double sum = 0.0;
  for (double l : lengths) sum += l;
  e.energy_m = sum;
  e.energy_per_m2 = area_m2 > 0 ? sum / area_m2 : 0.0;
  const double mean = sum / static_cast<double>(lengths.size());
  double var = 0.0;
  for (double l : lengths) var += (l - mean) * (l - mean);
  var /= static_cast<double>(lengths.size());  // population std, as the paper's COV over the team
  e.load_balance_cov = mean > 0 ? std::sqrt(var) / mean : 0.0;
  return e;
}

}  // namespace omtscan
