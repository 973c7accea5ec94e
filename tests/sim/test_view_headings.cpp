// The views task source finds views from one frame whatever the frame's heading (issue 19 item
// 0: at diagonal headings every head used to go without a view).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/rng.hpp"
#include "robots/sim/depth_camera.hpp"
#include "robots/sim/mesh_builder.hpp"
#include "robots/sim/scene_spec.hpp"
#include "scanner/mapping/planning_maps.hpp"
#include "scanner/mapping/traversability.hpp"
#include "scanner/tasks/registries.hpp"
#include "scanner/tasks/view_search.hpp"

namespace omtscan {
namespace {

struct OneFrame {
  int views = 0;
  int reachable = 0;
  int traversable = 0;
};

// The maps after one noise-free frame at `pose` (with the robot's footprint when `footprint`).
ScanMaps one_frame(const sim::DepthCamera& camera, Pose2 pose, bool footprint,
                   MapOptions map_options = {}) {
  ScanMaps maps({}, map_options);
  Rng rng(1);
  sim::CaptureRequest r;
  r.pose = pose;
  r.robot = 0;
  r.rng = &rng;
  if (footprint) maps.mark_footprint(pose.position(), maps.options().robot_radius);
  maps.integrate(camera.capture(r).frame);
  return maps;
}

sim::DepthCamera noise_free_camera(const Scene& scene) {
  sim::DepthCameraOptions co;
  co.noise.enabled = false;
  return sim::DepthCamera(scene, co);
}

OneFrame views_after_one_frame(const sim::DepthCamera& camera, Pose2 pose) {
  ScanMaps maps = one_frame(camera, pose, true);
  const PlanningMaps pm = maps.planning_maps();
  TaskContext ctx;
  ctx.robots = {pose, pose, pose};  // as plan-once: three robots, a cap of 18 views
  ctx.threshold = 1.5;
  OneFrame out;
  out.views =
      static_cast<int>(task_source_registry().create("views")->extract(pm, ctx).tasks.size());
  const Grid2D<std::uint8_t> reach = reachable_cells(pm.floor, ctx.robots);
  for (std::size_t i = 0; i < reach.size(); ++i) {
    out.reachable += reach[i] != 0;
    out.traversable += pm.floor.traversable[i] != 0;
  }
  return out;
}

TEST(ViewHeadings, OneFrameGivesViewsAtEveryHeading) {
  const Scene scene = load_scene("builtin:empty_square");
  const sim::DepthCamera camera = noise_free_camera(scene);
  int fewest = 1 << 30, most = 0;
  std::string counts;
  for (int deg = 0; deg < 360; deg += 5) {
    const OneFrame f = views_after_one_frame(camera, {0.0, 0.0, deg * kPi / 180.0});
    SCOPED_TRACE("heading " + std::to_string(deg) + " deg");
    // The frame's free wedge is one piece the robot can drive into.
    EXPECT_GT(f.reachable, f.traversable / 2) << f.reachable << " of " << f.traversable;
    EXPECT_GE(f.views, 9);
    fewest = std::min(fewest, f.views);
    most = std::max(most, f.views);
    counts += std::to_string(f.views) + " ";
  }
  // The number of views does not depend on the heading beyond the grid's own anisotropy.
  EXPECT_GE(fewest, most / 2) << "views per heading (0, 5, ... 355 deg): " << counts;
  std::printf("views per heading (0, 5, ... 355 deg): %s\n", counts.c_str());
}

TEST(UnseenFloor, FreeFloorTheCameraSawOnlyAtScannerHeightIsUnseen) {
  const Scene scene = load_scene("builtin:empty_square");
  ScanMaps maps = one_frame(noise_free_camera(scene), {0.0, 0.0, 0.0}, false);
  const PlanningMaps pm = maps.planning_maps();
  const auto free = static_cast<std::uint8_t>(FloorState::kFree);
  // 0.7 m ahead the lowest rays pass above 0.5 m: free at scanner height, not seen below.
  ASSERT_EQ(pm.floor.floor.value_at({0.7, 0.0}, 0), free);
  EXPECT_EQ(pm.floor.unseen.value_at({0.7, 0.0}, 0), 1);
  // 2 m ahead the column is known from the floor up.
  ASSERT_EQ(pm.floor.floor.value_at({2.0, 0.0}, 0), free);
  EXPECT_EQ(pm.floor.unseen.value_at({2.0, 0.0}, 0), 0);
  // Cells that are not free are never flagged.
  EXPECT_EQ(pm.floor.unseen.value_at({-1.0, 0.0}, 0), 0);
}

TEST(UnseenFloor, RoutesKeepOffUnseenCellsNearATableTop) {
  // A table top 0.70-0.74 m up, 1.2-1.8 m ahead, no legs: the frame sees its front edge; the
  // floor just in front of it is free at scanner height but unseen below, and nothing below
  // seen_min marks the top's cells: an overhang.
  Scene scene = load_scene("builtin:empty_square");
  append_box(scene.mesh, {1.2, -0.3, 0.70}, {1.8, 0.3, 0.74}, SurfaceLabel::kFurniture);
  const sim::DepthCamera camera = noise_free_camera(scene);
  const auto traversable_at = [&](double reach, Point2 p) {
    MapOptions mo;
    mo.overhang_reach = reach;
    ScanMaps maps = one_frame(camera, {0.0, 0.0, 0.0}, true, mo);
    const PlanningMaps pm = maps.planning_maps();
    EXPECT_EQ(pm.floor.unseen.value_at({0.8, 0.0}, 0), 1);
    const auto& near = pm.floor.near_overhang.data();
    EXPECT_EQ(std::count(near.begin(), near.end(), 1) > 0, reach > 0.0);
    return static_cast<int>(pm.floor.traversable.value_at(p, 0));
  };
  // 0.8 m ahead, 0.4 m before the top: plain floor by the lidar's word; with the rule a cell
  // routes avoid (a high cost) and no view stands on, but still open (what lies behind stays
  // reachable).
  const int plain = traversable_at(0.0, {0.8, 0.0});
  EXPECT_GE(plain, 1);
  EXPECT_GT(traversable_at(0.5, {0.8, 0.0}), 10 * plain);
  // Far beside the top the rule changes nothing; the robot's own footprint stays cheap.
  EXPECT_EQ(traversable_at(0.0, {0.8, 1.5}), traversable_at(0.5, {0.8, 1.5}));
  EXPECT_EQ(traversable_at(0.5, {0.0, 0.0}), traversable_at(0.0, {0.0, 0.0}));
}

}  // namespace
}  // namespace omtscan
