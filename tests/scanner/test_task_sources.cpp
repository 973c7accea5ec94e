// Task sources: the contract every registered back-end keeps, task views into an unseen room,
// frontier points, known-scene coverage, importance and the termination test.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <tuple>

#include "core/error.hpp"
#include "core/near_points.hpp"
#include "robots/sim/depth_camera.hpp"
#include "robots/sim/scene_builtin.hpp"
#include "scanner/mapping/planning_maps.hpp"
#include "scanner/mapping/voxel_raycast.hpp"
#include "scanner/tasks/importance.hpp"
#include "scanner/tasks/registries.hpp"
#include "scanner/tasks/task_sources.hpp"
#include "scanner/tasks/termination.hpp"
#include "scanner/tasks/view_search.hpp"
#include "tests/scanner/synthetic_scene.hpp"

namespace omtscan {
namespace {

using test::BoxWorld;

// Room A [0, 5] x [0, 5] and room B [5.1, 10] x [0, 5], a door y in [2, 3] in the wall between.
BoxWorld two_rooms() {
  BoxWorld w;
  w.add_room(-0.05, -0.05, 10.05, 5.05);
  w.boxes.push_back({{5.05, -0.05, 0.0}, {5.15, 2.0, 2.6}});
  w.boxes.push_back({{5.05, 3.0, 0.0}, {5.15, 5.05, 2.6}});
  return w;
}

void scan_from(ScanMaps& maps, const BoxWorld& world, std::initializer_list<Point2> spots) {
  for (const Point2& s : spots) {
    maps.mark_footprint(s, 0.18);
    for (const Pose2& p : test::turn_in_place(s, 8, 0.1)) maps.integrate(world.render(p));
  }
}

class TwoRooms : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const BoxWorld world = two_rooms();
    room_a = std::make_unique<ScanMaps>();
    scan_from(*room_a, world, {{1.2, 1.2}, {1.2, 3.8}, {3.8, 1.2}, {3.8, 3.8}, {2.5, 2.5}});
    both = std::make_unique<ScanMaps>();
    scan_from(*both, world,
              {{1.2, 1.2},
               {1.2, 3.8},
               {3.8, 1.2},
               {3.8, 3.8},
               {2.5, 2.5},
               {6.3, 1.2},
               {6.3, 3.8},
               {8.8, 1.2},
               {8.8, 3.8},
               {7.5, 2.5}});
  }
  static void TearDownTestSuite() {
    room_a.reset();
    both.reset();
  }
  static std::unique_ptr<ScanMaps> room_a, both;
  TaskContext context() const {
    TaskContext c;
    c.robots = {{2.5, 2.5, 0.0}};
    return c;
  }
};
std::unique_ptr<ScanMaps> TwoRooms::room_a, TwoRooms::both;

TEST_F(TwoRooms, TaskViewsPointIntoTheUnseenRoom) {
  const PlanningMaps maps = room_a->planning_maps();
  auto source = task_source_registry().create("views");
  const TaskSet set = source->extract(maps, context());
  ASSERT_TRUE(set.summary.usable()) << set.summary.brief();
  ASSERT_FALSE(set.tasks.empty());
  EXPECT_LE(set.tasks.size(), 6u);  // kappa * R
  int into_b = 0;
  std::string listing;
  for (const TaskView& t : set.tasks) {
    listing += fmt::format(
        "\n  view ({:.2f}, {:.2f}, {:.0f} deg) target ({:.2f}, {:.2f}, {:.2f}) importance {:.2f} "
        "validness {:.2f}",
        t.view.x, t.view.y, t.view.theta * 180 / kPi, t.target.x, t.target.y, t.target.z,
        t.importance, t.validness);
    // Into room B: the target lies beyond the dividing wall, inside the view's frustum.
    if (t.target.x > 5.15 && in_frustum(t.view, maps.options, t.target, 3.0)) ++into_b;
  }
  // Room A is scanned everywhere at scanner height, so the highest-priority heads lie in B.
  EXPECT_GE(into_b, 4) << listing;
  EXPECT_GT(set.tasks.front().target.x, 5.15) << listing;
}

TEST_F(TwoRooms, FrontierPointsFaceTheUnseenRoom) {
  const PlanningMaps maps = room_a->planning_maps();
  const TaskSet set = task_source_registry().create("frontier_points")->extract(maps, context());
  ASSERT_FALSE(set.tasks.empty()) << set.summary.brief();
  bool door = false;
  for (const TaskView& t : set.tasks) {
    door = door || (distance(t.view.position(), {5.1, 2.5}) < 2.0 && std::cos(t.view.theta) > 0.5);
  }
  EXPECT_TRUE(door);
  // Goals are about `spacing` apart at least.
  for (std::size_t i = 0; i < set.tasks.size(); ++i)
    for (std::size_t j = i + 1; j < set.tasks.size(); ++j)
      EXPECT_GT(distance(set.tasks[i].target.x == 0
                             ? Point2{}
                             : Point2{set.tasks[i].target.x, set.tasks[i].target.y},
                         Point2{set.tasks[j].target.x, set.tasks[j].target.y}),
                0.25);
}

// A task source by name; known_scene is given the complete scene's maps when it is created.
std::unique_ptr<TaskSource> make_source(const std::string& name,
                                        std::shared_ptr<const PlanningMaps> reference) {
  if (name == "known_scene")
    return make_known_scene_task_source(resolve_params(known_scene_task_source_info(), {}),
                                        std::move(reference));
  if (name == "oracle") {
    // The oracle's views come from the ground truth (run/oracle.hpp); here: every view the
    // known-scene search finds on the complete scan.
    TaskContext all;
    all.robots = {{1.0, 1.0, 0.0}};
    all.threshold = -1.0;
    auto views = std::make_shared<std::vector<TaskView>>(
        make_source("known_scene", reference)->extract(*reference, all).tasks);
    return make_oracle_task_source(resolve_params(oracle_task_source_info(), {}), std::move(views));
  }
  return task_source_registry().create(name);
}

TEST_F(TwoRooms, KnownSceneViewsCoverTheReferenceSurfaces) {
  const auto reference = std::make_shared<const PlanningMaps>(both->planning_maps());
  const PlanningMaps& ref = *reference;
  const PlanningMaps now = room_a->planning_maps();
  TaskContext c = context();
  auto source = make_source("known_scene", reference);
  const TaskSet first = source->extract(now, c);
  ASSERT_FALSE(first.tasks.empty());
  // All surfaces of the reference band are seen, unoccluded, by some cached view (the task list
  // only holds those still worth it, so rebuild the full list with a zero threshold).
  TaskContext all = c;
  all.threshold = -1.0;
  const TaskSet every = source->extract(now, all);
  const std::vector<SeedVoxel> seeds = surface_seeds(*ref.state, 0.1, 1.5);
  ASSERT_GT(seeds.size(), 1000u);
  std::size_t covered = 0;
  for (const SeedVoxel& s : seeds) {
    const Vec3 p = ref.state->occupancy().center_of(s.voxel);
    for (const TaskView& t : every.tasks) {
      if (in_frustum(t.view, ref.options, p, ref.options.d_max) &&
          voxel_visible(ref.state->occupancy(), {t.view.x, t.view.y, ref.options.scanner_height},
                        s.voxel)) {
        ++covered;
        break;
      }
    }
  }
  EXPECT_GT(static_cast<double>(covered) / seeds.size(), 0.95) << covered << " of " << seeds.size();
  // Against the complete scan itself, little is left to gain.
  const TaskSet done = source->extract(ref, c);
  EXPECT_LT(done.tasks.size(), first.tasks.size());
  // As the registry makes it, without the complete scene, it refuses to guess.
  EXPECT_THROW(task_source_registry().create("known_scene")->extract(now, c), InvalidArgument);
}

// rescore: ground_truth. The ground truth here: the complete scan's surface points, 0.01 m^2
// each. View 0 was chosen for room A's points, which the scan of room A covers (nothing left to
// add: dropped); view 1 for room B's, which it does not (kept, with their area as importance).
// Once the target area is covered, nothing is left and the scan ends.
TEST_F(TwoRooms, TheGroundTruthOracleDropsCoveredViewsAndStopsAtItsTarget) {
  std::vector<Vec3> done;
  for (const SurfacePoint& p : room_a->state().tsdf().surface_points()) done.push_back(p.position);
  auto truth = std::make_shared<OracleTruth>();
  truth->view_samples.resize(2);
  for (const SurfacePoint& p : both->state().tsdf().surface_points()) {
    truth->samples.push_back(p.position);
    truth->areas.push_back(0.01);
  }
  const std::vector<char> in_a = has_point_within(truth->samples, done, truth->inlier_distance);
  for (std::uint32_t i = 0; i < in_a.size(); ++i) truth->view_samples[in_a[i] ? 0 : 1].push_back(i);
  ASSERT_GT(truth->view_samples[0].size(), 200u);
  ASSERT_GT(truth->view_samples[1].size(), 200u);
  const double room_b_area = 0.01 * static_cast<double>(truth->view_samples[1].size());
  auto views = std::make_shared<const std::vector<TaskView>>(
      std::vector<TaskView>{{{2.5, 2.5, 0.0}, 0.0}, {{7.5, 2.5, kPi}, 0.0}});
  ParamSet params = resolve_params(oracle_task_source_info(), {});
  params.set("rescore", std::string("ground_truth"));
  const PlanningMaps now = room_a->planning_maps();

  truth->target_area = 0.01 * static_cast<double>(truth->samples.size());
  const TaskSet left = make_oracle_task_source(params, views, truth)->extract(now, context());
  ASSERT_EQ(left.tasks.size(), 1u);
  EXPECT_EQ(left.tasks[0].view.x, 7.5);
  EXPECT_NEAR(left.tasks[0].importance, room_b_area, 1e-9);
  EXPECT_EQ(left.dropped_low_importance, 1);

  truth->target_area = 0.5 * 0.01 * static_cast<double>(truth->view_samples[0].size());
  const TaskSet reached = make_oracle_task_source(params, views, truth)->extract(now, context());
  EXPECT_TRUE(reached.tasks.empty());
  EXPECT_EQ(reached.summary.status, SolveStatus::kNoSolution);

  EXPECT_THROW(make_oracle_task_source(params, views)->extract(now, context()), InvalidArgument);
}

// The contract every registered task source keeps.
class TaskSourceContract : public TwoRooms, public ::testing::WithParamInterface<std::string> {};

TEST_P(TaskSourceContract, TasksAreReachableWorthItAndDeterministic) {
  const auto reference = std::make_shared<const PlanningMaps>(both->planning_maps());
  const PlanningMaps& ref = *reference;
  const PlanningMaps maps = room_a->planning_maps();
  TaskContext c = context();
  const TaskSet a = make_source(GetParam(), reference)->extract(maps, c);
  const TaskSet b = make_source(GetParam(), reference)->extract(maps, c);
  EXPECT_EQ(a.summary.usable(), !a.tasks.empty()) << a.summary.brief();
  EXPECT_EQ(a.summary.backend, GetParam());
  ASSERT_FALSE(a.tasks.empty()) << a.summary.brief();
  // The sources that know the scene navigate on it.
  const bool known = GetParam() == "known_scene" || GetParam() == "oracle";
  const Traversability2D& floor = known ? ref.floor : maps.floor;
  const Grid2D<std::uint8_t> reach = reachable_cells(floor, c.robots);
  ASSERT_EQ(a.tasks.size(), b.tasks.size());
  for (std::size_t i = 0; i < a.tasks.size(); ++i) {
    const TaskView& t = a.tasks[i];
    EXPECT_GT(t.importance, c.threshold);
    EXPECT_TRUE(std::isfinite(t.view.theta));
    const Cell cell = floor.geometry().world_to_cell(t.view.position());
    ASSERT_TRUE(floor.geometry().in_bounds(cell));
    EXPECT_TRUE(floor.traversable[cell]) << GetParam() << " task " << i;
    EXPECT_TRUE(reach[cell]) << GetParam() << " task " << i;
    EXPECT_EQ(t.view, b.tasks[i].view);
    EXPECT_DOUBLE_EQ(t.importance, b.tasks[i].importance);
  }
  const TerminationCheck check = termination_test(a.tasks, floor, c.robots, c.threshold);
  EXPECT_FALSE(check.terminate);
  EXPECT_EQ(check.reachable_tasks, static_cast<int>(a.tasks.size()));
}

INSTANTIATE_TEST_SUITE_P(Registered, TaskSourceContract,
                         ::testing::ValuesIn(task_source_registry().names()),
                         [](const auto& info) { return info.param; });

TEST(TaskSourceRegistry, DeclaresTheDesignParameters) {
  const FamilyInfo& f = task_source_registry().info();
  const BackendInfo* views = f.find("views");
  ASSERT_NE(views, nullptr);
  ASSERT_NE(views->find("kappa"), nullptr);
  EXPECT_EQ(std::get<std::int64_t>(views->find("kappa")->default_value), 6);
  EXPECT_DOUBLE_EQ(std::get<double>(views->find("clearance_factor")->default_value), 1.5);
  EXPECT_NE(f.find("frontier_points"), nullptr);
  EXPECT_NE(f.find("known_scene"), nullptr);
  EXPECT_THROW(task_source_registry().create("nope"), UnknownNameError);
}

TEST(Importance, NothingOutsideTheScanRegionCounts) {
  BoxWorld world;
  world.boxes.push_back({{2.05, -4.0, 0.0}, {2.25, 4.0, 2.6}});
  ScanState state;
  state.integrate(world.render({0.0, 0.0, kPi}));  // the wall behind the view is never seen
  MapOptions o;
  const Pose2 view{0.0, 0.0, 0.0};
  const ImportanceResult everywhere = view_importance(state, o, view);
  o.region = std::array<double, 4>{-5.0, -5.0, 1.0, 5.0};  // the view looks out of it at x = 1
  const ImportanceResult fenced = view_importance(state, o, view);
  EXPECT_GT(everywhere.importance, 1.0);
  EXPECT_LT(fenced.importance, 0.5 * everywhere.importance);
  EXPECT_EQ(fenced.surface_voxels, 0);
  o.region = std::array<double, 4>{-5.0, -5.0, 5.0, 5.0};  // the whole view inside: no change
  EXPECT_DOUBLE_EQ(view_importance(state, o, view).importance, everywhere.importance);
}

TEST(Importance, CountsUnknownFullyAndScannedSurfacesByWeight) {
  BoxWorld world;
  world.boxes.push_back({{2.05, -4.0, 0.0}, {2.25, 4.0, 2.6}});
  ScanState state;
  const MapOptions o;
  const Pose2 view{0.0, 0.0, 0.0};
  const double unseen = view_importance(state, o, view).importance;
  // Nothing known: every ray's first voxel in the band is unknown; in m^2 of voxel faces.
  EXPECT_GT(unseen, 1.5);
  state.integrate(world.render(view));
  const ImportanceResult once = view_importance(state, o, view);
  EXPECT_LT(once.importance, unseen);
  EXPECT_GT(once.surface_voxels, 100);
  state.integrate(world.render(view));
  const ImportanceResult twice = view_importance(state, o, view);
  // W = 1 -> 1/2 - 1/3; W = 2 -> 1/3 - 1/4 per wall voxel: gains shrink with every scan.
  EXPECT_LT(twice.importance, once.importance);
  EXPECT_DOUBLE_EQ(voxel_uncertainty(VoxelState::kUnknown, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(voxel_uncertainty(VoxelState::kFree, 5.0), 0.0);
  EXPECT_DOUBLE_EQ(voxel_uncertainty(VoxelState::kOccupied, 3.0), 0.25);
}

// A view into open space (nothing within range) is spent once taken: the estimate must not count
// what the fusion of that very frame cannot observe. It once counted the voxel at the end of each
// no-return ray, which the fusion leaves unknown (as octomap does), so such a view stayed above
// the threshold and a robot standing on it was sent back to it every interval (and the voxels just
// before it, which the fusion's one ray per end voxel can miss).
TEST(Importance, AViewIntoOpenSpaceIsSpentOnceTaken) {
  BoxWorld world;  // nothing at all: every pixel is a no-return
  const MapOptions o;
  for (const Pose2& view :
       {Pose2{0.0, 0.0, 0.0}, Pose2{0.31, -0.17, 0.7}, Pose2{1.05, 2.22, -1.48}}) {
    ScanState state;
    const double before = view_importance(state, o, view).importance;
    state.integrate(world.render(view));
    const ImportanceResult after = view_importance(state, o, view);
    EXPECT_GT(before, 1.5) << view.x << " " << view.y;
    EXPECT_LT(after.importance, 0.01 * before)
        << view.x << " " << view.y << ": " << after.unknown_voxels << " unknown voxels left";
  }
}

// The optimised traversal of view_importance against a plain reference on walk_voxels.
double reference_importance(const ScanState& state, const MapOptions& maps, const Pose2& view,
                            int stride) {
  const OccupancyMap& occ = state.occupancy();
  const CameraModel& cam = maps.camera;
  const Vec3 origin{view.x, view.y, maps.scanner_height};
  const VoxelIndex start = occ.index_of(origin);
  std::map<std::tuple<int, int, int>, double> gains;
  DepthFrame f;
  f.camera = cam;
  f.yaw = view.theta;
  for (int v = stride / 2; v < cam.sim_height(); v += stride)
    for (int u = stride / 2; u < cam.sim_width(); u += stride) {
      const Vec3 r = f.ray(u, v);
      const double rn = r.norm();
      walk_voxels(origin, r / rn, maps.max_range * rn, occ.resolution(),
                  [&](const VoxelIndex& x, double t) {
                    if (x == start) return true;
                    const VoxelState st = occ.state(x);
                    if (st == VoxelState::kFree) return true;
                    // Unknown voxels entered within a voxel diagonal of the end: never cleared.
                    if (st == VoxelState::kUnknown &&
                        t > maps.max_range * rn - std::sqrt(3.0) * occ.resolution())
                      return false;
                    const bool counted = t >= maps.min_range * rn && x.z >= 1 && x.z <= 14;
                    if (st == VoxelState::kUnknown) {
                      if (counted) gains[{x.x, x.y, x.z}] = 1.0;
                      return true;
                    }
                    if (counted) {
                      const double W = state.surface_weight(x);
                      gains[{x.x, x.y, x.z}] = 1.0 / (1.0 + W) - 1.0 / (2.0 + W);
                    }
                    return false;
                  });
    }
  double sum = 0.0;
  for (const auto& [k, g] : gains) sum += g;
  return sum * occ.resolution() * occ.resolution();
}

TEST_F(TwoRooms, ImportanceMatchesAReferenceTraversal) {
  const ScanState& state = room_a->state();
  const MapOptions o;
  for (const Pose2& p : {Pose2{2.5, 2.5, 0.0}, Pose2{4.0, 2.4, 0.1}, Pose2{1.3, 1.1, 2.2},
                         Pose2{3.3, 4.1, -1.0}, Pose2{4.6, 2.6, 0.05}}) {
    const double fast = view_importance(state, o, p).importance;
    const double ref = reference_importance(state, o, p, 5);
    EXPECT_NEAR(fast, ref, 0.01 * ref + 1e-9) << p.x << " " << p.y << " " << p.theta;
    EXPECT_GT(ref, 0.0);
  }
}

// After the whole empty_square is scanned, no view is worth more than the threshold; before,
// some are.
TEST(Termination, EmptySquareScannedFromAFewPoses) {
  const Scene scene = builtin_scene("empty_square");
  sim::DepthCameraOptions co;
  co.noise.enabled = false;
  const sim::DepthCamera camera(scene, co);
  // Termination is about the maps, not how they were kept up to date: fuse into a ScanState and
  // rebuild the validness map at the two checks.
  ScanState state;
  const MapOptions options;
  ValidnessMap validness(options);
  auto capture = [&](Pose2 p) {
    sim::CaptureRequest r;
    r.pose = p;
    state.mark_footprint(p.position(), 0.18);
    state.integrate(camera.capture(r).frame);
  };
  TaskContext c;
  c.robots = {{0.0, 0.0, 0.0}};
  auto views = task_source_registry().create("views");
  capture({0.0, 0.0, 0.0});
  {
    validness.rebuild(state);
    const PlanningMaps m = PlanningMaps::build(state, validness, options);
    const TaskSet before = views->extract(m, c);
    EXPECT_FALSE(before.tasks.empty()) << before.summary.brief();
    EXPECT_FALSE(termination_test(before.tasks, m.floor, c.robots).terminate);
  }
  for (double x = -4.5; x <= 4.6; x += 1.5)
    for (double y = -4.5; y <= 4.6; y += 1.5)
      for (const Pose2& p : test::turn_in_place({x, y}, 7, 0.3 * (x + y))) capture(p);
  validness.rebuild(state);
  const PlanningMaps m = PlanningMaps::build(state, validness, options);
  const TaskSet after = views->extract(m, c);
  EXPECT_TRUE(after.tasks.empty()) << after.summary.brief();
  EXPECT_EQ(after.summary.status, SolveStatus::kNoSolution);
  EXPECT_TRUE(termination_test(after.tasks, m.floor, c.robots).terminate);
  // Not just the extracted heads: no clear pose in the room is worth a view.
  double best = 0.0;
  for (double x = -5.5; x <= 5.6; x += 0.5)
    for (double y = -5.5; y <= 5.6; y += 0.5)
      for (int k = 0; k < 8; ++k) {
        if (!m.floor.clear(m.floor.geometry().world_to_cell({x, y}), 0.27)) continue;
        best = std::max(best, view_importance(*m.state, m.options, {x, y, k * kPi / 4}).importance);
      }
  EXPECT_LE(best, 1.5);
}

}  // namespace
}  // namespace omtscan
