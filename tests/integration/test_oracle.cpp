// The coverage oracle (run/oracle.hpp, method `oracle`): its set cover against exhaustive search on
// a tiny scene's own candidate views, and one drive through its views with the whole loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "formulations/coverage/set_cover.hpp"
#include "run/episode.hpp"
#include "run/oracle.hpp"
#include "run/run_spec.hpp"
#include "scanner/loop/run_config.hpp"

namespace omtscan {
namespace {

std::vector<std::filesystem::path> presets() {
  return {std::filesystem::path(OMTSCAN_CONFIG_DIR)};
}

ResolvedConfig config(const std::string& scene, int robots, std::vector<std::string> sets = {}) {
  const RunSpec spec{"oracle", scene, robots, 1, std::move(sets), {}};
  return resolve_run_config(spec, run_config_schema(), presets());
}

TEST(Oracle, GreedyCoverOfATinySceneAgainstExhaustiveSearch) {
  const ResolvedConfig cfg = config("builtin:empty_square", 2);
  const EpisodeWorld world = load_episode_world(cfg, "builtin:empty_square", true);
  sim::DepthCameraOptions clean = world.camera;
  clean.noise.enabled = false;
  const sim::DepthCamera camera(world.caster, world.scene.floor_z, clean);
  OracleOptions o;
  o.spacing = 1.0;
  o.yaws = 4;
  o.target_pct = 100.0;  // as much as the candidates can cover
  const OracleCandidates c = oracle_candidates(world.scannable, camera, world.reach.centres, o);
  ASSERT_GT(c.views.size(), 8u);
  // What a candidate validly scans lies within [d_min, d_max] of it (plus the inlier distance),
  // and what it validly scans the metric counts too.
  std::size_t scanning = 0;
  for (std::size_t v = 0; v < c.views.size(); ++v) {
    scanning += c.problem.sets[v].empty() ? 0 : 1;
    EXPECT_TRUE(std::includes(c.seen[v].begin(), c.seen[v].end(), c.problem.sets[v].begin(),
                              c.problem.sets[v].end()));
    for (std::uint32_t i : c.problem.sets[v]) {
      const Vec3& p = world.scannable.samples[i].point;
      const double d = std::hypot(p.x - c.views[v].x, p.y - c.views[v].y);
      EXPECT_LE(d, o.d_max + o.inlier_distance + 1e-9);
    }
  }
  ASSERT_GT(scanning, 16u);  // the room is 12 m across: views in its middle see no wall within 3 m
  // A sub-problem small enough for exhaustive search: the 16 candidates that scan the most.
  std::vector<std::size_t> order(c.views.size());
  for (std::size_t v = 0; v < order.size(); ++v) order[v] = v;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return c.problem.sets[a].size() > c.problem.sets[b].size();
  });
  SetCoverProblem small = c.problem;
  small.sets.clear();
  for (std::size_t k = 0; k < 16; ++k) small.sets.push_back(c.problem.sets[order[k]]);
  const SetCoverResult g = greedy_set_cover(small);
  const SetCoverResult x = exact_set_cover(small);
  EXPECT_TRUE(g.summary.usable());
  EXPECT_TRUE(x.summary.usable());
  EXPECT_NEAR(g.covered, x.covered, 1e-6 * world.scannable.total_area);  // all coverable
  EXPECT_LE(x.chosen.size(), g.chosen.size());
  EXPECT_LE(g.chosen.size(), x.chosen.size() + 2);  // the harmonic bound is far looser here
  // With the default lattice the candidates cover most of the room's walls; the oracle stops at
  // its target.
  o = OracleOptions{};
  o.target_pct = 60.0;
  const OracleCover cover = oracle_cover(world.scannable, camera, world.reach.centres, o);
  EXPECT_GT(cover.observable_pct, 80.0);
  EXPECT_GE(cover.covered_pct, 60.0 - 1e-9);
  EXPECT_LT(cover.covered_pct, 75.0);
  double added = 0.0;
  for (const TaskView& tv : cover.views) added += tv.importance;
  EXPECT_NEAR(100.0 * added / world.scannable.total_area, cover.covered_pct, 1e-6);
}

TEST(Oracle, OneDriveThroughItsViewsScansTheRoom) {
  const ResolvedConfig cfg = config("builtin:empty_square", 2, {"tasks.target_pct=80"});
  EpisodeOptions opt;
  opt.scene = "builtin:empty_square";
  opt.method = "oracle";
  opt.progress = false;
  const EpisodeReport r = run_episode(cfg, opt);
  ASSERT_TRUE(r.oracle.has_value());
  EXPECT_GE(r.oracle->covered_pct, 80.0 - 1e-9);
  EXPECT_EQ(r.metrics.termination_reason, "no task above threshold");
  EXPECT_LE(r.metrics.intervals, 4);  // one plan driven to its end, then nothing left
  EXPECT_GE(r.metrics.completeness_pct, 75.0);
  EXPECT_GE(r.metrics.completeness_observable_pct, r.metrics.completeness_pct - 1e-9);
  EXPECT_EQ(r.metrics.collisions, 0);
  EXPECT_EQ(r.metrics.robot_contacts, 0);
  EXPECT_GT(r.metrics.energy_m, 0.0);
}

}  // namespace
}  // namespace omtscan
