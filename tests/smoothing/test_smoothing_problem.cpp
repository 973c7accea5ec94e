// Building the smoothing problem from grid routes, resampling, and validation messages.
#include <gtest/gtest.h>

#include <cmath>

#include "formulations/smoothing/path_metrics.hpp"
#include "formulations/smoothing/smoothing_problem.hpp"
#include "formulations/smoothing/smoothing_scenes.hpp"

namespace omtscan {
namespace {

TEST(ResamplePolyline, UniformStepsKeepingBothEnds) {
  const std::vector<Point2> line{{0, 0}, {1, 0}, {1, 0.55}};
  const std::vector<Point2> s = resample_polyline(line, 0.1);
  ASSERT_EQ(s.size(), 17u);  // length 1.55 -> round(15.5) = 16 pieces
  EXPECT_EQ(s.front(), line.front());
  EXPECT_EQ(s.back(), line.back());
  for (std::size_t i = 1; i < s.size(); ++i) {
    // Chords around the corner are a little shorter than the arc step.
    EXPECT_LE(distance(s[i - 1], s[i]), 1.55 / 16 + 1e-12);
    EXPECT_GE(distance(s[i - 1], s[i]), 1.55 / 16 / std::sqrt(2.0) - 1e-12);
  }
  EXPECT_EQ(resample_polyline(std::vector<Point2>{{2, 2}, {2, 2}}, 0.1).size(), 1u);
}

TEST(BuildSmoothingProblem, TaskPointsAreSamplesAndSpacingIsUniform) {
  const SmoothingScene scene = corridor_turn_scene();
  const SmoothingProblem p = scene.problem();
  ASSERT_EQ(p.tasks.size(), scene.views[0].size());
  EXPECT_EQ(p.polyline.front(), scene.robots[0].position());
  EXPECT_EQ(p.start_yaw, scene.robots[0].theta);
  for (std::size_t k = 0; k < p.tasks.size(); ++k) {
    EXPECT_EQ(p.polyline[p.tasks[k].sample], scene.views[0][k].position());
    EXPECT_EQ(p.tasks[k].anchor, scene.views[0][k].position());
    EXPECT_EQ(p.tasks[k].theta, scene.views[0][k].theta);
    if (k > 0) {
      EXPECT_GT(p.tasks[k].sample, p.tasks[k - 1].sample);
    }
  }
  EXPECT_EQ(p.tasks.back().sample, p.size() - 1);
  for (std::size_t i = 1; i < p.size(); ++i) {
    EXPECT_LE(distance(p.polyline[i - 1], p.polyline[i]), 0.1 * 1.34 + 1e-9) << i;
    EXPECT_GT(distance(p.polyline[i - 1], p.polyline[i]), 0.03) << i;
  }
  // The route length is the sum of the geodesic legs (grid paths), up to the joins and chords.
  double geodesic = 0.0;
  Point2 from = scene.robots[0].position();
  for (const Pose2& v : scene.views[0]) {
    geodesic += scene.oracle->distance(from, v.position());
    from = v.position();
  }
  EXPECT_NEAR(path_length(p.polyline), geodesic, 0.1 * (p.tasks.size() + 1));
  EXPECT_NEAR(p.clearance_margin, 0.09, 1e-12);
}

TEST(BuildSmoothingProblem, UnreachableViewIsAnError) {
  const SmoothingScene scene = two_boxes_scene();
  const std::vector<Pose2> views{{3.0, 0.5, 0.0}};  // inside a box
  EXPECT_THROW(build_smoothing_problem(scene.robots[0], views, *scene.oracle, scene.eta),
               InvalidArgument);
}

TEST(SmoothingProblem, ValidateNamesTheBrokenField) {
  const SmoothingProblem good = corridor_turn_scene().problem();
  // validate() returns the message; require_valid() throws InvalidArgument with the same one.
  auto message = [](const SmoothingProblem& p) {
    const std::string e = p.validate();
    try {
      p.require_valid();
      EXPECT_EQ(e, "") << "require_valid() did not throw";
    } catch (const InvalidArgument& thrown) {
      EXPECT_EQ(std::string(thrown.what()), e);
    }
    return e;
  };
  EXPECT_EQ(message(good), "");
  SmoothingProblem p = good;
  p.tasks[1].sample = p.size() + 3;
  EXPECT_NE(message(p).find("SmoothingProblem.tasks[1].sample"), std::string::npos) << message(p);
  p = good;
  std::swap(p.tasks[0], p.tasks[1]);
  EXPECT_NE(message(p).find("tasks[1].sample"), std::string::npos) << message(p);
  p = good;
  p.polyline[4].x = std::nan("");
  EXPECT_NE(message(p).find("polyline[4]"), std::string::npos) << message(p);
  p = good;
  p.eta_floor = 0.0;
  EXPECT_NE(message(p).find("eta_floor"), std::string::npos) << message(p);
  p = good;
  p.lambda = -1.0;
  EXPECT_NE(message(p).find("lambda"), std::string::npos) << message(p);
  p = good;
  p.eta.reset();
  EXPECT_NE(message(p).find("eta"), std::string::npos) << message(p);
  p = good;
  p.polyline.clear();
  EXPECT_NE(message(p).find("polyline"), std::string::npos) << message(p);
}

TEST(SmoothingScenes, RandomRoomHasTenRobotsOfAboutTwoHundredSamples) {
  const SmoothingScene scene = random_room_scene(7, 10, 200);
  ASSERT_EQ(scene.robots.size(), 10u);
  for (std::size_t r = 0; r < scene.robots.size(); ++r) {
    const SmoothingProblem p = scene.problem(r);
    EXPECT_GT(p.size(), 150u) << r;
    EXPECT_LT(p.size(), 280u) << r;
  }
}

}  // namespace
}  // namespace omtscan
