// The blind-spot rule (issue 18, item 4) on builtin:table_pass: a wall desk's top overhangs the
// corridor just round a corner, above the low lidar and below the camera's view from up close.
// A robot that drives wherever the lidar found the floor free runs into it; with physical robots
// (unseen floor is not driven through, the camera looks ahead where the route enters it, and the
// camera's frames re-check the route) the same scan passes beside it.
#include <gtest/gtest.h>

#include "run/episode.hpp"
#include "run/run_spec.hpp"
#include "scanner/loop/run_config.hpp"

namespace omtscan {
namespace {

EpisodeReport scan_table_pass(int robots, bool physical, std::uint64_t seed) {
  RunSpec spec{
      "full",
      "builtin:table_pass",
      robots,
      seed,
      {"loop.max_intervals=60", physical ? "robots.physical=true" : "robots.physical=false"},
      {}};
  const ResolvedConfig cfg = resolve_run_config(spec, run_config_schema(), {OMTSCAN_CONFIG_DIR});
  EpisodeOptions opt;
  opt.scene = spec.scene;
  opt.method = spec.method;
  opt.progress = false;
  return run_episode(cfg, opt);
}

TEST(BlindSpot, PhysicalRobotsPassBesideTheTopAndScanTheFarRoom) {
  for (const int robots : {1, 3}) {
    const EpisodeReport r = scan_table_pass(robots, true, 1);
    EXPECT_EQ(r.metrics.collisions, 0) << robots << " robots";
    EXPECT_EQ(r.metrics.robot_contacts, 0) << robots << " robots";
    EXPECT_EQ(r.result.termination, Termination::kNoTaskAboveThreshold) << robots << " robots";
    EXPECT_GT(r.metrics.completeness_pct, 60.0) << robots << " robots";
  }
}

}  // namespace
}  // namespace omtscan
