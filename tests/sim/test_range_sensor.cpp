#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/error.hpp"
#include "robots/sim/ground_truth.hpp"
#include "robots/sim/range_sensor.hpp"
#include "robots/sim/sim_team.hpp"
#include "tests/sim/sensing_fixtures.hpp"

namespace omtscan::sim {
namespace {

// A 6 x 4 m room with a low box (a bed, 0.3 m) and a table top (0.75-0.8 m, no legs), both below
// the camera's view when the robot is close.
struct LowFurniture {
  Scene scene = test::box_room(0, 0, 6, 4);
  std::shared_ptr<const RayCaster> caster;
  LowFurniture() {
    test::add_box(scene.mesh, {3.0, 1.5, 0.0}, {3.5, 2.5, 0.3});
    test::add_box(scene.mesh, {1.0, 3.0, 0.75}, {2.0, 3.6, 0.8});
    caster = std::make_shared<const RayCaster>(scene.mesh);
  }
};

TEST(RangeSensor, HitsTheLowBoxFaceAndTheTableEdge) {
  const LowFurniture w;
  const RangeSensorOptions o;
  const std::vector<Vec3> hits = range_sweep(*w.caster, w.scene.floor_z, {1.0, 2.0, 0.3}, o);
  int on_box = 0, on_table = 0;
  for (const Vec3& h : hits) {
    EXPECT_LE(std::hypot(h.x - 1.0, h.y - 2.0, h.z - o.height), o.max_range + 1e-6);
    if (h.z > 0.1 && h.z < 0.3 && h.y > 1.5 && h.y < 2.5 && h.x > 2.9 && h.x < 3.6) {
      EXPECT_NEAR(h.x, 3.0, 1e-3);  // the face towards the robot
      ++on_box;
    }
    if (h.z > 0.7 && h.z < 0.85 && h.x > 0.95 && h.x < 2.05 && h.y > 2.9 && h.y < 3.65) {
      // Its near edge, or its underside (upward beams): either marks the overhang.
      EXPECT_TRUE(std::abs(h.y - 3.0) < 1e-3 || std::abs(h.z - 0.75) < 1e-3)
          << h.x << " " << h.y << " " << h.z;
      ++on_table;
    }
  }
  EXPECT_GT(on_box, 10);
  EXPECT_GT(on_table, 0);
}

TEST(RangeSensor, NothingBeyondItsRange) {
  const LowFurniture w;
  RangeSensorOptions o;
  o.max_range = 0.9;  // walls are 1 m away or more, the floor 1.3 m along the lowest ring
  EXPECT_TRUE(range_sweep(*w.caster, w.scene.floor_z, {1.0, 2.0, 0.0}, o).empty());
}

TEST(RangeSensor, OptionsNameTheBrokenField) {
  RangeSensorOptions o;
  o.rings = 0;
  try {
    o.validate();
    FAIL() << "rings = 0 accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("rings"), std::string::npos);
  }
  o = {};
  o.max_range = -1.0;
  EXPECT_THROW(o.validate(), InvalidArgument);
}

TEST(RangeSensor, TheTeamSweepsAtTheStartAndAfterMovingTheTriggerDistance) {
  const LowFurniture w;
  const DepthCamera camera(w.caster, w.scene.floor_z);
  const MeshDiscCollider collider(w.caster, w.scene.floor_z);
  SimTeamOptions o;
  o.motion.dt = 0.05;
  SimTeam team({{1.0, 2.0, 0.0}}, camera, collider, o, Rng(3));
  TeamStep first = team.advance(0.05);
  ASSERT_EQ(first.scans.size(), 1u);
  EXPECT_EQ(first.scans[0].robot, 0);
  EXPECT_NEAR(first.scans[0].origin.z, o.range_sensor.height, 1e-12);
  EXPECT_FALSE(first.scans[0].hits.empty());
  EXPECT_TRUE(team.advance(0.5).scans.empty());  // standing still: nothing new to sweep
  TimedTrajectory drive;
  drive.points = {{0.0, 1.0, 2.0, 0.0, -1}, {0.7 / 0.3, 1.7, 2.0, 0.0, -1}};  // 0.7 m at 0.3 m/s
  team.follow(0, drive);
  int sweeps = 0;
  for (int k = 0; k < 50; ++k) sweeps += static_cast<int>(team.advance(0.05).scans.size());
  EXPECT_EQ(sweeps, 3);  // after 0.2, 0.4 and 0.6 m
  o.range_sensor.enabled = false;
  SimTeam blind({{1.0, 2.0, 0.0}}, camera, collider, o, Rng(3));
  EXPECT_TRUE(blind.advance(0.05).scans.empty());
}

}  // namespace
}  // namespace omtscan::sim
