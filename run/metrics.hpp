// The paper's metrics (DESIGN section 7): reconstruction completeness and accuracy against the
// ground truth, energy (path length), load balance, redundancy. Pure functions of their inputs.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/grid2d.hpp"
#include "core/vec3.hpp"
#include "scanner/loop/scan_loop.hpp"

namespace omtscan {

namespace sim {
struct SurfaceSamples;
class RayCaster;
}  // namespace sim

struct ReconstructionQuality {
  double completeness_pct =
      0.0;  // area share of GT samples (floor/ceiling excluded) near the reconstruction
  double completeness_all_pct = 0.0;  // the same with floor and ceiling
  double accuracy_m = 0.0;            // mean distance from reconstructed points to the GT surface
  double accuracy_rms_m = 0.0;        // root mean square of the same distances (the paper's figure)
  std::size_t reconstructed_points = 0;
};

struct QualityOptions {
  double inlier_distance =
      0.15;                   // a GT sample counts as scanned with a reconstructed point this close
  double accuracy_cap = 1.0;  // distances are capped here so that stray points cannot dominate
};

/// Distances of reconstructed points to the ground-truth surface, remembered from one call to the
/// next: the points of TSDF blocks that no frame touched in between come back bit for bit, and
/// their distances need no new nearest-triangle query. Use one cache per caster and cap.
class SurfaceDistanceCache {
 public:
  /// Per point, min(distance to the surface, cap), as sim::surface_distances.
  std::vector<double> distances(const sim::RayCaster& caster, std::span<const Vec3> points,
                                double cap);
  std::size_t last_hits() const { return hits_; }

 private:
  struct Slot {
    Vec3 p{};
    double d = 0.0;
    bool used = false;
  };
  const Slot* find(const Vec3& p) const;
  std::vector<Slot> table_;
  std::size_t hits_ = 0;
};

/// Area-weighted completeness of both GT sample sets and the mean and RMS GT-surface distance of
/// the points (through `cache` when given: the same numbers, fewer queries).
ReconstructionQuality reconstruction_quality(const sim::SurfaceSamples& gt_scannable,
                                             const sim::SurfaceSamples& gt_all,
                                             std::span<const Vec3> reconstructed,
                                             const sim::RayCaster& caster,
                                             const QualityOptions& options = {},
                                             SurfaceDistanceCache* cache = nullptr);

/// Share (0..1) of area-weighted samples with a point within `distance` (uniform hash grid).
double covered_area_fraction(const sim::SurfaceSamples& samples, std::span<const Vec3> points,
                             double distance);

struct EnergyMetrics {
  double energy_m = 0.0;          // summed path length of all robots
  double energy_per_m2 = 0.0;     // normalised by the scene's reachable floor area
  double load_balance_cov = 0.0;  // std / mean of per-robot path lengths (0 when mean is 0)
};

EnergyMetrics energy_metrics(std::span<const double> per_robot_length_m, double area_m2);

/// Metres of `driven` (every robot's poses in time order) with the midpoint of a step off
/// `floor` (1 on the scene's floor cells; outside the grid counts as off).
double driven_off_floor_m(std::span<const PathSample> driven, const Grid2D<std::uint8_t>& floor);

}  // namespace omtscan
