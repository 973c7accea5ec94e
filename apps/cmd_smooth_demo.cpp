// `omtscan smooth-demo OUT.png`: the raw grid route and the smoothed path on the corridor with a
// 90-degree turn and on the passage between two boxes, over the distance field eta, with the task
// views and the camera yaw along the smoothed path; prints energy, curvature and clearance.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "core/error.hpp"
#include "formulations/smoothing/path_metrics.hpp"
#include "formulations/smoothing/smoothing_scenes.hpp"
#include "io/output_path.hpp"
#include "run/topview.hpp"
#include "solvers/registries.hpp"
#include "solvers/smoothing/smoother.hpp"

namespace omtscan::app {

namespace {

struct SmoothDemoOptions {
  std::string png;
  std::string backend = "ipopt";
  double yaw_every_s = 1.0;
};

void run_smooth_demo(const SmoothDemoOptions& o) {
  check_output_file(o.png, "png", {".png"});
  const auto smoother = smoother_registry().create(o.backend);  // unknown: lists the valid names
  const std::vector<SmoothingScene> scenes{corridor_turn_scene({0.0, 0.0}),
                                           two_boxes_scene({7.5, 0.0})};
  TopView view({-0.5, -1.4}, {14.6, 7.3}, 60.0, 0.2);
  view.fill_background({1, 1, 1});
  const Rgb raw_colour{0.85, 0.15, 0.1}, smooth_colour{0.1, 0.35, 0.95}, yaw_colour{0.1, 0.1, 0.1};
  for (const SmoothingScene& scene : scenes) {
    const SmoothingProblem p = scene.problem();
    const auto t0 = std::chrono::steady_clock::now();
    SmoothingResult r = smoother->smooth(p);
    r.summary.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // eta in the background (capped at 1 m), obstacles black, cells closer than the radius grey.
    view.draw_grid(scene.eta->grid(), [&](double eta) -> std::optional<Rgb> {
      if (eta <= 0.0) return Rgb{0, 0, 0};
      const Rgb c = colormap(std::min(eta, 1.0));
      if (eta < p.clearance) return Rgb{0.55 + 0.2 * c.r, 0.55 + 0.2 * c.g, 0.55 + 0.2 * c.b};
      return c;
    });
    view.draw_polyline(p.polyline, raw_colour, 0.035);
    view.draw_polyline(r.path, smooth_colour, 0.05);
    // Camera yaw along the trajectory, every yaw_every_s seconds.
    for (double t = 0.0; t <= r.trajectory.duration(); t += o.yaw_every_s) {
      const TrajectoryPoint q = r.trajectory.at(t);
      view.draw_arrow({q.x, q.y}, q.yaw, 0.25, yaw_colour, 0.015);
    }
    for (const SmoothingTask& t : p.tasks) {
      view.draw_circle(t.anchor, 0.07, {1.0, 0.6, 0.0}, true);
      view.draw_arrow(t.anchor, t.theta, 0.45, {1.0, 0.5, 0.0}, 0.04);
    }
    view.draw_circle(p.polyline.front(), p.clearance, {0.0, 0.6, 0.2}, false, 0.03);
    const Point2 lo = scene.occupied.geometry().origin;
    const double curv_raw = max_curvature(p.polyline), curv = max_curvature(r.path);
    const double clr_raw = min_clearance(*p.eta, p.polyline);
    view.draw_text(lo + Point2{0.1, -0.35},
                   fmt::format("{} ({}): energy {:.3f} -> {:.3f}", scene.name, r.summary.backend,
                               r.energy_before, r.energy_after),
                   {0, 0, 0}, 14.0);
    view.draw_text(
        lo + Point2{0.1, -0.7},
        fmt::format("max curvature {:.1f} -> {:.1f} 1/m, min clearance {:.2f} -> {:.2f} m",
                    curv_raw, curv, clr_raw, r.min_clearance),
        {0, 0, 0}, 14.0);
    fmt::print(
        "{}: {} | samples {} | energy {:.4f} -> {:.4f} | max curvature {:.2f} -> {:.2f} 1/m | "
        "min clearance {:.3f} -> {:.3f} m | repaired {} | trajectory {:.1f} s\n",
        scene.name, r.summary.brief(), p.size(), r.energy_before, r.energy_after, curv_raw, curv,
        clr_raw, r.min_clearance, r.repaired_samples, r.trajectory.duration());
  }
  view.draw_text_px(
      12, 20,
      fmt::format(
          "red: raw grid route   blue: {} smoothed path   black arrows: camera yaw every {:g} s",
          o.backend, o.yaw_every_s),
      {0, 0, 0}, 14.0);
  view.draw_text_px(
      12, 40,
      "orange: task views   green circle: robot (radius)   background: eta, 0 (black) to 1 m "
      "(yellow); grey: closer than the robot radius",
      {0, 0, 0}, 14.0);
  view.write_png(o.png);
  fmt::print("wrote {}\n", o.png);
}

}  // namespace

void add_smooth_demo_command(CLI::App& app) {
  auto opts = std::make_shared<SmoothDemoOptions>();
  auto* cmd =
      app.add_subcommand("smooth-demo", "picture of raw vs smoothed paths on two small scenes");
  cmd->add_option("png", opts->png, "output PNG")->required();
  cmd->add_option("--backend", opts->backend, "smoother back-end (omtscan list shows them)");
  cmd->add_option("--yaw-every", opts->yaw_every_s, "draw the camera yaw every this many seconds")
      ->check(CLI::PositiveNumber);
  cmd->callback([opts] { run_smooth_demo(*opts); });
}

}  // namespace omtscan::app
