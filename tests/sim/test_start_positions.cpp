#include <gtest/gtest.h>

#include <memory>

#include "core/error.hpp"
#include "robots/sim/ground_truth.hpp"
#include "robots/sim/start_positions.hpp"
#include "tests/sim/sensing_fixtures.hpp"

namespace omtscan::sim {
namespace {

struct StartWorld {
  Scene scene = test::box_room(0.05, 0.05, 6.05, 4.05);
  std::shared_ptr<const RayCaster> caster;
  GroundTruthMap map;
  std::unique_ptr<MeshDiscCollider> collider;
  StartWorld() {
    test::add_box(scene.mesh, {1.6, 1.6, 0.0}, {2.0, 2.4, 0.9});  // next to the start point
    caster = std::make_shared<const RayCaster>(scene.mesh);
    map = ground_truth_map(scene);
    collider = std::make_unique<MeshDiscCollider>(caster, scene.floor_z);
  }
};

TEST(StartPositions, SeededApartClearAndNearTheStart) {
  const StartWorld w;
  const StartPlacementOptions o;
  const Point2 start{1.2, 2.0};
  Rng a(3), b(3), c(4);
  const auto pa = place_robots(6, start, w.map, *w.collider, o, a);
  const auto pb = place_robots(6, start, w.map, *w.collider, o, b);
  const auto pc = place_robots(6, start, w.map, *w.collider, o, c);
  EXPECT_EQ(pa, pb);
  EXPECT_NE(pa, pc);
  ASSERT_EQ(pa.size(), 6u);
  for (std::size_t i = 0; i < pa.size(); ++i) {
    const Point2 p = pa[i].position();
    EXPECT_LE(distance(p, start), o.spread);
    EXPECT_FALSE(w.collider->collides(p, o.clearance_radius));
    EXPECT_EQ(w.map.value_at(p, 0), static_cast<std::uint8_t>(MapCell::kFree));
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE(distance(p, pa[j].position()), 2 * o.robot_radius + o.separation);
    }
  }
}

TEST(StartPositions, ClearanceShrinksOnlyWhenTheRobotsDoNotFit) {
  const StartWorld w;
  const Point2 start{1.2, 2.0};  // 0.4 m from the cabinet
  StartPlacementOptions o;
  o.clearance_radius = 0.6;
  Rng a(5);
  EXPECT_THROW(place_robots(8, start, w.map, *w.collider, o, a), Error);  // no shrinking allowed
  o.min_clearance_radius = 0.27;
  Rng b(5);
  const auto many = place_robots(8, start, w.map, *w.collider, o, b);
  ASSERT_EQ(many.size(), 8u);
  for (const Pose2& p : many) EXPECT_FALSE(w.collider->collides(p.position(), 0.27));
  // One robot fits with the full clearance: it gets it.
  Rng c(5);
  const auto one = place_robots(1, start, w.map, *w.collider, o, c);
  EXPECT_FALSE(w.collider->collides(one.front().position(), 0.6));
  o.min_clearance_radius = 0.1;
  EXPECT_THROW(o.validate(), InvalidArgument);
}

TEST(StartPositions, ClearErrorWhenImpossible) {
  const StartWorld w;
  const StartPlacementOptions o;
  Rng rng(1);
  // Forty discs do not fit within 1 m.
  try {
    place_robots(40, {3.5, 2.0}, w.map, *w.collider, o, rng);
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot place 40 robots"), std::string::npos) << e.what();
  }
  // A start point inside the cabinet with a small spread, and one outside the building.
  StartPlacementOptions tight = o;
  tight.spread = 0.1;
  EXPECT_THROW(place_robots(1, {1.8, 2.0}, w.map, *w.collider, tight, rng), Error);
  EXPECT_THROW(place_robots(1, {-5.0, -5.0}, w.map, *w.collider, o, rng), Error);
  EXPECT_THROW(place_robots(0, {3.5, 2.0}, w.map, *w.collider, o, rng), InvalidArgument);
  StartPlacementOptions bad = o;
  bad.clearance_radius = 0.1;
  EXPECT_THROW(place_robots(1, {3.5, 2.0}, w.map, *w.collider, bad, rng), InvalidArgument);
  // A closet too small for one robot with clearance.
  Scene closet = test::box_room(0.05, 0.05, 0.55, 0.55);
  auto cc = std::make_shared<const RayCaster>(closet.mesh);
  const MeshDiscCollider ccol(cc, 0.0);
  EXPECT_THROW(place_robots(1, {0.3, 0.3}, ground_truth_map(closet), ccol, o, rng), Error);
}

}  // namespace
}  // namespace omtscan::sim
