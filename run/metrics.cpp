#include "run/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/near_points.hpp"
#include "robots/sim/ground_truth.hpp"

namespace omtscan {

namespace {

// The samples are tested on both cores; the areas are summed in sample order (the same sum
// whatever the thread count).
double covered_fraction(const sim::SurfaceSamples& samples, const NearPointIndex& index) {
  if (samples.samples.empty() || !(samples.total_area > 0) || index.size() == 0) return 0.0;
  std::vector<char> hit(samples.samples.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, hit.size(), 1024), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i)
      hit[i] = index.any_within(samples.samples[i].point) ? 1 : 0;
  });
  double covered = 0.0;
  for (std::size_t i = 0; i < hit.size(); ++i)
    if (hit[i]) covered += samples.samples[i].area;
  return covered / samples.total_area;
}

}  // namespace

double covered_area_fraction(const sim::SurfaceSamples& samples, std::span<const Vec3> points,
                             double distance) {
  if (samples.samples.empty() || !(samples.total_area > 0) || points.empty()) return 0.0;
  return covered_fraction(samples, NearPointIndex(points, distance));
}

ReconstructionQuality reconstruction_quality(const sim::SurfaceSamples& gt_scannable,
                                             const sim::SurfaceSamples& gt_all,
                                             std::span<const Vec3> reconstructed,
                                             const sim::RayCaster& caster,
                                             const QualityOptions& options) {
  ReconstructionQuality q;
  q.reconstructed_points = reconstructed.size();
  const NearPointIndex index(reconstructed, options.inlier_distance);
  q.completeness_pct = 100.0 * covered_fraction(gt_scannable, index);
  q.completeness_all_pct = 100.0 * covered_fraction(gt_all, index);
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
