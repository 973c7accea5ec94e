// `omtscan assign PROBLEM.{yaml,json} [--png OUT.png] [--backend NAME ...]`: runs assigner
// back-ends on a saved assignment problem, prints each one's objective terms and time, and draws
// the clusters (one colour per robot, unassigned grey), one panel per back-end.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "io/assignment_io.hpp"
#include "io/output_path.hpp"
#include "run/topview.hpp"
#include "solvers/assignment/assigner.hpp"
#include "solvers/registries.hpp"

namespace omtscan::app {

namespace {

struct Run {
  std::string backend;
  AssignmentResult result;
};

// Robot colours skip the palette's grey, which marks unassigned tasks.
Rgb robot_colour(std::size_t r) {
  const int i = static_cast<int>(r);
  return palette_color(i < 7 ? i : i + 1);
}
constexpr Rgb kUnassigned{0.62, 0.62, 0.62};

void draw_panels(const std::string& png, const SavedAssignmentProblem& saved,
                 const AssignmentProblem& problem, const std::vector<Run>& runs) {
  const GridGeometry& g = saved.grid.geometry();
  const double w = g.width * g.resolution, h = g.height * g.resolution;
  const double gap = 0.6, title = std::max(0.5, 0.06 * h);
  const int cols = std::min<int>(3, static_cast<int>(runs.size()));
  const int rows = (static_cast<int>(runs.size()) + cols - 1) / cols;
  const Point2 lo = g.origin;
  const Point2 hi =
      g.origin + Point2{cols * w + (cols - 1) * gap, rows * (h + title) + (rows - 1) * gap};
  TopView view(lo, hi, std::clamp(900.0 / std::max(w, h), 20.0, 120.0));
  const double dot = std::max(0.06, 0.012 * std::max(w, h));
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const int col = static_cast<int>(k) % cols, row = static_cast<int>(k) / cols;
    const Point2 off{col * (w + gap), (rows - 1 - row) * (h + title + gap)};
    GridGeometry shifted = g;
    shifted.origin = g.origin + off;
    auto at = [&](Point2 p) { return p + off; };
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x) {
        const bool free = saved.grid[Cell{x, y}] != 0;
        view.draw_cell(shifted, {x, y}, free ? Rgb{0.97, 0.97, 0.97} : Rgb{0.25, 0.25, 0.28});
      }
    const AssignmentResult& r = runs[k].result;
    const std::vector<int> labels = r.assignment.labels(problem.tasks.size());
    // Spokes from each task to its robot's centroid show the clusters.
    for (std::size_t t = 0; t < labels.size(); ++t) {
      if (labels[t] < 0) continue;
      const auto& c = r.objective.centroid_points[static_cast<std::size_t>(labels[t])];
      if (c)
        view.draw_segment(at(problem.tasks[t].view.position()), at(*c),
                          robot_colour(static_cast<std::size_t>(labels[t])), 0.02, 0.5);
    }
    for (std::size_t t = 0; t < labels.size(); ++t) {
      const Rgb col_t =
          labels[t] < 0 ? kUnassigned : robot_colour(static_cast<std::size_t>(labels[t]));
      const Pose2& v = problem.tasks[t].view;
      view.draw_arrow(at(v.position()), v.theta, 2.2 * dot, col_t, 0.25 * dot);
      view.draw_circle(at(v.position()), dot, col_t, true);
    }
    // Each robot's geodesic path to its centroid (the approach term), then the robots, then labels.
    for (std::size_t i = 0; i < problem.robots.size(); ++i) {
      const Rgb col_r = robot_colour(i);
      if (const auto& c = r.objective.centroid_points[i]) {
        std::vector<Point2> path = problem.geodesic->path(problem.robots[i].pose.position(), *c);
        for (Point2& p : path) p = at(p);
        view.draw_polyline(path, col_r, 0.3 * dot, 0.8);
        view.draw_circle(at(*c), 1.3 * dot, col_r, false, 0.35 * dot);
      }
    }
    for (std::size_t i = 0; i < problem.robots.size(); ++i) {
      view.draw_circle(at(problem.robots[i].pose.position()), 2.2 * dot, robot_colour(i), true);
      view.draw_circle(at(problem.robots[i].pose.position()), 2.2 * dot, {0, 0, 0}, false,
                       0.3 * dot);
    }
    for (std::size_t i = 0; i < problem.robots.size(); ++i) {
      view.draw_text(at(problem.robots[i].pose.position() + Point2{-0.8 * dot, -0.8 * dot}),
                     std::to_string(i), {1, 1, 1}, 12.0);
    }
    view.draw_text(
        at(g.origin + Point2{0.0, h + 0.25 * title}),
        fmt::format(
            "{}  total {:.2f} (compact {:.2f}, approach {:.2f}, balance {:.2f})  unassigned {}",
            runs[k].backend, r.objective.total(), r.objective.compactness, r.objective.approach,
            r.objective.balance, r.assignment.unassigned.size()),
        {0, 0, 0}, 14.0);
  }
  view.write_png(png);
}

// A robot or task on a blocked or outside cell is snapped to free space by the geodesics, so the
// back-ends "succeed" on a problem that is not the one the file describes: say so.
int warn_off_free_space(const SavedAssignmentProblem& saved, const std::string& file) {
  int off = 0;
  const auto check = [&](const char* what, std::size_t i, Point2 p) {
    const Cell c = saved.grid.geometry().world_to_cell(p);
    const bool inside = saved.grid.in_bounds(c);
    if (inside && saved.grid[c] != 0) return;
    ++off;
    log::warn("{}: {} {} at ({:g}, {:g}) is {}; the back-ends see it snapped to free space", file,
              what, i, p.x, p.y, inside ? "inside an obstacle" : "outside the grid");
  };
  for (std::size_t i = 0; i < saved.robots.size(); ++i)
    check("robot", i, saved.robots[i].pose.position());
  for (std::size_t i = 0; i < saved.tasks.size(); ++i)
    check("task", i, saved.tasks[i].view.position());
  return off;
}

}  // namespace

void add_assign_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("assign", "run assigner back-ends on a saved assignment problem");
  auto file = std::make_shared<std::string>();
  auto png = std::make_shared<std::string>();
  auto backends = std::make_shared<std::vector<std::string>>();
  cmd->add_option("problem", *file, "assignment problem (.yaml, .yml or .json)")->required();
  cmd->add_option("--png", *png, "write a top view of the clusters, one panel per back-end");
  cmd->add_option("--backend", *backends,
                  "back-end to run (repeatable; default: every registered one)");
  cmd->callback([file, png, backends] {
    if (!png->empty()) check_output_file(*png, "--png", {".png"}, {*file});
    const SavedAssignmentProblem saved = read_assignment_problem(*file);
    warn_off_free_space(saved, *file);
    const GeodesicOracle oracle(saved.grid, saved.snap_radius);
    const AssignmentProblem problem = saved.problem(oracle);
    std::vector<std::string> names = backends->empty() ? assigner_registry().names() : *backends;
    for (const auto& n : names) {
      if (!assigner_registry().contains(n))
        assigner_registry().create(n);  // throws, listing the valid names
    }
    const GridGeometry& g = saved.grid.geometry();
    fmt::print("problem: {} ({} x {} cells of {} m, {} robots, {} tasks)\n", *file, g.width,
               g.height, g.resolution, problem.robots.size(), problem.tasks.size());
    const std::vector<double> caps = problem.resolved_capacities();
    fmt::print("capacities C_r: {:.2f}\n", fmt::join(caps, ", "));
    // The geodesic fields are shared by every back-end (and by routing in the pipeline): compute
    // them once, outside the timed calls.
    using Clock = std::chrono::steady_clock;
    auto t0 = Clock::now();
    {
      const AssignmentGeodesics geo(problem);
      geo.prefetch_task_fields();
    }
    fmt::print("geodesic fields ({} robots + {} tasks): {:.1f} ms\n\n", problem.robots.size(),
               problem.tasks.size(),
               std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    fmt::print("{:<17} {:<12} {:>9} {:>9} {:>9} {:>9} {:>9} {:>5} {:>9}\n", "backend", "status",
               "compact", "approach", "balance", "total", "assigned", "iter", "time ms");
    std::vector<Run> runs;
    for (const auto& n : names) {
      const auto assigner = assigner_registry().create(n);
      t0 = Clock::now();
      AssignmentResult r = assigner->assign(problem);
      r.summary.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
      fmt::print("{:<17} {:<12} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f} {:>4}/{:<4} {:>5} {:>9.2f}\n",
                 n, to_string(r.summary.status), r.objective.compactness, r.objective.approach,
                 r.objective.balance, r.objective.total(), r.assignment.assigned_count(),
                 problem.tasks.size(), r.summary.iterations, r.summary.time_s * 1e3);
      if (!r.summary.usable() && !r.summary.message.empty())
        fmt::print("  {}\n", r.summary.message);
      runs.push_back({n, std::move(r)});
    }
    if (!png->empty()) {
      draw_panels(*png, saved, problem, runs);
      fmt::print("\nwrote {}\n", *png);
    }
  });
}

}  // namespace omtscan::app
