// Physical robots (robots.physical): every robot's body is seen by the others' cameras and
// lidars, a robot cannot drive into another, and the loop's teammate filter keeps teammates out
// of the map.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <vector>

#include "robots/sim/bodies.hpp"
#include "robots/sim/range_sensor.hpp"
#include "robots/sim/sim_team.hpp"
#include "scanner/loop/scan_loop.hpp"
#include "scanner/mapping/planning_maps.hpp"
#include "tests/sim/sensing_fixtures.hpp"

namespace omtscan::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Bodies, RaysMeetTheSideAndTheTopOfACylinder) {
  const TeammateBody b{0, {2.0, 0.0}, 0.2, 0.0, 0.5};
  EXPECT_NEAR(ray_body_distance({0, 0, 0.3}, {1, 0, 0}, b), 1.8, 1e-12);   // side
  EXPECT_NEAR(ray_body_distance({0, 0, 0.3}, {2, 0, 0}, b), 0.9, 1e-12);   // non-unit
  EXPECT_NEAR(ray_body_distance({2, 0, 1.0}, {0, 0, -1}, b), 0.5, 1e-12);  // top cap
  EXPECT_EQ(ray_body_distance({0, 0, 0.6}, {1, 0, 0}, b), kInf);           // above it
  EXPECT_EQ(ray_body_distance({0, 0, 0.3}, {-1, 0, 0}, b), kInf);          // behind
  EXPECT_EQ(ray_body_distance({0, 0.3, 0.3}, {1, 0, 0}, b), kInf);         // beside
  EXPECT_EQ(ray_body_distance({2.0, 0.0, 0.3}, {1, 0, 0}, b), kInf);       // from inside
  // Grazing down onto the top edge from far away hits the cap, not the side below it.
  const double t = ray_body_distance({0, 0, 1.0}, {1, 0, -0.25}, b);
  EXPECT_NEAR(1.0 - 0.25 * t, 0.5, 1e-12);
  const std::vector<TeammateBody> two{b, {1, {1.0, 0.0}, 0.2, 0.0, 0.5}};
  EXPECT_NEAR(ray_bodies_distance({0, 0, 0.3}, {1, 0, 0}, two, -1), 0.8, 1e-12);
  EXPECT_NEAR(ray_bodies_distance({0, 0, 0.3}, {1, 0, 0}, two, 1), 1.8, 1e-12);  // own skipped
}

struct PhysicalRoom {
  Scene scene = test::box_room(0, 0, 6, 4);
  std::shared_ptr<const RayCaster> caster = std::make_shared<const RayCaster>(scene.mesh);
};

TEST(Bodies, TheDepthCameraSeesATeammateButNotItself) {
  const PhysicalRoom w;
  DepthCameraOptions o;
  o.noise.enabled = false;
  const DepthCamera camera(w.caster, 0.0, o);
  CaptureRequest req;
  req.pose = {1.0, 2.0, 0.0};
  req.robot = 0;
  const DepthCapture empty = camera.capture(req);
  // A teammate 1.5 m ahead, 1.2 m tall (the camera at 1.1 m looks over a 0.5 m one up close).
  req.bodies = {{0, {1.0, 2.0}, 0.18, 0.0, 1.2}, {1, {2.5, 2.0}, 0.18, 0.0, 1.2}};
  const DepthCapture seen = camera.capture(req);
  const DepthFrame& f = seen.frame;
  const int u = f.width() / 2, v = f.height() / 2;
  const float z = f.depth[static_cast<std::size_t>(v) * f.width() + u];
  EXPECT_NEAR(z, 1.5 - 0.18, 0.02);  // its front, not the wall 5 m away (out of range: 0)
  EXPECT_EQ(empty.frame.depth[static_cast<std::size_t>(v) * f.width() + u], 0.0f);
}

// Robot 0 somewhere in the room among 8 teammates' bodies of random radius (and height, unless
// given), for the brute-force cross-checks.
CaptureRequest random_crowd(Rng& rng, std::optional<double> height) {
  CaptureRequest req;
  req.pose = {rng.uniform(1.0, 5.0), rng.uniform(1.0, 3.0), rng.uniform(-3.14, 3.14)};
  req.robot = 0;
  for (int k = 1; k <= 8; ++k) {
    const Point2 at{rng.uniform(0.3, 5.7), rng.uniform(0.3, 3.7)};
    const double radius = rng.uniform(0.1, 0.4);
    req.bodies.push_back({k, at, radius, 0.0, height ? *height : rng.uniform(0.3, 1.5)});
  }
  return req;
}

// The camera only tests the image columns a body can cover: the same image as testing every
// pixel against every body.
TEST(Bodies, TheCameraFindsEveryBodyPixelThatABruteForceFinds) {
  const PhysicalRoom w;
  DepthCameraOptions o;
  o.noise.enabled = false;
  const DepthCamera camera(w.caster, 0.0, o);
  Rng rng(11);
  int body_pixels = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const CaptureRequest req = random_crowd(rng, std::nullopt);
    const DepthCapture c = camera.capture(req);
    const std::vector<float> mesh = camera.clean_depth(req.pose);
    const DepthFrame& f = c.frame;
    for (int v = 0; v < f.height(); ++v) {
      for (int u = 0; u < f.width(); ++u) {
        const std::size_t k = static_cast<std::size_t>(v) * f.width() + u;
        const double tb = ray_bodies_distance(f.origin, f.ray(u, v), req.bodies, 0);
        float z = mesh[k];
        if (tb <= o.max_range * 1.05 + 0.05 && tb < z) {
          z = static_cast<float>(tb);
          ++body_pixels;
        }
        if (!(z >= o.min_range && z <= o.max_range)) z = 0.0f;
        ASSERT_NEAR(f.depth[k], z, 1e-4) << "trial " << trial << " pixel " << u << "," << v;
      }
    }
  }
  EXPECT_GT(body_pixels, 1000);
}

TEST(TeammateFilter, TheColumnCullDropsExactlyWhatABruteForceDrops) {
  // drop_teammate_pixels tests a body only in the image columns it can cover; a brute force over
  // every pixel and body must agree, with noisy frames (mixed pixels behind the bodies).
  const PhysicalRoom w;
  const DepthCamera camera(w.caster, 0.0, DepthCameraOptions{});
  Rng rng(12);
  int dropped = 0;
  for (int trial = 0; trial < 20; ++trial) {
    CaptureRequest req = random_crowd(rng, 0.5);
    req.rng = &rng;
    DepthFrame f = camera.capture(req).frame;
    DepthFrame brute = f;
    for (int v = 0; v < brute.height(); ++v)
      for (int u = 0; u < brute.width(); ++u) {
        if (!brute.valid(u, v)) continue;
        for (const TeammateBody& b : req.bodies)
          if (behind_teammate_body(brute.origin, brute.point(u, v), b, 0.1)) {
            brute.depth[static_cast<std::size_t>(v) * brute.width() + u] = kDroppedDepth;
            break;
          }
      }
    dropped += drop_teammate_pixels(f, req.bodies, 0.1);
    ASSERT_EQ(f.depth, brute.depth) << "trial " << trial;
  }
  EXPECT_GT(dropped, 1000);
}

TEST(Bodies, TheLidarSeesATeammate) {
  const PhysicalRoom w;
  RangeSensorOptions o;
  o.rings = 1;
  o.vertical_fov_deg = 0.0;
  o.beams = 360;
  const std::vector<TeammateBody> bodies{{1, {2.5, 2.0}, 0.18, 0.0, 0.5}};
  const std::vector<Vec3> hits = range_sweep(*w.caster, 0.0, {1.0, 2.0, 0.0}, o, bodies, 0);
  bool on_body = false;
  for (const Vec3& h : hits) on_body = on_body || std::abs(h.x - (2.5 - 0.18)) < 1e-6;
  EXPECT_TRUE(on_body);
  // Its own robot's sensor does not see the body it sits on.
  const std::vector<TeammateBody> own{{0, {1.0, 2.0}, 0.18, 0.0, 0.5}};
  EXPECT_EQ(range_sweep(*w.caster, 0.0, {1.0, 2.0, 0.0}, o, own, 0).size(),
            range_sweep(*w.caster, 0.0, {1.0, 2.0, 0.0}, o).size());
}

// A physical team of robots without lidars in the 6 m x 4 m room.
class PhysicalTeam : public ::testing::Test {
 protected:
  PhysicalTeam() {
    o.range_sensor.enabled = false;
    o.physical = true;
  }
  std::unique_ptr<SimTeam> make(const std::vector<Pose2>& starts) const {
    return std::make_unique<SimTeam>(starts, camera, collider, o, Rng(4));
  }
  const PhysicalRoom w;
  const DepthCamera camera{w.caster, 0.0};
  const MeshDiscCollider collider{w.caster, 0.0};
  SimTeamOptions o;
};

TEST_F(PhysicalTeam, RobotsDrivingHeadOnStopAtContactAndNeverOverlap) {
  o.safety_layer = false;  // nothing holds them: the bodies stop them
  const std::vector<Pose2> starts{{1.0, 2.0, 0.0}, {5.0, 2.0, std::numbers::pi}};
  auto team_ptr = make(starts);
  SimTeam& team = *team_ptr;
  team.follow(0, test::straight_drive(starts[0], {5.0, 2.0}, o.motion.speed));
  team.follow(1, test::straight_drive(starts[1], {1.0, 2.0}, o.motion.speed));
  std::vector<RobotEvent> contacts;
  int collisions = 0;
  double closest = 1e9;
  for (int k = 0; k < 400; ++k) {
    for (const RobotEvent& e : team.advance(0.05).events) {
      if (e.kind == RobotEvent::Kind::kRobotContact) contacts.push_back(e);
      if (e.kind == RobotEvent::Kind::kCollision) ++collisions;
    }
    closest =
        std::min(closest, distance(team.state(0).pose.position(), team.state(1).pose.position()));
  }
  EXPECT_EQ(collisions, 0);  // a teammate is not an obstacle of the scene
  EXPECT_GE(closest, 2 * o.motion.radius - 1e-9);
  ASSERT_FALSE(contacts.empty());
  EXPECT_LE(contacts.size(), 2u);  // each stops once
  EXPECT_NE(contacts[0].other, contacts[0].robot);
  EXPECT_NEAR(contacts[0].where.x, 3.0, 0.1);
  // Both stopped short of each other, nowhere near the other's start.
  EXPECT_LT(team.state(0).pose.x, 3.0);
  EXPECT_GT(team.state(1).pose.x, 3.0);
  EXPECT_TRUE(team.state(0).idle && team.state(1).idle);
}

struct Drive {
  std::vector<RobotEvent> contacts, deadlocks;
  int collisions = 0;
  double closest = 1e9;
};

Drive drive(SimTeam& team, int steps) {
  Drive d;
  for (int k = 0; k < steps; ++k) {
    for (const RobotEvent& e : team.advance(0.05).events) {
      if (e.kind == RobotEvent::Kind::kRobotContact) d.contacts.push_back(e);
      if (e.kind == RobotEvent::Kind::kDeadlock) d.deadlocks.push_back(e);
      if (e.kind == RobotEvent::Kind::kCollision) ++d.collisions;
    }
    for (int i = 0; i < team.size(); ++i)
      for (int j = i + 1; j < team.size(); ++j)
        d.closest = std::min(
            d.closest, distance(team.state(i).pose.position(), team.state(j).pose.position()));
  }
  return d;
}

TEST_F(PhysicalTeam, HeadOnRobotsHoldApartAndTheDeadlockIsReported) {
  const std::vector<Pose2> starts{{1.0, 2.0, 0.0}, {5.0, 2.0, std::numbers::pi}};
  auto team_ptr = make(starts);
  SimTeam& team = *team_ptr;
  team.follow(0, test::straight_drive(starts[0], {5.0, 2.0}, o.motion.speed));
  team.follow(1, test::straight_drive(starts[1], {1.0, 2.0}, o.motion.speed));
  const Drive d = drive(team, 400);
  EXPECT_TRUE(d.contacts.empty());
  EXPECT_EQ(d.collisions, 0);
  // Both close in during the last step before they hold.
  EXPECT_GE(d.closest, 2 * o.motion.radius + o.stop_gap - 2 * o.motion.speed * 0.05 - 1e-9);
  ASSERT_EQ(d.deadlocks.size(), 2u);  // each waited deadlock_s for the other, then stopped
  EXPECT_EQ(d.deadlocks[0].other, 1 - d.deadlocks[0].robot);
  EXPECT_TRUE(team.state(0).idle && team.state(1).idle);
  EXPECT_NEAR(team.state(0).wait_s, o.deadlock_s, 0.1);
}

TEST_F(PhysicalTeam, ARobotWaitsForATeammateParkedInItsWay) {
  const std::vector<Pose2> starts{{1.0, 2.0, 0.0}, {3.0, 2.0, 0.0}};  // robot 1 stays put
  auto team_ptr = make(starts);
  SimTeam& team = *team_ptr;
  team.follow(0, test::straight_drive(starts[0], {5.0, 2.0}, o.motion.speed));
  const Drive d = drive(team, 200);
  EXPECT_TRUE(d.contacts.empty());
  ASSERT_EQ(d.deadlocks.size(), 1u);
  EXPECT_EQ(d.deadlocks[0].robot, 0);
  EXPECT_EQ(d.deadlocks[0].other, 1);
  EXPECT_LT(team.state(0).pose.x, 3.0 - 2 * o.motion.radius);
}

TEST_F(PhysicalTeam, OfTwoRobotsCrossingTheLowerIdGoesFirstAndBothArrive) {
  // They reach the crossing point (3, 2) at about the same time.
  const std::vector<Pose2> starts{{1.5, 2.0, 0.0}, {3.0, 0.5, std::numbers::pi / 2}};
  auto team_ptr = make(starts);
  SimTeam& team = *team_ptr;
  team.follow(0, test::straight_drive(starts[0], {5.0, 2.0}, o.motion.speed));
  team.follow(1, test::straight_drive(starts[1], {3.0, 3.5}, o.motion.speed));
  const Drive d = drive(team, 600);
  EXPECT_TRUE(d.contacts.empty());
  EXPECT_TRUE(d.deadlocks.empty());
  EXPECT_GE(d.closest, 2 * o.motion.radius);
  EXPECT_NEAR(team.state(0).pose.x, 5.0, 0.05);  // both arrive
  EXPECT_NEAR(team.state(1).pose.y, 3.5, 0.05);
  EXPECT_EQ(team.state(0).wait_s, 0.0);  // the lower id never waited ...
  EXPECT_GT(team.state(1).wait_s, 0.5);  // ... the other let it pass
}

TEST_F(PhysicalTeam, NotPhysicalTheyStillPassThrough) {
  o.physical = false;
  const std::vector<Pose2> starts{{1.0, 2.0, 0.0}, {5.0, 2.0, std::numbers::pi}};
  auto team_ptr = make(starts);
  SimTeam& team = *team_ptr;
  team.follow(0, test::straight_drive(starts[0], {5.0, 2.0}, o.motion.speed));
  team.follow(1, test::straight_drive(starts[1], {1.0, 2.0}, o.motion.speed));
  for (int k = 0; k < 400; ++k) team.advance(0.05);
  EXPECT_NEAR(team.state(0).pose.x, 5.0, 0.05);
}

// Asks for nothing: the loop's initial 360-degree turn is the whole scan.
class Idle final : public IntervalPlanner {
 public:
  IntervalPlan plan(const PlanningMaps&, const std::vector<PlannerRobot>&, int) override {
    return {};
  }
};

// Occupied voxels inside a robot's body (its disc up to 0.5 m) at `at`.
int occupied_inside(const ScanMaps& maps, Point2 at) {
  int n = 0;
  for (double x = -0.16; x <= 0.16; x += 0.04)
    for (double y = -0.16; y <= 0.16; y += 0.04)
      for (double z = 0.05; z <= 0.5; z += 0.05)
        if (x * x + y * y <= 0.16 * 0.16 &&
            maps.state().occupancy().state_at({at.x + x, at.y + y, z}) == VoxelState::kOccupied)
          ++n;
  return n;
}

// Occupied voxels in the open room between and around two robots (x 1.2 .. 4.8, y 1 .. 3, from
// above the floor's voxel up to 1.2 m), where the box room has nothing: phantoms.
int occupied_in_the_open(const ScanMaps& maps) {
  int n = 0;
  for (double x = 1.2; x <= 4.8; x += 0.05)
    for (double y = 1.0; y <= 3.0; y += 0.05)
      for (double z = 0.15; z <= 1.2; z += 0.05)
        if (maps.state().occupancy().state_at({x, y, z}) == VoxelState::kOccupied) ++n;
  return n;
}

struct FacingScan {
  int inside = 0;  // occupied voxels inside where the robots stood
  int open = 0;    // occupied voxels anywhere in the open room
};

// Two robots 1.6 m apart turn in place, each seeing the other for a good part of the turn.
FacingScan scan_facing_each_other(bool filter, bool noise = false) {
  const PhysicalRoom w;
  DepthCameraOptions co;
  co.noise.enabled = noise;
  const DepthCamera camera(w.caster, 0.0, co);
  const MeshDiscCollider collider(w.caster, 0.0);
  SimTeamOptions o;
  o.physical = true;
  o.body_height = 1.2;  // tall enough for the camera at 1.1 m to see it all round
  const std::vector<Pose2> starts{{2.2, 2.0, 0.0}, {3.8, 2.0, std::numbers::pi}};
  SimTeam team(starts, camera, collider, o, Rng(7));
  ScanLoopOptions lo;
  lo.teammate_filter = filter;
  lo.body_height = o.body_height;
  Idle planner;
  ScanMaps maps;
  const EpisodeResult r = ScanLoop(lo, planner, team, maps).run();
  EXPECT_GT(r.frames, 0);
  if (filter) {
    EXPECT_GT(r.teammate_pixels_dropped, 0);
  }
  return {occupied_inside(maps, starts[0].position()) + occupied_inside(maps, starts[1].position()),
          occupied_in_the_open(maps)};
}

TEST(TeammateFilter, RobotsFacingEachOtherLeaveNoObstacleWhereTheOtherStood) {
  EXPECT_EQ(scan_facing_each_other(true).inside, 0);
  // Without the filter each robot maps the other as an obstacle (the test can fail).
  EXPECT_GT(scan_facing_each_other(false).inside, 0);
}

TEST(TeammateFilter, MixedPixelsAtATeammatesSilhouetteLeaveNoPhantoms) {
  // With the camera's noise (sub-pixel resampling mixes a teammate's depth with the wall's behind
  // it at its silhouette) the open room stays open: a pixel whose ray passes through the body is
  // dropped wherever its depth puts it. Dropping only the points inside the body left the mixed
  // ones floating behind it, and a 6-robot team closed a doorway with them (mp3d1_like, seed 3).
  const FacingScan s = scan_facing_each_other(true, true);
  EXPECT_EQ(s.inside, 0);
  EXPECT_EQ(s.open, 0);
}

TEST(TeammateFilter, AReturnBehindABodyIsDroppedOneInFrontIsKept) {
  const TeammateBody b{1, {2.0, 0.0}, 0.18, 0.0, 0.5};
  const Vec3 o{0.0, 0.0, 0.3};
  EXPECT_TRUE(behind_teammate_body(o, {1.85, 0.0, 0.3}, b, 0.1));  // on its front
  EXPECT_TRUE(behind_teammate_body(o, {3.0, 0.05, 0.3}, b, 0.1));  // behind it (a mixed pixel)
  EXPECT_FALSE(behind_teammate_body(o, {1.5, 0.0, 0.3}, b, 0.1));  // in front of it
  EXPECT_FALSE(behind_teammate_body(o, {3.0, 0.5, 0.3}, b, 0.1));  // beside it
  EXPECT_FALSE(behind_teammate_body({0, 0, 1.1}, {3.0, 0.0, 1.0}, b, 0.1));  // over its top
  EXPECT_TRUE(behind_teammate_body({0, 0, 1.1}, {2.0, 0.0, 0.55}, b, 0.1));  // on its top
}

}  // namespace
}  // namespace omtscan::sim
