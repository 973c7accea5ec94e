// The ROS-free parts of the Turtlebot adapter: the deployment config, the pose filter, cloud
// re-projection (round trip against the simulator's camera, rejections), the trajectory tracker
// driving the fake base (task views, fixed camera, lag, move_base goals) and the fake base.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/error.hpp"
#include "robots/sim/depth_camera.hpp"
#include "robots/sim/scene_builtin.hpp"
#include "robots/turtlebot/cloud_projection.hpp"
#include "robots/turtlebot/fake_base.hpp"
#include "robots/turtlebot/pose_filter.hpp"
#include "robots/turtlebot/trajectory_tracker.hpp"
#include "robots/turtlebot/turtlebot_config.hpp"
#include "scanner/loop/scan_loop.hpp"

namespace omtscan::turtlebot {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = kPi / 180.0;

fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path p =
      fs::temp_directory_path() / ("omtscan_test_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p;
}

// ---- config -------------------------------------------------------------------------------

TEST(TurtlebotConfig, ShippedFileLoadsWithTurtlebot2Values) {
  const TurtlebotConfig c = load_turtlebot_config(OMTSCAN_TURTLEBOT_CONFIG);
  EXPECT_EQ(c.namespaces, (std::vector<std::string>{"tb0", "tb1", "tb2"}));
  EXPECT_DOUBLE_EQ(c.speed, 0.3);
  EXPECT_DOUBLE_EQ(c.radius, 0.18);
  EXPECT_DOUBLE_EQ(c.mount_height, 1.1);
  EXPECT_EQ(c.camera, CameraMount::kPan);
  EXPECT_EQ(c.pose_source, PoseSource::kTf);
  EXPECT_DOUBLE_EQ(c.robustness.stale_after_s, 1.0);
  EXPECT_EQ(c.frame(c.base_frame, 1), "tb1/base_link");
  EXPECT_EQ(c.resolve(c.topics.cmd_vel, 2), "tb2/cmd_vel");
  const std::vector<std::string> o = c.run_config_overrides();
  EXPECT_NE(std::find(o.begin(), o.end(), "robots.count=3"), o.end());
  EXPECT_NE(std::find(o.begin(), o.end(), "sensor.mount_height=1.1"), o.end());
  // Real robots see each other: the loop filters teammates out of the maps.
  EXPECT_NE(std::find(o.begin(), o.end(), "robots.physical=true"), o.end());
}

TEST(TurtlebotConfig, OverridesAndLeadingSlashes) {
  const TurtlebotConfig c = load_turtlebot_config(
      OMTSCAN_TURTLEBOT_CONFIG,
      {"team.namespaces=[alpha, beta]", "team.base_frame=/{ns}_base", "robot.camera=fixed"});
  EXPECT_EQ(c.namespaces.size(), 2u);
  EXPECT_EQ(c.frame(c.base_frame, 1), "beta_base");
  EXPECT_EQ(c.camera, CameraMount::kFixed);
}

TEST(TurtlebotConfig, BadFilesNameFileLineAndKey) {
  const fs::path unknown =
      write_temp("unknown.yaml", "team:\n  namespaces: [tb0]\nrobot:\n  sped: 0.3\n");
  try {
    load_turtlebot_config(unknown);
    FAIL() << "unknown key accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(unknown.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sped"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().line, 4) << e.what();
  }
  const fs::path bad_choice = write_temp("choice.yaml", "robot:\n  camera: tilted\n");
  EXPECT_THROW(load_turtlebot_config(bad_choice), ConfigError);
  const fs::path range = write_temp("range.yaml", "robustness:\n  stale_after_s: -1\n");
  EXPECT_THROW(load_turtlebot_config(range), ConfigError);
  const fs::path twice = write_temp("twice.yaml", "team:\n  namespaces: [tb0, tb0]\n");
  EXPECT_THROW(load_turtlebot_config(twice), ConfigError);
  const fs::path none = write_temp("none.yaml", "team:\n  namespaces: []\n");
  EXPECT_THROW(load_turtlebot_config(none), ConfigError);
  for (const fs::path& p : {unknown, bad_choice, range, twice, none}) fs::remove(p);
}

// ---- pose filter --------------------------------------------------------------------------

TEST(PoseFilter, RejectsNanJumpsAndOldPosesAndGoesStale) {
  PoseFilter f({0.3, 0.5, 3, 1.0, 0.5});
  EXPECT_TRUE(f.stale(0.0));
  EXPECT_EQ(f.offer(0.0, {0, 0, 0}, 0.0), PoseVerdict::kFirst);
  EXPECT_EQ(f.offer(0.1, {0.03, 0, 0}, 0.1), PoseVerdict::kAccepted);
  EXPECT_EQ(f.offer(0.2, {std::nan(""), 0, 0}, 0.2), PoseVerdict::kNotFinite);
  EXPECT_EQ(f.offer(0.2, {0, 0, std::numeric_limits<double>::infinity()}, 0.2),
            PoseVerdict::kNotFinite);
  EXPECT_EQ(f.offer(0.05, {0.0, 0, 0}, 0.2), PoseVerdict::kOutOfOrder);
  EXPECT_EQ(f.offer(0.3, {3.0, 0, 0}, 0.3), PoseVerdict::kJump);  // 3 m in 0.2 s
  EXPECT_DOUBLE_EQ(f.pose().x, 0.03);
  EXPECT_FALSE(f.stale(1.05));
  EXPECT_TRUE(f.stale(1.2));  // last accepted at 0.1
  // After a long gap the robot may have driven far: speed * gap + slack.
  EXPECT_EQ(f.offer(10.0, {2.8, 0, 0}, 10.0), PoseVerdict::kAccepted);
  EXPECT_NEAR(f.odometer(), 2.8, 1e-12);
  EXPECT_EQ(f.rejected(), 4);
}

TEST(PoseFilter, AStampFromTheFutureNeitherMovesNorPinsTheRobot) {
  // E.g. a wall-clock stamp in a sim-time system: it would allow any jump and outlive every
  // later pose.
  PoseFilter f({0.3, 0.5, 3, 1.0, 0.5});
  f.offer(10.0, {1, 1, 0}, 10.0);
  EXPECT_EQ(f.offer(1.7e9, {40, 3, 0}, 10.1), PoseVerdict::kFuture);
  EXPECT_EQ(f.offer(10.2, {1.01, 1, 0}, 10.2), PoseVerdict::kAccepted);
  EXPECT_DOUBLE_EQ(f.pose().x, 1.01);
  EXPECT_EQ(f.offer(10.5, {1.02, 1, 0}, 10.2), PoseVerdict::kAccepted);  // within max_future_s
}

TEST(PoseFilter, ConsistentPosesAfterAJumpReanchor) {
  PoseFilter f({0.3, 0.5, 3, 1.0, 0.5});
  f.offer(0.0, {0, 0, 0}, 0.0);
  EXPECT_EQ(f.offer(0.1, {5.0, 5.0, 0}, 0.1), PoseVerdict::kJump);
  EXPECT_EQ(f.offer(0.2, {5.01, 5.0, 0}, 0.2), PoseVerdict::kJump);
  EXPECT_EQ(f.offer(0.3, {5.02, 5.0, 0}, 0.3), PoseVerdict::kReanchored);
  EXPECT_DOUBLE_EQ(f.pose().x, 5.02);
  EXPECT_DOUBLE_EQ(f.odometer(), 0.0);  // the relocalisation is not driving
  // A jump back and forth never re-anchors.
  PoseFilter g({0.3, 0.5, 3, 1.0, 0.5});
  g.offer(0.0, {0, 0, 0}, 0.0);
  for (int k = 1; k <= 10; ++k) {
    EXPECT_EQ(g.offer(0.1 * k, {k % 2 ? 4.0 : -4.0, 0, 0}, 0.1 * k), PoseVerdict::kJump);
  }
}

// ---- cloud projection ---------------------------------------------------------------------

struct SceneCamera {
  Scene scene = builtin_scene("empty_square");
  std::shared_ptr<const sim::RayCaster> caster = std::make_shared<const sim::RayCaster>(scene.mesh);
  sim::DepthCamera camera(int downsample, double max_range) const {
    sim::DepthCameraOptions o;
    o.camera.downsample = downsample;
    o.noise.enabled = false;
    o.max_range = max_range;
    return sim::DepthCamera(caster, scene.floor_z, o);
  }
};

// Camera-to-world of an optical frame at (x, y, h) looking horizontally along yaw.
RigidTransform optical_pose(double x, double y, double h, double yaw, double pitch = 0.0) {
  // Body frame (x forward, z up) rotated by yaw then pitch (nose down positive), then optical.
  const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
  const Vec3 fwd{cy * cp, sy * cp, -sp};
  const Vec3 right{sy, -cy, 0.0};
  const Vec3 down = fwd.cross(right);  // x right, y down, z forward: right x down = forward
  RigidTransform T;
  const Vec3 cols[3] = {right, down, fwd};
  for (int c = 0; c < 3; ++c) {
    T.r[0][c] = cols[c].x;
    T.r[1][c] = cols[c].y;
    T.r[2][c] = cols[c].z;
  }
  T.t = {x, y, h};
  return T;
}

CloudLayout layout_of(const std::vector<float>& xyz, std::uint32_t w, std::uint32_t h) {
  CloudLayout c;
  c.width = w;
  c.height = h;
  c.point_step = 12;
  c.row_step = 12 * w;
  c.x_offset = 0;
  c.y_offset = 4;
  c.z_offset = 8;
  c.data = std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(xyz.data()),
                                         xyz.size() * sizeof(float));
  return c;
}

TEST(CloudProjection, OpticalFrameQuaternionOfTheFakeMatches) {
  // The fake publishes body -> optical as (-0.5, 0.5, -0.5, 0.5): optical z is body x.
  const RigidTransform T = RigidTransform::from_quaternion(-0.5, 0.5, -0.5, 0.5, {});
  const Vec3 z = T.rotate({0, 0, 1}), x = T.rotate({1, 0, 0}), y = T.rotate({0, 1, 0});
  EXPECT_NEAR(z.x, 1.0, 1e-12);
  EXPECT_NEAR(x.y, -1.0, 1e-12);  // optical x is body right
  EXPECT_NEAR(y.z, -1.0, 1e-12);  // optical y is body down
  EXPECT_NEAR(optical_heading(optical_pose(0, 0, 1, 0.7)), 0.7, 1e-12);
}

TEST(CloudProjection, RoundTripOfTheSimulatedCameraIsExact) {
  const SceneCamera sc;
  const sim::DepthCamera cam = sc.camera(4, 3.0);
  const Pose2 pose{0.5, -1.0, 0.8};
  sim::CaptureRequest req;
  req.pose = pose;
  const DepthFrame original = cam.capture(req).frame;
  const std::vector<float> xyz = optical_points(original);
  ProjectionOptions o;
  const ProjectionResult r =
      project_cloud(layout_of(xyz, 160, 120), optical_pose(pose.x, pose.y, 1.1, pose.theta), o);
  ASSERT_TRUE(r.frame) << r.rejected;
  EXPECT_NEAR(r.frame->yaw, pose.theta, 1e-12);
  EXPECT_NEAR(r.frame->origin.z, 1.1, 1e-12);
  int valid = 0;
  for (std::size_t i = 0; i < original.depth.size(); ++i) {
    EXPECT_NEAR(r.frame->depth[i], original.depth[i], 1e-4) << "pixel " << i;
    valid += original.depth[i] > 0;
  }
  EXPECT_GT(valid, 1000);
  EXPECT_EQ(r.used, static_cast<std::size_t>(valid));
}

TEST(CloudProjection, FinerCloudsFillEveryPixelAndFarPointsMeanNoReturn) {
  // A 320 x 240 camera (downsample 2) projected into the 160 x 120 model: nearest of each 2 x 2.
  const SceneCamera sc;
  const Pose2 pose{-1.0, 0.3, -2.0};
  sim::CaptureRequest req;
  req.pose = pose;
  const DepthFrame coarse = sc.camera(4, 3.0).capture(req).frame;
  const DepthFrame fine = sc.camera(2, 8.0).capture(req).frame;  // up to 8 m, as a real camera
  const std::vector<float> xyz = optical_points(fine);
  ProjectionOptions o;  // keeps up to 3 m
  const ProjectionResult r =
      project_cloud(layout_of(xyz, 320, 240), optical_pose(pose.x, pose.y, 1.1, pose.theta), o);
  ASSERT_TRUE(r.frame) << r.rejected;
  int both = 0, mismatched_validity = 0;
  for (std::size_t i = 0; i < coarse.depth.size(); ++i) {
    const float a = coarse.depth[i], b = r.frame->depth[i];
    EXPECT_LE(b, 3.0f);
    if (a > 0 && b > 0) {
      ++both;
      EXPECT_NEAR(a, b, 0.08) << "pixel " << i;  // the 2 x 2 block spans a little depth
    } else if ((a > 0) != (b > 0)) {
      ++mismatched_validity;  // only where the block straddles the 3 m limit
    }
  }
  EXPECT_GT(both, 1000);
  EXPECT_LT(mismatched_validity, both / 50);
}

TEST(CloudProjection, BadCloudsAreRejectedWithAReason) {
  std::vector<float> xyz(3 * 4 * 3, 1.0f);
  const RigidTransform level = optical_pose(0, 0, 1.1, 0.0);
  ProjectionOptions o;
  auto rejected = [&](CloudLayout c, const RigidTransform& T = optical_pose(0, 0, 1.1, 0.0)) {
    return project_cloud(c, T, o).rejected;
  };
  EXPECT_TRUE(project_cloud(layout_of(xyz, 4, 3), level, o).frame);
  EXPECT_NE(rejected(layout_of({}, 0, 0)).find("empty"), std::string::npos);
  o.max_points = 10;
  EXPECT_NE(rejected(layout_of(xyz, 4, 3)).find("oversized"), std::string::npos);
  o.max_points = 1000;
  CloudLayout no_z = layout_of(xyz, 4, 3);
  no_z.z_offset = -1;
  EXPECT_NE(rejected(no_z).find("no 'z' field"), std::string::npos);
  CloudLayout short_data = layout_of(xyz, 4, 3);
  short_data.data = short_data.data.first(20);
  EXPECT_NE(rejected(short_data).find("bytes"), std::string::npos);
  CloudLayout ints = layout_of(xyz, 4, 3);
  ints.y_type = 5;  // INT32
  EXPECT_NE(rejected(ints).find("FLOAT32"), std::string::npos);
  CloudLayout swapped = layout_of(xyz, 4, 3);
  swapped.big_endian = true;
  EXPECT_NE(rejected(swapped).find("byte order"), std::string::npos);
  const std::vector<float> nan(3 * 12, std::numeric_limits<float>::quiet_NaN());
  EXPECT_NE(rejected(layout_of(nan, 4, 3)).find("no finite point"), std::string::npos);
  EXPECT_NE(rejected(layout_of(xyz, 4, 3), optical_pose(0, 0, 1.1, 0.0, 60 * kDeg)).find("tilted"),
            std::string::npos);
  EXPECT_EQ(check_cloud_layout(layout_of(xyz, 4, 3), o), "");
}

TEST(CloudProjection, CloseReturnsKeepTheirDepthSoTheyNeverClearSpace) {
  // One point 0.1 m ahead (closer than min_range) on the optical axis: kept, not 0.
  std::vector<float> xyz{0.0f, 0.0f, 0.1f};
  const ProjectionResult r =
      project_cloud(layout_of(xyz, 1, 1), optical_pose(0, 0, 1.1, 0.0), ProjectionOptions{});
  ASSERT_TRUE(r.frame);
  const std::size_t centre = static_cast<std::size_t>(60) * 160 + 80;
  EXPECT_NEAR(r.frame->depth[centre], 0.1f, 1e-6);
}

TEST(CloudProjection, RangeSweepsRoundTripThroughTheSensorFrame) {
  // A lidar 0.35 m up at (1, 2) heading 0.5 rad: what the fake publishes, read back by the robot.
  const Pose2 at{1.0, 2.0, 0.5};
  const std::vector<Vec3> world{
      {2.0, 2.0, 0.3}, {0.5, 3.1, 0.05}, {1.0, 2.0, 1.2}, {9.0, 2.0, 0.3}};
  std::vector<float> xyz = points_in_sensor_frame(world, at, 0.35);
  xyz.insert(xyz.end(), 3, std::numeric_limits<float>::quiet_NaN());  // a beam without a return
  RigidTransform T =
      RigidTransform::from_quaternion(0, 0, std::sin(0.25), std::cos(0.25), {1.0, 2.0, 0.35});
  const RangeHits r = range_hits(layout_of(xyz, 5, 1), T, 5.0, 1000);
  ASSERT_EQ(r.rejected, "");
  ASSERT_EQ(r.hits.size(), 3u);  // the point 8 m away is beyond the range; NaN is none
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(r.hits[i].x, world[i].x, 1e-5);
    EXPECT_NEAR(r.hits[i].y, world[i].y, 1e-5);
    EXPECT_NEAR(r.hits[i].z, world[i].z, 1e-5);
  }
  EXPECT_TRUE(range_hits(layout_of({}, 0, 0), T, 5.0, 1000).hits.empty());  // no return at all
  EXPECT_EQ(range_hits(layout_of({}, 0, 0), T, 5.0, 1000).rejected, "");
  EXPECT_NE(range_hits(layout_of(xyz, 5, 1), T, 5.0, 2).rejected.find("oversized"),
            std::string::npos);
}

// ---- tracker + fake base ------------------------------------------------------------------

struct NoObstacles : sim::DiscCollider {
  bool collides(Point2, double) const override { return false; }
};
struct WallAtX : sim::DiscCollider {
  double x;
  explicit WallAtX(double wx) : x(wx) {}
  bool collides(Point2 c, double r) const override { return c.x + r > x; }
};

// A straight drive along +x with a task view looking +y at x = 1.5, then on to x = 2.5.
TimedTrajectory drive_with_task() {
  TimedTrajectory t;
  const double speed = 0.3;
  for (int k = 0; k <= 25; ++k) {
    const double x = 0.1 * k;
    const double yaw = k <= 15 ? (kPi / 2) * k / 15.0 : kPi / 2;
    t.points.push_back({x / speed, x, 0.0, yaw, k == 15 ? 0 : -1});
  }
  return t;
}

struct Drive {
  int frames_at_tasks = 0;
  double max_error_at_task = 0.0;
  double worst_yaw_at_task = 0.0;
  int steps = 0;
};

// Runs tracker and base together at 20 Hz until idle (or a step cap), taking a frame whenever the
// tracker asks for one.
Drive run(TrajectoryTracker& tr, FakeBase& base, int max_steps = 4000, bool apply_commands = true) {
  Drive d;
  const double dt = 0.05;
  double t = 0.0;
  for (; d.steps < max_steps && tr.active(); ++d.steps, t += dt) {
    const TrackerCommand c = tr.command(base.pose(), base.camera_yaw());
    if (apply_commands) {
      base.command(c.v, c.w, t);
      base.pan_command(c.pan);
    }
    base.step(dt, t);
    tr.advance_schedule(dt, base.pose(), base.camera_yaw(), t);
    if (tr.wants_task_frame() && t >= tr.arrived_at()) {
      const TrajectoryPoint& p = tr.trajectory().points[15];
      d.max_error_at_task =
          std::max(d.max_error_at_task, distance(base.pose().position(), {p.x, p.y}));
      d.worst_yaw_at_task =
          std::max(d.worst_yaw_at_task, std::abs(angle_diff(base.camera_yaw(), p.yaw)));
      tr.task_frame_taken();
      ++d.frames_at_tasks;
    }
  }
  return d;
}

TEST(TrajectoryTracker, PanCameraReachesTheTaskViewAlignedAndFinishes) {
  const NoObstacles free;
  FakeBase base({0, 0, 0}, free);
  TrackerOptions o;
  TrajectoryTracker tr(o);
  tr.follow(drive_with_task(), 0.0);
  const Drive d = run(tr, base);
  EXPECT_TRUE(tr.idle());
  EXPECT_EQ(d.frames_at_tasks, 1);
  EXPECT_EQ(tr.task_views_done(), 1);
  EXPECT_EQ(tr.task_views_skipped(), 0);
  EXPECT_LE(d.max_error_at_task, o.position_tolerance_m + 1e-9);
  EXPECT_LE(d.worst_yaw_at_task, o.yaw_tolerance + 1e-9);
  EXPECT_NEAR(base.pose().x, 2.5, 2 * o.position_tolerance_m);
  EXPECT_NEAR(base.pose().y, 0.0, 0.05);
  EXPECT_NEAR(base.pose().theta, 0.0, 0.2);  // the base drove straight; the pan unit turned
  EXPECT_NEAR(base.pan(), kPi / 2, 0.05);
  EXPECT_LT(d.steps * 0.05, 2.0 * drive_with_task().duration());
}

// A look (the loop's unseen_look_m) half a metre into a straight drive: the robot stands while
// the camera (the pan unit, or the base with a fixed camera) turns to the look's yaw, the frame
// taken there ends it, and the drive goes on to its end.
TEST(TrajectoryTracker, ALookStandsTurnsTheCameraAndGoesOnAfterItsFrame) {
  for (const bool pan : {true, false}) {
    const NoObstacles free;
    FakeBaseOptions bo;
    bo.pan = pan;
    FakeBase base({0, 0, 0}, free, bo);
    TrackerOptions o;
    o.camera = pan ? CameraMount::kPan : CameraMount::kFixed;
    TrajectoryTracker tr(o);
    TimedTrajectory t;
    for (int k = 0; k <= 20; ++k) t.points.push_back({0.1 * k / 0.3, 0.1 * k, 0.0, 0.0, -1});
    tr.follow(t, 0.0);
    const double dt = 0.05;
    double time = 0.0;
    bool looked = false, frame = false;
    double at_look = 0.0;
    for (int step = 0; step < 4000 && tr.active(); ++step, time += dt) {
      if (!looked && base.pose().x >= 0.5) {
        tr.look(kPi / 2, time);
        looked = true;
        at_look = base.pose().x;
      }
      const TrackerCommand c = tr.command(base.pose(), base.camera_yaw());
      base.command(c.v, c.w, time);
      base.pan_command(c.pan);
      base.step(dt, time);
      tr.advance_schedule(dt, base.pose(), base.camera_yaw(), time);
      if (tr.looking()) {
        EXPECT_LT(base.pose().x, at_look + 0.1) << pan;  // it stands (and brakes)
      }
      if (tr.wants_look_frame() && time >= tr.looked_at()) {
        EXPECT_LE(std::abs(angle_diff(base.camera_yaw(), kPi / 2)), o.yaw_tolerance + 1e-9) << pan;
        tr.look_frame_taken();
        frame = true;
      }
    }
    EXPECT_TRUE(looked && frame) << pan;
    EXPECT_TRUE(tr.idle()) << pan;
    EXPECT_NEAR(base.pose().x, 2.0, 2 * o.position_tolerance_m) << pan;
  }
}

TEST(TrajectoryTracker, FixedCameraTurnsTheBaseAtTheTaskView) {
  const NoObstacles free;
  FakeBaseOptions bo;
  bo.pan = false;
  FakeBase base({0, 0, 0}, free, bo);
  TrackerOptions o;
  o.camera = CameraMount::kFixed;
  TrajectoryTracker tr(o);
  tr.follow(drive_with_task(), 0.0);
  const Drive d = run(tr, base);
  EXPECT_TRUE(tr.idle());
  EXPECT_EQ(d.frames_at_tasks, 1);
  EXPECT_LE(d.max_error_at_task, o.position_tolerance_m + 1e-9);
  EXPECT_LE(d.worst_yaw_at_task, o.yaw_tolerance + 1e-9);
  EXPECT_DOUBLE_EQ(base.pan(), 0.0);
  EXPECT_NEAR(base.pose().x, 2.5, 2 * o.position_tolerance_m);
}

TEST(TrajectoryTracker, InitialTurnInPlaceTurnsTheCameraAllTheWayRound) {
  const NoObstacles free;
  FakeBase base({1, 1, 0.3}, free);
  TrajectoryTracker tr;
  tr.follow(turn_in_place({1, 1, 0.3}, kPi / 2), 0.0);
  double turned = 0.0, last = base.camera_yaw();
  for (int k = 0; k < 400 && tr.active(); ++k) {
    const TrackerCommand c = tr.command(base.pose(), base.camera_yaw());
    base.command(c.v, c.w, 0.05 * k);
    base.pan_command(c.pan);
    base.step(0.05, 0.05 * k);
    tr.advance_schedule(0.05, base.pose(), base.camera_yaw(), 0.05 * k);
    turned += angle_diff(base.camera_yaw(), last);
    last = base.camera_yaw();
  }
  EXPECT_TRUE(tr.idle());
  EXPECT_NEAR(turned, kTwoPi, 0.1);
  EXPECT_NEAR(distance(base.pose().position(), {1, 1}), 0.0, 1e-9);  // the base stood still
}

TEST(TrajectoryTracker, TheScheduleWaitsForARobotThatDoesNotMove) {
  const NoObstacles free;
  FakeBase base({0, 0, 0}, free);
  TrackerOptions o;
  TrajectoryTracker tr(o);
  tr.follow(drive_with_task(), 0.0);
  run(tr, base, 200, false);  // commands are ignored: the robot stays at the start
  const TrajectoryPoint carrot = tr.trajectory().at(tr.tau());
  EXPECT_LE(distance({carrot.x, carrot.y}, {0, 0}), o.max_lag_m + o.speed * 0.05 + 1e-9);
  EXPECT_TRUE(tr.active());
  // A task view whose yaw the camera never reaches (or whose frame never comes) is skipped after
  // the timeout instead of blocking the robot.
  TrajectoryTracker t2(o);
  TimedTrajectory one;
  one.points = {{0.0, 1.5, 0.0, 0.0, -1}, {1.0, 1.5, 0.0, 0.0, 0}};
  t2.follow(one, 0.0);
  for (int k = 0; k < 400 && t2.active(); ++k)
    t2.advance_schedule(0.05, {1.5, 0.0, 0.0}, 0.3, 0.05 * k);
  EXPECT_EQ(t2.task_views_skipped(), 1);
  EXPECT_TRUE(t2.idle());
}

TEST(TrajectoryTracker, MoveBaseModeHandsOutTaskViewsAsGoals) {
  TrackerOptions o;
  o.control = ControlMode::kMoveBase;
  TrajectoryTracker tr(o);
  tr.follow(drive_with_task(), 0.0);
  ASSERT_TRUE(tr.goal());
  EXPECT_EQ(tr.goal()->point, 15);
  EXPECT_NEAR(tr.goal()->pose.x, 1.5, 1e-12);
  EXPECT_NEAR(tr.goal()->pose.theta, kPi / 2, 1e-12);
  const TrackerCommand c = tr.command({0, 0, 0}, 0.0);
  EXPECT_EQ(c.v, 0.0);  // move_base drives
  EXPECT_NEAR(c.pan, kPi / 2, 1e-12);
  tr.advance_schedule(0.05, {1.45, 0.05, 0.0}, kPi / 2, 10.0);  // move_base got there
  tr.advance_schedule(0.05, {1.45, 0.05, 0.0}, kPi / 2, 10.05);
  EXPECT_TRUE(tr.wants_task_frame());
  tr.task_frame_taken();
  EXPECT_EQ(tr.goal()->point, 25);  // then the end of the path
  tr.advance_schedule(0.05, {2.5, 0.0, 0.0}, kPi / 2, 11.0);
  tr.advance_schedule(0.05, {2.5, 0.0, 0.0}, kPi / 2, 11.05);
  EXPECT_TRUE(tr.idle());
}

TEST(FakeBase, RefusesMovesIntoObstaclesAndCountsEachContactOnce) {
  const WallAtX wall(1.0);
  FakeBase base({0.5, 0.0, 0.0}, wall);
  int refused = 0;
  for (int k = 0; k < 100; ++k) {
    base.command(0.3, 0.0, 0.05 * k);
    refused += base.step(0.05, 0.05 * k);
  }
  EXPECT_LE(base.pose().x + 0.18, 1.0);
  EXPECT_GT(base.pose().x, 0.75);
  EXPECT_EQ(refused, 1);
  EXPECT_EQ(base.collisions(), 1);
  EXPECT_TRUE(base.bumper());
  base.command(-0.3, 0.0, 5.0);  // backing off releases the bumper
  base.step(0.05, 5.0);
  EXPECT_FALSE(base.bumper());
}

TEST(FakeBase, PanRateLimitAndCommandTimeout) {
  const NoObstacles free;
  FakeBaseOptions o;
  o.pan_rate = kPi / 2;
  FakeBase base({0, 0, 0}, free, o);
  base.pan_command(kPi / 2);
  base.step(0.5, 0.0);
  EXPECT_NEAR(base.pan(), kPi / 4, 1e-12);
  base.command(0.2, 0.0, 0.0);
  base.step(0.1, 0.1);
  EXPECT_NEAR(base.pose().x, 0.02, 1e-12);
  base.step(0.1, 1.0);  // 1 s after the last command: stands still
  EXPECT_NEAR(base.pose().x, 0.02, 1e-12);
  base.command(std::nan(""), 0.0, 1.0);  // a NaN command means stop
  base.step(0.1, 1.05);
  EXPECT_NEAR(base.pose().x, 0.02, 1e-12);
}

}  // namespace
}  // namespace omtscan::turtlebot
