// What the metrics measure against: area-uniform samples of the scene's surfaces, distances from
// reconstructed points to the true surface, the ground-truth 2D map, the free floor area reachable
// from a start, and the disc collider robots are checked with. Queries run on the scene's
// RayCaster (Embree point queries), so nothing here holds a second spatial index.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "core/grid2d.hpp"
#include "core/rng.hpp"
#include "core/vec3.hpp"
#include "robots/sim/disc_collider.hpp"
#include "robots/sim/ray_caster.hpp"
#include "robots/sim/scene.hpp"

namespace omtscan::sim {

// ---- surface samples -----------------------------------------------------------------------

/// Which faces count as floor or ceiling (left out of the completeness ground truth by default,
/// since a horizontal camera at fixed height cannot scan them).
enum class FloorCeilingRule : std::uint8_t {
  kKeep,           // keep every face
  kByLabel,        // faces labelled kFloor / kCeiling
  kByOrientation,  // horizontal faces near the floor or above ceiling_min_height, whatever the
                   // label
  kAuto,           // by label, and by orientation for faces labelled kUnknown (loaded meshes)
};

struct SurfaceSampleOptions {
  double density = 100.0;  // samples per m^2 (0.1 m spacing)
  FloorCeilingRule floor_ceiling = FloorCeilingRule::kAuto;
  double horizontal_degrees = 10.0;  // a face is horizontal when its normal is within this of z
  double floor_band = 0.05;          // m: horizontal faces this close to floor_z are floor
  double ceiling_min_height = 2.0;   // m above floor_z: horizontal faces higher up are ceiling
  /// Throws InvalidArgument naming the broken field.
  void validate() const;
};

struct SurfaceSample {
  Vec3 point{};
  Vec3 normal{};      // unit, from the triangle's winding
  double area = 0.0;  // surface area this sample stands for (m^2)
  std::uint32_t triangle = kNoTriangle;
};

struct SurfaceSamples {
  std::vector<SurfaceSample> samples;
  double total_area = 0.0;  // of the faces kept; equals the sum of the samples' areas
};

double triangle_area(const TriangleMesh& mesh, std::size_t triangle);
/// True for each triangle the rule leaves out.
std::vector<bool> floor_ceiling_faces(const Scene& scene, const SurfaceSampleOptions& options);

/// ceil(total_area * density) samples, area-uniform over the kept faces by systematic sampling
/// along the cumulative area (one random offset, then equal steps): each sample stands for
/// total_area / count, and each face gets the floor or ceiling of its expected share.
SurfaceSamples sample_surface(const Scene& scene, const SurfaceSampleOptions& options, Rng& rng);

/// Distance from each point to the nearest point of the whole mesh (floor and ceiling included),
/// min(distance, max_distance) where nothing is closer; in parallel.
std::vector<double> surface_distances(
    const RayCaster& caster, std::span<const Vec3> points,
    double max_distance = std::numeric_limits<double>::infinity());

// ---- ground-truth 2D map -------------------------------------------------------------------

enum class MapCell : std::uint8_t { kOutside = 0, kFree = 1, kOccupied = 2 };

/// Cells hold MapCell values.
using GroundTruthMap = Grid2D<std::uint8_t>;

struct GroundTruthMapOptions {
  double resolution = 0.1;  // m
  double band_lo = 0.1;     // m above floor_z: geometry in [band_lo, band_hi] is an obstacle
  double band_hi = 1.5;
  double margin_m = 1.0;  // outside border around the mesh bounds
  void validate() const;
};

/// The scene's floor plan (rasterize_plan in scene_plan.hpp, the one rasteriser of the band, so
/// start points chosen on it are valid here): occupied where any triangle, clipped to the
/// height band, overlaps the (half-open) cell; free where there is floor under the cell centre
/// and nothing in the band; outside elsewhere. When a world has too little floor geometry (its
/// ground plane was remote), the inside of the walls counts as floor, with a warning.
GroundTruthMap ground_truth_map(const Scene& scene, const GroundTruthMapOptions& options = {});
/// The same, for callers written against the first version (the caster is not used).
GroundTruthMap ground_truth_map(const Scene& scene, const RayCaster& caster,
                                const GroundTruthMapOptions& options = {});

struct ReachableArea {
  bool start_found = false;      // a traversable cell within snap_radius of the start
  double area_m2 = 0.0;          // free floor the robot (disc) can cover from the start
  std::size_t cells = 0;         // cells of that area
  Grid2D<std::uint8_t> covered;  // 1 on those cells
  Grid2D<std::uint8_t> centres;  // 1 where the robot's centre can get to
};

/// Free floor reachable from `start` (geodesic_field over the free cells, 8-connected without
/// corner cutting). With robot_radius > 0 the centre may only use cells at least
/// robot_radius + resolution / 2 from any non-free cell centre, and the area is the free cells
/// within that distance of a reachable centre (what the disc sweeps); with 0, plain
/// connectivity of free cells.
ReachableArea reachable_free_area(const GroundTruthMap& map, Point2 start,
                                  double robot_radius = 0.0, double snap_radius = 0.5);

// ---- collisions ----------------------------------------------------------------------------

/// A robot disc collides when any part of the mesh inside the height band above the floor lies
/// horizontally closer than the radius to its centre (exact, RayCaster::horizontal_clearance).
class MeshDiscCollider : public DiscCollider {
 public:
  MeshDiscCollider(std::shared_ptr<const RayCaster> caster, double floor_z, double band_lo = 0.1,
                   double band_hi = 1.5);
  bool collides(Point2 centre, double radius) const override;
  /// Horizontal distance to the nearest obstacle in the band, capped at max_distance.
  double clearance(Point2 centre, double max_distance) const;

 private:
  std::shared_ptr<const RayCaster> caster_;
  double z_lo_;
  double z_hi_;
};

}  // namespace omtscan::sim
