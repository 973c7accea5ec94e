#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "robots/sim/ground_truth.hpp"
#include "robots/sim/sim_robot.hpp"
#include "tests/sim/sensing_fixtures.hpp"

namespace omtscan::sim {
namespace {

struct World {
  Scene scene = test::box_room(0, 0, 6, 4);
  std::shared_ptr<const RayCaster> caster;
  std::unique_ptr<DepthCamera> camera;
  std::unique_ptr<MeshDiscCollider> collider;
  World() {
    test::add_box(scene.mesh, {3.0, 1.5, 0.0}, {3.5, 2.5, 0.9});  // a cabinet
    caster = std::make_shared<const RayCaster>(scene.mesh);
    camera = std::make_unique<DepthCamera>(caster, scene.floor_z);
    collider = std::make_unique<MeshDiscCollider>(caster, scene.floor_z);
  }
};

TimedPath line(Point2 a, Point2 b, double speed, double yaw) {
  return TimedPath{{{0.0, a.x, a.y, yaw, false}, {distance(a, b) / speed, b.x, b.y, yaw, false}}};
}

TEST(SimRobot, DrivingIntoTheCabinetIsReportedAndFramesAreCaptured) {
  World w;
  SimRobot robot(4, {1.0, 2.0, 0.0}, *w.camera, *w.collider, Rng(1).split("robot/4/noise"));
  robot.follow(line({1.0, 2.0}, {5.0, 2.0}, 0.3, 0.0));  // straight through the cabinet
  std::vector<DepthCapture> frames;
  for (int i = 0; i < 400; ++i) {
    if (auto f = robot.advance()) frames.push_back(std::move(*f));
    // Never overlapping the cabinet (front face at x = 3.0).
    EXPECT_LE(robot.pose().x + 0.18, 3.0 + 1e-9);
  }
  ASSERT_EQ(robot.collisions().size(), 1u);
  const CollisionEvent& ev = robot.collisions()[0];
  EXPECT_EQ(ev.robot, 4);
  EXPECT_GT(ev.attempted.x + 0.18, 3.0);
  EXPECT_TRUE(robot.blocked());
  EXPECT_NEAR(robot.odometer(), robot.pose().x - 1.0, 1e-9);
  EXPECT_GT(ev.contact_direction.x, 0.99);  // the bumper's front touched
  // About one frame per 0.2 m driven, each stamped and from the robot's pose at that time.
  EXPECT_GE(frames.size(), 7u);
  EXPECT_EQ(robot.frames_captured(), frames.size());
  double prev_t = -1.0;
  for (const DepthCapture& c : frames) {
    EXPECT_EQ(c.frame.robot, 4);
    EXPECT_GT(c.frame.stamp_s, prev_t);
    prev_t = c.frame.stamp_s;
    EXPECT_NEAR(c.frame.origin.z, 1.1, 1e-12);
    EXPECT_FALSE(c.points.empty());  // the cabinet and the far wall are in range
  }
}

TEST(SimRobot, GrazingACornerReportsTheSideThatTouched) {
  World w;
  // Driving +y past the cabinet's west face (x = 3.0, y from 1.5) with 0.17 m to spare sideways:
  // the disc meets the corner (3.0, 1.5), to the right of the direction of travel.
  SimRobot robot(1, {2.83, 0.5, 0.0}, *w.camera, *w.collider, Rng(1).split("robot/1/noise"));
  robot.follow(line({2.83, 0.5}, {2.83, 3.5}, 0.3, 0.0));
  for (int i = 0; i < 400 && robot.collisions().empty(); ++i) robot.advance();
  ASSERT_EQ(robot.collisions().size(), 1u);
  const Point2 d = robot.collisions()[0].contact_direction;
  EXPECT_NEAR(d.norm(), 1.0, 1e-9);
  EXPECT_GT(d.x, 0.5);  // towards the cabinet, not straight ahead along the path
  EXPECT_GT(d.y, 0.0);
}

TEST(SimRobot, DrivingIntoAWallIsReported) {
  World w;
  SimRobot robot(0, {5.0, 0.5, 0.0}, *w.camera, *w.collider, Rng(2));
  robot.follow(line({5.0, 0.5}, {5.0, -1.0}, 0.3, -kPi / 2));  // through the wall y = 0
  for (int i = 0; i < 200; ++i) {
    robot.advance();
    EXPECT_GE(robot.pose().y - 0.18, -1e-9);
  }
  ASSERT_EQ(robot.collisions().size(), 1u);
  EXPECT_LT(robot.collisions()[0].attempted.y, 0.18);
  EXPECT_TRUE(robot.blocked());
}

TEST(SimRobot, StepAllIsDeterministicAndMatchesOneByOne) {
  World w;
  auto make = [&](int i) {
    return std::make_unique<SimRobot>(i, Pose2{0.5 + 0.4 * i, 0.5, 0.3 * i}, *w.camera, *w.collider,
                                      Rng(9).split("robot/" + std::to_string(i)));
  };
  std::vector<std::unique_ptr<SimRobot>> a, b;
  for (int i = 0; i < 4; ++i) {
    a.push_back(make(i));
    b.push_back(make(i));
    const TimedPath p = line({0.5 + 0.4 * i, 0.5}, {0.5 + 0.4 * i, 3.2}, 0.3, 1.0 + 0.3 * i);
    a.back()->follow(p);
    b.back()->follow(p);
  }
  std::vector<SimRobot*> ptrs;
  for (auto& r : a) ptrs.push_back(r.get());
  std::size_t total = 0;
  for (int step = 0; step < 200; ++step) {
    const StepAllResult res = step_all(ptrs);
    EXPECT_TRUE(res.collisions.empty());
    // The same steps one robot at a time give the same frames in the same order.
    std::vector<DepthCapture> one;
    for (auto& r : b) {
      if (auto f = r->advance()) one.push_back(std::move(*f));
    }
    ASSERT_EQ(res.frames.size(), one.size());
    for (std::size_t k = 0; k < one.size(); ++k) {
      EXPECT_EQ(res.frames[k].frame.robot, one[k].frame.robot);
      EXPECT_EQ(res.frames[k].frame.depth, one[k].frame.depth);
    }
    total += res.frames.size();
  }
  EXPECT_GT(total, 4u * 10u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(a[i]->pose(), b[i]->pose());
}

}  // namespace
}  // namespace omtscan::sim
