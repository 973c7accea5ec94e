// The paper's metrics against known answers, and the caches that make them cheap per interval.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "robots/sim/ground_truth.hpp"
#include "robots/sim/ray_caster.hpp"
#include "run/metrics.hpp"
#include "tests/sim/sensing_fixtures.hpp"

namespace omtscan {
namespace {

TEST(Completeness, ShareOfTheAreaWithAPointNearby) {
  sim::SurfaceSamples samples;
  samples.samples = {{{0, 0, 0}, {}, 1.0}, {{1, 0, 0}, {}, 2.0}, {{5, 5, 5}, {}, 1.0}};
  for (const auto& s : samples.samples) samples.total_area += s.area;
  const std::vector<Vec3> cloud{{0.05, 0, 0}, {1.0, 0.14, 0.0}, {5.2, 5, 5}};
  EXPECT_DOUBLE_EQ(covered_area_fraction(samples, cloud, 0.15), 3.0 / 4.0);
  EXPECT_DOUBLE_EQ(covered_area_fraction(samples, cloud, 0.1), 1.0 / 4.0);
  EXPECT_DOUBLE_EQ(covered_area_fraction(samples, {}, 0.15), 0.0);
}

// A cached call returns exactly what the plain query does, for points that stayed (hits) and
// points that moved or are new; a cache that fills once per interval never goes stale.
TEST(SurfaceDistanceCache, SameDistancesAsThePlainQueryAndOnlyNewPointsAsked) {
  Scene s = sim::test::box_room(0, 0, 6, 4);
  sim::test::add_box(s.mesh, {2, 1, 0}, {3, 2, 0.8});
  const sim::RayCaster caster(s.mesh);
  Rng rng(5);
  std::vector<Vec3> pts;
  for (int i = 0; i < 400; ++i)
    pts.push_back({rng.uniform(-0.5, 6.5), rng.uniform(-0.5, 4.5), rng.uniform(-0.2, 2.8)});
  SurfaceDistanceCache cache;
  EXPECT_EQ(cache.distances(caster, pts, 1.0), sim::surface_distances(caster, pts, 1.0));
  EXPECT_EQ(cache.last_hits(), 0u);
  // The next interval: a quarter of the points moved, some are new, some are gone.
  std::vector<Vec3> next(pts.begin() + 50, pts.end());
  for (std::size_t i = 0; i < next.size(); i += 4) next[i].x += 0.01;
  for (int i = 0; i < 30; ++i)
    next.push_back({rng.uniform(0.0, 6.0), rng.uniform(0.0, 4.0), rng.uniform(0.0, 2.6)});
  EXPECT_EQ(cache.distances(caster, next, 1.0), sim::surface_distances(caster, next, 1.0));
  EXPECT_EQ(cache.last_hits(), 350u - 88u);  // 350 kept, every fourth of them moved
  // The points of two intervals ago that are back are asked again (the cache holds one interval).
  EXPECT_EQ(cache.distances(caster, pts, 1.0), sim::surface_distances(caster, pts, 1.0));
  EXPECT_EQ(cache.last_hits(), 350u - 88u);
}

// Mean and RMS distance of points at known heights above the floor of a box room, and the cap.
TEST(ReconstructionQuality, MeanAndRmsDistanceOfPointsAtKnownDistances) {
  const Scene s = sim::test::box_room(0, 0, 6, 4);
  const sim::RayCaster caster(s.mesh);
  const sim::SurfaceSamples none;
  // 0.1, 0.3 and 0.5 m above the floor in the middle of the room (the walls are 2 m away).
  const std::vector<Vec3> pts{{3, 2, 0.1}, {3, 2, 0.3}, {3, 2, 0.5}};
  const ReconstructionQuality q = reconstruction_quality(none, none, pts, caster);
  EXPECT_NEAR(q.accuracy_m, 0.3, 1e-9);
  EXPECT_NEAR(q.accuracy_rms_m, std::sqrt((0.01 + 0.09 + 0.25) / 3.0), 1e-9);
  EXPECT_GT(q.accuracy_rms_m, q.accuracy_m);  // RMS weighs the far points more
  const ReconstructionQuality capped = reconstruction_quality(
      none, none, std::vector<Vec3>{{3, 2, 0.1}, {3, 2, 1.4}}, caster, QualityOptions{0.15, 0.5});
  EXPECT_NEAR(capped.accuracy_m, 0.3, 1e-9);
  EXPECT_NEAR(capped.accuracy_rms_m, std::sqrt((0.01 + 0.25) / 2.0), 1e-9);
}

// Two robots on a 2 x 1 m floor (cells of 0.5 m) that ends at x = 1: robot 0 drives 3 m along
// y = 0.25 to x = 3, robot 1 shuffles on the floor; 2 m of robot 0's are off it.
TEST(DrivenOffFloor, MetresWhoseStepMidpointIsOffTheFloorOrTheGrid) {
  const GridGeometry g{{0.0, 0.0}, 0.5, 4, 2};
  Grid2D<std::uint8_t> floor(g, 0);
  for (int x = 0; x < 2; ++x)
    for (int y = 0; y < 2; ++y) floor[Cell{x, y}] = 1;
  std::vector<PathSample> driven;
  for (int k = 0; k <= 6; ++k) {
    driven.push_back({0.5 * k, 0, 0.5 * k, 0.25, 0.0});
    driven.push_back({0.5 * k, 1, 0.25 + 0.1 * (k % 2), 0.75, 0.0});
  }
  // Steps of robot 0 with midpoints 0.25, 0.75 (on), 1.25, 1.75 (off, in the grid), 2.25, 2.75
  // (off the grid).
  EXPECT_NEAR(driven_off_floor_m(driven, floor), 2.0, 1e-12);
  EXPECT_NEAR(driven_off_floor_m({}, floor), 0.0, 1e-12);
}

}  // namespace
}  // namespace omtscan
