#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/error.hpp"
#include "robots/sim/depth_camera.hpp"
#include "robots/sim/ray_caster.hpp"
#include "robots/sim/scene_builtin.hpp"
#include "tests/sim/sensing_fixtures.hpp"

namespace omtscan::sim {
namespace {

using test::room_hit;

// builtin:empty_square: a 12 x 12 m room, inner wall faces at +-6 m, floor 0, ceiling 2.6 m.
constexpr double kHalf = 6.0, kH = 2.6;
Scene square() {
  return empty_square_scene();
}

DepthCameraOptions noise_off() {
  DepthCameraOptions o;
  o.noise.enabled = false;
  return o;
}

TEST(RayCaster, SingleRayDistanceAndTriangle) {
  const Scene s = square();
  const RayCaster rc(s.mesh);
  const RayHit h = rc.cast({0, 0, 1}, {1, 0, 0}, 10.0);
  ASSERT_TRUE(h.hit());
  EXPECT_NEAR(h.distance, 6.0, 1e-5);
  EXPECT_EQ(s.mesh.labels[h.triangle], SurfaceLabel::kWall);
  // Non-unit direction: distance in multiples of its length.
  EXPECT_NEAR(rc.cast({0, 0, 1}, {2, 0, 0}, 10.0).distance, 3.0, 1e-5);
  // Max distance shorter than the wall: no hit.
  EXPECT_FALSE(rc.cast({0, 0, 1}, {1, 0, 0}, 5.9).hit());
  // Straight down: the floor.
  const RayHit f = rc.cast({1, 2, 1.1}, {0, 0, -1}, 5.0);
  ASSERT_TRUE(f.hit());
  EXPECT_EQ(s.mesh.labels[f.triangle], SurfaceLabel::kFloor);
  EXPECT_NEAR(f.distance, 1.1, 1e-6);
}

TEST(RayCaster, PacketAndStreamModesAgreeWithSingleRays) {
  const Scene s = square();
  const RayCaster rc(s.mesh);
  std::vector<Ray> rays;
  for (int i = 0; i < 101; ++i) {  // not a multiple of any packet width
    const double a = 0.0625 * i;
    rays.push_back({{0.3, -0.2, 1.1}, {std::cos(a), std::sin(a), -0.3 + 0.006 * i}, 20.0});
  }
  rays[7].max_distance = -1.0;  // inactive lane
  std::vector<RayHit> single(rays.size());
  rc.cast(rays, single, RayQueryMode::kSingle);
  EXPECT_FALSE(single[7].hit());
  for (auto mode : {RayQueryMode::kPacket4, RayQueryMode::kPacket8, RayQueryMode::kPacket16,
                    RayQueryMode::kStream}) {
    std::vector<RayHit> hits(rays.size());
    rc.cast(rays, hits, mode);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      EXPECT_EQ(hits[i].triangle, single[i].triangle) << "ray " << i;
      if (single[i].hit()) {
        EXPECT_NEAR(hits[i].distance, single[i].distance, 1e-5);
      }
    }
  }
}

TEST(RayCaster, VisibilityAndNearestPoint) {
  Scene s = square();
  test::add_box(s.mesh, {1, -1, 0}, {2, 1, 1.5});
  const RayCaster rc(s.mesh);
  EXPECT_TRUE(rc.visible({0, 0, 1}, {0.9, 0, 1}));
  EXPECT_FALSE(rc.visible({0, 0, 1}, {3, 0, 1}));
  EXPECT_TRUE(rc.visible({0, 0, 1.6}, {3, 0, 1.6}));  // over the box
  // Nearest point: in front of the box face, over its top edge, and in the room's centre.
  auto n = rc.nearest({0.5, 0.2, 1.0});
  ASSERT_TRUE(n.has_value());
  EXPECT_NEAR(n->distance, 0.5, 1e-9);
  EXPECT_NEAR(n->point.x, 1.0, 1e-9);
  n = rc.nearest({0.7, 0.0, 1.9});  // closest to the box's top edge (1, y, 1.5)
  ASSERT_TRUE(n.has_value());
  EXPECT_NEAR(n->distance, std::hypot(0.3, 0.4), 1e-9);
  n = rc.nearest({-3.0, -4.0, 1.3});  // wall y = -6 is 2 m away, floor 1.3 m, ceiling 1.3 m
  ASSERT_TRUE(n.has_value());
  EXPECT_NEAR(n->distance, 1.3, 1e-9);
  EXPECT_FALSE(rc.nearest({-3.0, -4.0, 1.3}, 1.0).has_value());
}

TEST(RayCaster, HorizontalClearanceInHeightBand) {
  Scene s = square();
  test::add_box(s.mesh, {1, -1, 0.7}, {2, 1, 0.8});           // a table top, no legs
  test::add_box(s.mesh, {-3.5, 3.5, 1.6}, {-2.5, 4.0, 1.7});  // a shelf above the band
  const RayCaster rc(s.mesh);
  EXPECT_NEAR(rc.horizontal_clearance({0.5, 0.0}, 0.1, 1.5, 5.0), 0.5, 1e-9);
  EXPECT_NEAR(rc.horizontal_clearance({0.5, 1.3}, 0.1, 1.5, 5.0), std::hypot(0.5, 0.3), 1e-9);
  EXPECT_DOUBLE_EQ(rc.horizontal_clearance({1.5, 0.0}, 0.1, 1.5, 5.0), 0.0);  // under the top
  // The shelf (0.5 m away) is above the band: the nearest obstacles are the walls, 3 m away.
  EXPECT_NEAR(rc.horizontal_clearance({-3.0, 3.0}, 0.1, 1.5, 5.0), 3.0, 1e-9);
  EXPECT_NEAR(rc.horizontal_clearance({-3.0, 3.0}, 1.55, 1.65, 5.0), 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(rc.horizontal_clearance({-3.0, 3.0}, 0.1, 1.5, 1.0), 1.0);  // capped
}

TEST(RayCaster, RejectsBadMeshes) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}};
  m.triangles = {{0, 1, 2}};
  m.labels = {SurfaceLabel::kWall};
  EXPECT_THROW(RayCaster{m}, InvalidArgument);
  m.vertices.push_back({0, 1, 0});
  m.labels.clear();
  m.labels.resize(2);
  EXPECT_THROW(RayCaster{m}, InvalidArgument);
  EXPECT_FALSE(RayCaster(TriangleMesh{}).cast({0, 0, 0}, {1, 0, 0}, 10).hit());
}

// Depth from known poses against the analytic first hit along each pixel's ray.
TEST(DepthCamera, MatchesAnalyticRoomWithinOneMillimetre) {
  const Scene s = square();
  const DepthCamera cam(s, noise_off());
  const Pose2 poses[] = {{4.5, 0.0, 0.0},  {0.0, -4.8, -kPi / 2}, {4.0, 4.0, kPi / 4},
                         {-5.0, 3.0, 2.5}, {0.0, 0.0, 1.0},       {5.5, -5.5, -0.3}};
  int checked = 0, valid = 0;
  for (const Pose2& pose : poses) {
    const DepthCapture c = cam.capture({pose, 0, 0.0, false, nullptr});
    const DepthFrame& f = c.frame;
    ASSERT_EQ(f.width(), 160);
    ASSERT_EQ(f.height(), 120);
    EXPECT_NEAR(f.origin.z, 1.1, 1e-12);
    for (int v = 0; v < f.height(); ++v) {
      for (int u = 0; u < f.width(); ++u) {
        const double z = room_hit(f.origin, f.ray(u, v), -kHalf, -kHalf, kHalf, kHalf, kH);
        const float d = f.depth[static_cast<std::size_t>(v) * f.width() + u];
        if (std::abs(z - 0.2) < 1e-3 || std::abs(z - 3.0) < 1e-3) continue;  // on a range limit
        ++checked;
        if (z < 0.2 || z > 3.0) {
          EXPECT_EQ(d, 0.0f) << "pixel " << u << "," << v << " analytic " << z;
        } else {
          ++valid;
          EXPECT_NEAR(d, z, 1e-3) << "pixel " << u << "," << v;
        }
      }
    }
    // The point cloud holds exactly the valid pixels, in the world frame, on the room's surfaces.
    std::size_t n = 0;
    for (float d : f.depth) n += d > 0.0f;
    ASSERT_EQ(c.points.size(), n);
    for (const Vec3& p : c.points) {
      const double off = std::min({std::abs(std::abs(p.x) - kHalf), std::abs(std::abs(p.y) - kHalf),
                                   std::abs(p.z), std::abs(p.z - kH)});
      EXPECT_LT(off, 1e-3);
    }
  }
  EXPECT_GT(valid, 20000);           // walls and floor inside the range
  EXPECT_GT(checked - valid, 5000);  // and pixels beyond it
}

TEST(DepthCamera, InvalidOutsideRange) {
  const Scene s = square();
  const DepthCamera cam(s, noise_off());
  // 0.15 m in front of a wall it faces: every pixel sees the wall at 0.15 m, too near.
  const DepthCapture near = cam.capture({{5.85, 0.0, 0.0}, 0, 0.0, false, nullptr});
  for (float d : near.frame.depth) EXPECT_EQ(d, 0.0f);
  EXPECT_TRUE(near.points.empty());
  // 0.25 m away: all valid.
  const DepthCapture ok = cam.capture({{5.75, 0.0, 0.0}, 0, 0.0, false, nullptr});
  for (float d : ok.frame.depth) EXPECT_NEAR(d, 0.25f, 1e-4f);
  // From the centre of the 12 m room the walls are 6 m away: only floor pixels are in range.
  const DepthCapture mid = cam.capture({{0.0, 0.0, 0.3}, 0, 0.0, false, nullptr});
  for (int v = 0; v < 60; ++v) {
    for (int u = 0; u < 160; ++u)
      EXPECT_EQ(mid.frame.depth[static_cast<std::size_t>(v) * 160 + u], 0.0f);
  }
  int floor_valid = 0;
  for (int u = 0; u < 160; ++u)
    floor_valid += mid.frame.depth[static_cast<std::size_t>(119) * 160 + u] > 0;
  EXPECT_EQ(floor_valid, 160);
  // The clean depth keeps what lies beyond the range (just past 3 m) and +inf for misses.
  const auto clean = cam.clean_depth({0.0, 0.0, 0.0});
  EXPECT_TRUE(std::isinf(clean[static_cast<std::size_t>(60) * 160 + 80]));
}

TEST(DepthCamera, DownsampleAndYawAreHonoured) {
  const Scene s = square();
  DepthCameraOptions o = noise_off();
  o.camera.downsample = 1;
  o.mount_height = 0.8;
  const DepthCamera cam(s, o);
  const DepthCapture c = cam.capture({{4.0, 0.0, 0.0}, 3, 7.5, true, nullptr});
  EXPECT_EQ(c.frame.width(), 640);
  EXPECT_EQ(c.frame.height(), 480);
  EXPECT_EQ(c.frame.robot, 3);
  EXPECT_DOUBLE_EQ(c.frame.stamp_s, 7.5);
  EXPECT_TRUE(c.frame.at_task_view);
  EXPECT_NEAR(c.frame.origin.z, 0.8, 1e-12);
  // The centre pixels look straight at the wall 2 m ahead (tiny off-axis angle: depth is the
  // distance along the optical axis, so exactly 2 m for a wall facing the camera).
  EXPECT_NEAR(c.frame.depth[static_cast<std::size_t>(240) * 640 + 320], 2.0, 1e-4);
  EXPECT_NEAR(c.frame.depth[static_cast<std::size_t>(100) * 640 + 37], 2.0, 1e-4);
}

TEST(DepthCamera, NoiseNeedsAStreamAndIsSeeded) {
  const Scene s = square();
  const DepthCamera cam(s);  // noise on by default
  const Pose2 pose{4.0, 1.0, 0.2};
  EXPECT_THROW(cam.capture({pose, 0, 0.0, false, nullptr}), InvalidArgument);
  Rng a(42), b(42), c(43);
  const auto fa = cam.capture({pose, 0, 0.0, false, &a});
  const auto fb = cam.capture({pose, 0, 0.0, false, &b});
  const auto fc = cam.capture({pose, 0, 0.0, false, &c});
  EXPECT_EQ(fa.frame.depth, fb.frame.depth);
  EXPECT_NE(fa.frame.depth, fc.frame.depth);
  for (float d : fa.frame.depth) EXPECT_TRUE(d == 0.0f || (d >= 0.2f && d <= 3.0f));
}

TEST(DepthCamera, CaptureAllEqualsOneByOne) {
  const Scene s = square();
  const DepthCamera cam(s);
  std::vector<Rng> streams;
  for (int i = 0; i < 6; ++i) streams.push_back(Rng(7).split("robot/" + std::to_string(i)));
  std::vector<Rng> copies = streams;
  std::vector<CaptureRequest> req;
  for (int i = 0; i < 6; ++i)
    req.push_back({{-4.0 + 1.5 * i, 0.5 * i, 0.4 * i}, i, 1.0, false, &streams[i]});
  const auto all = cam.capture_all(req);
  ASSERT_EQ(all.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    CaptureRequest r = req[i];
    r.rng = &copies[i];
    const auto one = cam.capture(r);
    EXPECT_EQ(all[i].frame.depth, one.frame.depth) << "robot " << i;
    EXPECT_EQ(all[i].frame.robot, i);
  }
}

TEST(DepthCamera, RejectsBadOptions) {
  const Scene s = square();
  DepthCameraOptions o;
  o.max_range = 0.1;
  EXPECT_THROW(DepthCamera(s, o), InvalidArgument);
  o = {};
  o.camera.downsample = 0;
  EXPECT_THROW(DepthCamera(s, o), InvalidArgument);
  o = {};
  o.noise.baseline_m = 0.0;
  EXPECT_THROW(DepthCamera(s, o), InvalidArgument);
}

}  // namespace
}  // namespace omtscan::sim
