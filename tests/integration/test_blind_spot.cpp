// The blind-spot rules (issue 18, item 4; issue 19): physical robots do not drive into table tops
// the low lidar cannot see. On builtin:table_pass a wall desk's top overhangs the only corridor
// just round a corner; on turtlebot3_house (a real Gazebo world) a counter top stands beside a
// doorway, and with the overhang rule off (maps.overhang_reach 0) a robot that had just replanned
// beside it drove into it (no_lloyd, 6 robots, seed 1).
#include <gtest/gtest.h>

#include <algorithm>

#include "run/episode.hpp"
#include "run/run_spec.hpp"
#include "scanner/loop/run_config.hpp"
#include "tests/support/shared_data.hpp"

namespace omtscan {
namespace {

EpisodeReport scan(const std::string& method, const std::string& scene, int robots,
                   std::vector<std::string> overrides, std::uint64_t seed) {
  overrides.push_back("loop.max_intervals=80");
  RunSpec spec{method, scene, robots, seed, std::move(overrides), {}};
  const ResolvedConfig cfg = resolve_run_config(spec, run_config_schema(), {OMTSCAN_CONFIG_DIR});
  EpisodeOptions opt;
  opt.scene = spec.scene;
  opt.method = spec.method;
  opt.progress = false;
  return run_episode(cfg, opt);
}

// The house cases below are particular scans, found by search: this keeps the smoothing they were
// found with (Ipopt on every path; the default since session 18 runs it only where the cholmod
// warm start left work, which moves these scans elsewhere).
std::vector<std::string> found_with(std::vector<std::string> overrides) {
  overrides.push_back("smoothing.polish=always");
  return overrides;
}

std::string house_world() {
  return (test::shared_data_dir() / "worlds/turtlebot3/worlds/turtlebot3_house.world").string();
}

TEST(BlindSpot, PhysicalRobotsPassBesideTheTopAndScanTheFarRoom) {
  for (const int robots : {1, 3}) {
    const EpisodeReport r = scan("full", "builtin:table_pass", robots, {"robots.physical=true"}, 1);
    EXPECT_EQ(r.metrics.collisions, 0) << robots << " robots";
    EXPECT_EQ(r.metrics.robot_contacts, 0) << robots << " robots";
    EXPECT_EQ(r.result.termination, Termination::kNoTaskAboveThreshold) << robots << " robots";
    // Some robot drove past the desk into room B (y > 6).
    double farthest = 0.0;
    for (const PathSample& p : r.result.driven) farthest = std::max(farthest, p.y);
    EXPECT_GT(farthest, 6.5) << robots << " robots";
    EXPECT_GT(r.metrics.completeness_pct, 60.0) << robots << " robots";
  }
}

TEST(BlindSpot, OnARealHouseTheOverhangRuleKeepsRobotsOffACounterTop) {
  OMTSCAN_REQUIRE_SHARED_DATA("worlds/turtlebot3/worlds/turtlebot3_house.world");
  const std::string house = house_world();
  const EpisodeReport with = scan("no_lloyd", house, 6, found_with({"robots.physical=true"}), 1);
  EXPECT_EQ(with.metrics.collisions, 0);
  EXPECT_EQ(with.metrics.robot_contacts, 0);
  EXPECT_EQ(with.result.termination, Termination::kNoTaskAboveThreshold);
  // The control: without the rule (and without the look before unseen floor and the cell reach
  // of camera voxels, which also keep this robot off the counter) the same run collides. If a
  // change elsewhere makes this pass without the rules, the case no longer exercises them; find
  // another.
  const EpisodeReport without =
      scan("no_lloyd", house, 6,
           found_with({"robots.physical=true", "maps.overhang_reach=0", "loop.unseen_look_m=0",
                       "loop.voxel_cell_reach=false"}),
           1);
  EXPECT_GE(without.metrics.collisions, 1);
}

// Floor beside a robot's way that its camera never looked at at every height (it was turned to
// a task view while the route passed a counter edge 0.92-0.98 m up, and the floor below had been
// seen free). With loop.unseen_look_m the robot stops 1.5 m before such floor and looks; without,
// the same run drives into the counter (full, 6 robots, seed 3, termination threshold 3 m^2: one
// of 24 turtlebot3_house runs with the look off that collided). If a change elsewhere makes the
// control pass, search again (3 and 6 robots, seeds 1-6, thresholds 1.5 and 3, the look off).
// Since the cell reach of camera voxels (below) the control needs it off too: with it on, 36
// runs of that search with the look off (and 12 with the overhang rule off as well) had no
// collision.
TEST(BlindSpot, ARobotLooksAtFloorAheadItsCameraNeverSawAndMissesTheCounter) {
  OMTSCAN_REQUIRE_SHARED_DATA("worlds/turtlebot3/worlds/turtlebot3_house.world");
  const std::string house = house_world();
  const std::vector<std::string> base =
      found_with({"robots.physical=true", "loop.termination_threshold=3.0"});
  const EpisodeReport with = scan("full", house, 6, base, 3);
  EXPECT_EQ(with.metrics.collisions, 0);
  EXPECT_EQ(with.metrics.robot_contacts, 0);
  EXPECT_GE(with.metrics.unseen_looks, 1);
  EXPECT_EQ(with.result.termination, Termination::kNoTaskAboveThreshold);
  std::vector<std::string> off = base;
  off.push_back("loop.unseen_look_m=0");
  off.push_back("loop.voxel_cell_reach=false");
  const EpisodeReport without = scan("full", house, 6, off, 3);
  EXPECT_GE(without.metrics.collisions, 1);  // the control
  EXPECT_EQ(without.metrics.unseen_looks, 0);
}

// A counter top seen late: the robot turned towards it 0.4 m away, the frame marked its edge cell
// (centre 0.22 m from the route, the edge itself 0.18 m: the disc's radius) and the path went on,
// since the cell's centre was farther than the radius. loop.voxel_cell_reach stops a path within
// the radius plus half the cell's diagonal of a fresh camera voxel, the clearance the route keeps
// from cell centres. The case: full, 6 robots, seed 1, assignment.strategy time (the one
// collision in 96 runs of four sweeps of turtlebot3_house and three other scenes, session 16).
TEST(BlindSpot, ACounterEdgeSeenLateStopsTheRobotWhereTheDiscCouldTouchItsCell) {
  OMTSCAN_REQUIRE_SHARED_DATA("worlds/turtlebot3/worlds/turtlebot3_house.world");
  const std::string house = house_world();
  const std::vector<std::string> base =
      found_with({"robots.physical=true", "assignment.strategy=time"});
  const EpisodeReport with = scan("full", house, 6, base, 1);
  EXPECT_EQ(with.metrics.collisions, 0);
  EXPECT_EQ(with.metrics.robot_contacts, 0);
  EXPECT_GE(with.metrics.blocked_replans, 1);
  EXPECT_EQ(with.result.termination, Termination::kNoTaskAboveThreshold);
  std::vector<std::string> off = base;
  off.push_back("loop.voxel_cell_reach=false");
  const EpisodeReport without = scan("full", house, 6, off, 1);
  EXPECT_GE(without.metrics.collisions, 1);  // the control
}

}  // namespace
}  // namespace omtscan
