// The simulated team reports robots that drive through each other (it does not stop them): one
// kRobotContact event when two discs begin to overlap, none while they stay overlapped.
#include <gtest/gtest.h>

#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "robots/sim/sim_team.hpp"
#include "tests/sim/sensing_fixtures.hpp"

namespace omtscan::sim {
namespace {

struct EmptyRoom {
  Scene scene = test::box_room(0, 0, 6, 4);
  std::shared_ptr<const RayCaster> caster = std::make_shared<const RayCaster>(scene.mesh);
};

TEST(SimTeam, RobotsPassingThroughEachOtherAreReportedOncePerEncounter) {
  const EmptyRoom w;
  const DepthCamera camera(w.caster, w.scene.floor_z);
  const MeshDiscCollider collider(w.caster, w.scene.floor_z);
  SimTeamOptions o;
  o.motion.dt = 0.05;
  o.range_sensor.enabled = false;
  const std::vector<Pose2> starts{{1.0, 2.0, 0.0}, {5.0, 2.0, std::numbers::pi}, {1.0, 0.6, 0.0}};
  SimTeam team(starts, camera, collider, o, Rng(4));
  team.follow(0, test::straight_drive(starts[0], {5.0, 2.0}, o.motion.speed));
  team.follow(1, test::straight_drive(starts[1], {1.0, 2.0}, o.motion.speed));
  std::vector<RobotEvent> contacts;
  int collisions = 0;
  for (int k = 0; k < 400; ++k) {
    for (const RobotEvent& e : team.advance(0.05).events) {
      if (e.kind == RobotEvent::Kind::kRobotContact) contacts.push_back(e);
      if (e.kind == RobotEvent::Kind::kCollision) ++collisions;
    }
  }
  EXPECT_EQ(collisions, 0);
  ASSERT_EQ(contacts.size(), 1u);  // robots 0 and 1 meet once; robot 2 stays 1.4 m away
  EXPECT_EQ(contacts[0].robot, 0);
  EXPECT_NEAR(contacts[0].where.x, 3.0, 0.1);
  EXPECT_NEAR(contacts[0].where.y, 2.0, 1e-6);
  EXPECT_NE(contacts[0].what.find("robots 0 and 1"), std::string::npos) << contacts[0].what;
  ASSERT_TRUE(contacts[0].contact_direction.has_value());
  EXPECT_NEAR(contacts[0].contact_direction->x, 1.0, 1e-6);  // robot 1 is ahead of robot 0
  // They passed through: both reached the other's start.
  EXPECT_NEAR(team.state(0).pose.x, 5.0, 0.05);
  EXPECT_NEAR(team.state(1).pose.x, 1.0, 0.05);
  // Driving back meets again: a second encounter, a second event.
  team.follow(0, test::straight_drive(team.state(0).pose, {1.0, 2.0}, o.motion.speed));
  int again = 0;
  for (int k = 0; k < 400; ++k)
    for (const RobotEvent& e : team.advance(0.05).events)
      again += e.kind == RobotEvent::Kind::kRobotContact ? 1 : 0;
  EXPECT_EQ(again, 1);
}

}  // namespace
}  // namespace omtscan::sim
