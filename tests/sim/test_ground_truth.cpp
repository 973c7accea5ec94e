#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/error.hpp"
#include "robots/sim/ground_truth.hpp"
#include "tests/sim/sensing_fixtures.hpp"

namespace omtscan::sim {
namespace {

// 6 x 4 x 2.6 m room with a 1 x 1 x 0.8 m cabinet.
Scene furnished() {
  Scene s = test::box_room(0, 0, 6, 4);
  test::add_box(s.mesh, {2, 1, 0}, {3, 2, 0.8});
  return s;
}
constexpr double kWallArea = 2 * (6 + 4) * 2.6;
constexpr double kCabinetArea = 2 * 1.0 + 4 * 0.8;

SurfaceSampleOptions with_rule(FloorCeilingRule rule) {
  SurfaceSampleOptions o;
  o.floor_ceiling = rule;
  return o;
}

TEST(SurfaceSamples, AreasSumToTheKeptSurface) {
  const Scene s = furnished();
  Rng rng(1);
  const SurfaceSamples by_label = sample_surface(s, with_rule(FloorCeilingRule::kByLabel), rng);
  EXPECT_NEAR(by_label.total_area, kWallArea + kCabinetArea, 1e-9);
  double sum = 0.0;
  for (const auto& p : by_label.samples) sum += p.area;
  EXPECT_NEAR(sum, by_label.total_area, 1e-9);
  EXPECT_EQ(by_label.samples.size(),
            static_cast<std::size_t>(std::ceil(by_label.total_area * 100.0)));
  for (const auto& p : by_label.samples) {
    const SurfaceLabel l = s.mesh.labels[p.triangle];
    EXPECT_TRUE(l == SurfaceLabel::kWall || l == SurfaceLabel::kFurniture);
  }
  // Orientation also drops the cabinet's bottom (a horizontal face on the floor).
  const SurfaceSamples by_orient =
      sample_surface(s, with_rule(FloorCeilingRule::kByOrientation), rng);
  EXPECT_NEAR(by_orient.total_area, kWallArea + kCabinetArea - 1.0, 1e-9);
  // Keeping everything adds floor and ceiling.
  const SurfaceSamples all = sample_surface(s, with_rule(FloorCeilingRule::kKeep), rng);
  EXPECT_NEAR(all.total_area, kWallArea + kCabinetArea + 2 * 24.0, 1e-9);
  // An unlabelled mesh falls back to orientation under kAuto.
  Scene bare = s;
  bare.mesh.labels.clear();
  EXPECT_NEAR(sample_surface(bare, with_rule(FloorCeilingRule::kAuto), rng).total_area,
              by_orient.total_area, 1e-9);
}

TEST(SurfaceSamples, AreaUniformAndSeeded) {
  const Scene s = furnished();
  SurfaceSampleOptions o = with_rule(FloorCeilingRule::kByLabel);
  o.density = 400.0;
  Rng a(5), b(5), c(6);
  const SurfaceSamples sa = sample_surface(s, o, a);
  const SurfaceSamples sb = sample_surface(s, o, b);
  const SurfaceSamples sc = sample_surface(s, o, c);
  ASSERT_EQ(sa.samples.size(), sb.samples.size());
  for (std::size_t i = 0; i < sa.samples.size(); ++i)
    EXPECT_EQ(sa.samples[i].point, sb.samples[i].point);
  EXPECT_NE(sa.samples[0].point, sc.samples[0].point);
  // Each triangle gets its share of the samples (within one), and points lie on their triangle.
  std::vector<int> per_triangle(s.mesh.triangles.size(), 0);
  for (const auto& p : sa.samples) ++per_triangle[p.triangle];
  const double per_m2 = static_cast<double>(sa.samples.size()) / sa.total_area;
  for (std::size_t t = 0; t < per_triangle.size(); ++t) {
    const SurfaceLabel l = s.mesh.labels[t];
    if (l == SurfaceLabel::kFloor || l == SurfaceLabel::kCeiling) {
      EXPECT_EQ(per_triangle[t], 0);
    } else {
      EXPECT_NEAR(per_triangle[t], triangle_area(s.mesh, t) * per_m2, 1.0) << "triangle " << t;
    }
  }
  // Within the wall y = 0 (6 x 2.6 m), the lower and upper halves get as many samples.
  int lower = 0, upper = 0;
  for (const auto& p : sa.samples) {
    if (std::abs(p.point.y) < 1e-9) (p.point.z < 1.3 ? lower : upper)++;
    EXPECT_NEAR(std::abs(p.normal.norm()), 1.0, 1e-9);
  }
  EXPECT_NEAR(lower + upper, 6 * 2.6 * per_m2, 2.0);
  EXPECT_LT(std::abs(lower - upper), 4.0 * std::sqrt(lower + upper));
}

TEST(SurfaceDistances, KnownPoints) {
  const Scene s = furnished();
  const RayCaster rc(s.mesh);
  const std::vector<Vec3> pts = {{3, 2, 1.3},  // above the cabinet's corner (3, 2, 0.8)
                                 {1, 1, 1.0},  // 1 m from the wall x = 0, the wall y = 0, the floor
                                 {4, 3, 0.0},  // on the floor
                                 {-1, 2, 1.0},      // outside the room, 1 m from its wall
                                 {2.5, 1.5, 0.9}};  // 0.1 m above the cabinet
  const auto d = surface_distances(rc, pts);
  EXPECT_NEAR(d[0], 0.5, 1e-9);
  EXPECT_NEAR(d[1], 1.0, 1e-9);
  EXPECT_NEAR(d[2], 0.0, 1e-9);
  EXPECT_NEAR(d[3], 1.0, 1e-9);
  EXPECT_NEAR(d[4], 0.1, 1e-9);
  const auto capped = surface_distances(rc, pts, 0.3);
  EXPECT_DOUBLE_EQ(capped[0], 0.3);
  EXPECT_NEAR(capped[4], 0.1, 1e-9);
  // Many random points: the parallel batch equals one-by-one queries and brute force.
  Rng rng(2);
  std::vector<Vec3> many;
  for (int i = 0; i < 500; ++i)
    many.push_back({rng.uniform(-1, 7), rng.uniform(-1, 5), rng.uniform(-0.5, 3)});
  const auto batch = surface_distances(rc, many);
  for (std::size_t i = 0; i < many.size(); ++i) {
    double brute = 1e9;
    for (std::size_t t = 0; t < s.mesh.triangles.size(); ++t) {
      const auto& tri = s.mesh.triangles[t];
      const Vec3 c = closest_point_on_triangle(many[i], s.mesh.vertices[tri[0]],
                                               s.mesh.vertices[tri[1]], s.mesh.vertices[tri[2]]);
      brute = std::min(brute, (c - many[i]).norm());
    }
    EXPECT_NEAR(batch[i], brute, 1e-9);
  }
}

// Room walls at x = 0.05 / 6.05, y = 0.05 / 4.05: each lies inside one column / row of cells.
struct MapWorld {
  Scene scene = test::box_room(0.05, 0.05, 6.05, 4.05);
  MapWorld() {
    test::add_box(scene.mesh, {2.05, 1.05, 0.0}, {3.05, 2.05, 0.8});  // cabinet: 11 x 11 cells
    test::add_box(scene.mesh, {4.55, 3.05, 1.4}, {4.75, 3.25, 1.6});  // hangs into the band: 3 x 3
    test::add_box(scene.mesh, {0.5, 3.0, 1.6}, {1.5, 3.5, 1.8});      // shelf above the band
    test::add_box(scene.mesh, {4.0, 0.5, 0.0}, {5.0, 1.0, 0.05});     // rug below it
  }
  GroundTruthMap map() const { return ground_truth_map(scene); }
};

int count(const GroundTruthMap& m, MapCell v) {
  int n = 0;
  for (auto c : m.data()) n += c == static_cast<std::uint8_t>(v);
  return n;
}

TEST(GroundTruthMap, OccupiedFreeOutsideOfAKnownRoom) {
  const MapWorld w;
  const GroundTruthMap m = w.map();
  EXPECT_DOUBLE_EQ(m.resolution(), 0.1);
  const int free_cells = 59 * 39 - 121 - 9;
  EXPECT_EQ(count(m, MapCell::kFree), free_cells);
  EXPECT_EQ(count(m, MapCell::kOccupied), 2 * 41 + 2 * 61 - 4 + 121 + 9);
  auto at = [&](double x, double y) { return static_cast<MapCell>(m.value_at({x, y}, 255)); };
  EXPECT_EQ(at(1.0, 1.0), MapCell::kFree);
  EXPECT_EQ(at(2.5, 1.5), MapCell::kOccupied);    // cabinet
  EXPECT_EQ(at(4.65, 3.15), MapCell::kOccupied);  // hanging box
  EXPECT_EQ(at(1.0, 3.25), MapCell::kFree);       // under the shelf
  EXPECT_EQ(at(4.5, 0.75), MapCell::kFree);       // on the rug
  EXPECT_EQ(at(0.05, 2.0), MapCell::kOccupied);   // wall
  EXPECT_EQ(at(-0.1, 2.0), MapCell::kOutside);
  EXPECT_EQ(at(3.0, 4.2), MapCell::kOutside);
  // The grid is aligned to the resolution.
  EXPECT_NEAR(std::remainder(m.geometry().origin.x, 0.1), 0.0, 1e-9);
}

TEST(GroundTruthMap, ReachableAreaOfKnownRooms) {
  MapWorld w;
  const int free_cells = 59 * 39 - 121 - 9;
  const ReachableArea all = reachable_free_area(ground_truth_map(w.scene), {1.0, 1.0});
  ASSERT_TRUE(all.start_found);
  EXPECT_EQ(all.cells, static_cast<std::size_t>(free_cells));
  EXPECT_NEAR(all.area_m2, free_cells * 0.01, 1e-9);
  // At robot clearance the disc cannot reach into square corners and around the hanging box:
  // a little less, but nearly all of it.
  const ReachableArea disc = reachable_free_area(ground_truth_map(w.scene), {1.0, 1.0}, 0.18);
  EXPECT_LT(disc.cells, all.cells);
  EXPECT_GT(disc.cells, all.cells * 95 / 100);

  // A partition at x = 4.05 with a 0.3 m gap (y 2.0 .. 2.3): one free cell wide.
  Scene part = w.scene;
  test::add_quad(part.mesh, {4.05, 0.05, 0}, {4.05, 2.0, 0}, {4.05, 2.0, 2.6}, {4.05, 0.05, 2.6},
                 SurfaceLabel::kWall);
  test::add_quad(part.mesh, {4.05, 2.3, 0}, {4.05, 4.05, 0}, {4.05, 4.05, 2.6}, {4.05, 2.3, 2.6},
                 SurfaceLabel::kWall);
  const GroundTruthMap pm = ground_truth_map(part);
  const ReachableArea through = reachable_free_area(pm, {1.0, 1.0});
  const ReachableArea robot = reachable_free_area(pm, {1.0, 1.0}, 0.18);
  const int left = 39 * 39 - 121;  // x in [0.1, 4.0], cabinet included there
  EXPECT_EQ(through.cells, static_cast<std::size_t>(count(pm, MapCell::kFree)));  // via the gap
  EXPECT_LT(robot.cells, static_cast<std::size_t>(left) + 1);  // the robot stays on the left
  EXPECT_GT(robot.cells, static_cast<std::size_t>(left * 95 / 100));
  EXPECT_EQ(robot.centres.value_at({5.0, 2.0}, 9), 0);
  EXPECT_EQ(through.covered.value_at({5.0, 2.0}, 9), 1);
  // Started outside the building: nothing to reach.
  EXPECT_FALSE(reachable_free_area(pm, {-3.0, -3.0}).start_found);
}

TEST(GroundTruthMap, NoFloorGeometryMeansInsideTheWalls) {
  Scene s = test::box_room(0.05, 0.05, 2.05, 2.05);
  s.mesh.triangles.erase(s.mesh.triangles.begin(), s.mesh.triangles.begin() + 2);  // drop the floor
  s.mesh.labels.erase(s.mesh.labels.begin(), s.mesh.labels.begin() + 2);
  const GroundTruthMap m = ground_truth_map(s);
  EXPECT_EQ(count(m, MapCell::kFree), 19 * 19);  // enclosed by the walls
  EXPECT_EQ(static_cast<MapCell>(m.value_at({-0.5, 1.0}, 255)), MapCell::kOutside);
  EXPECT_EQ(reachable_free_area(m, {1.0, 1.0}).cells, 19u * 19u);
}

TEST(MeshDiscCollider, DiscAgainstWallsAndFurniture) {
  const Scene s = furnished();
  const MeshDiscCollider c(std::make_shared<const RayCaster>(s.mesh), s.floor_z);
  EXPECT_FALSE(c.collides({1.0, 1.0}, 0.18));
  EXPECT_TRUE(c.collides({0.1, 1.0}, 0.18));   // wall x = 0
  EXPECT_TRUE(c.collides({1.85, 1.5}, 0.18));  // cabinet face x = 2
  EXPECT_FALSE(c.collides({1.8, 1.5}, 0.18 - 1e-6));
  EXPECT_NEAR(c.clearance({1.0, 1.5}, 5.0), 1.0, 1e-9);
  // Diagonal to the cabinet's corner (2, 1).
  EXPECT_NEAR(c.clearance({1.8, 0.8}, 5.0), std::min(0.8, std::hypot(0.2, 0.2)), 1e-9);
}

TEST(GroundTruth, RejectsBadOptions) {
  const Scene s = furnished();
  Rng rng(1);
  SurfaceSampleOptions o;
  o.density = 0;
  EXPECT_THROW(sample_surface(s, o, rng), InvalidArgument);
  GroundTruthMapOptions m;
  m.band_hi = 0.0;
  EXPECT_THROW(ground_truth_map(s, m), InvalidArgument);
  EXPECT_THROW(ground_truth_map(Scene{}), InvalidArgument);
}

}  // namespace
}  // namespace omtscan::sim
