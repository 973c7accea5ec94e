// `omtscan plan-once`: capture frames of a scene at given poses with the simulated camera, fuse
// them, extract one interval's tasks, and write the pictures a researcher checks first:
// uncertainty (2D max and mean projections over the height band), one validness slice, the
// traversability map and the task views (arrows), plus the map (.bt), the reconstruction (.ply)
// and the tasks (.csv).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "apps/cli_checks.hpp"
#include "apps/commands.hpp"
#include "core/error.hpp"
#include "core/file_text.hpp"
#include "core/rng.hpp"
#include "io/atomic_file.hpp"
#include "io/output_path.hpp"
#include "robots/sim/depth_camera.hpp"
#include "robots/sim/scene_plan.hpp"
#include "robots/sim/scene_spec.hpp"
#include "run/ply_writer.hpp"
#include "run/topview.hpp"
#include "scanner/mapping/planning_maps.hpp"
#include "scanner/mapping/uncertainty_map.hpp"
#include "scanner/tasks/importance.hpp"
#include "scanner/tasks/registries.hpp"
#include "scanner/tasks/termination.hpp"

namespace omtscan::app {

namespace {

namespace fs = std::filesystem;

struct PlanOnceArgs {
  std::string scene = "builtin:suncg1_like";
  std::string poses;
  std::string poses_file;
  bool degrees = false;
  std::string out = "out/plan_once";
  std::string tasks = "views";
  int robots = 3;
  bool no_noise = false;
  std::int64_t seed = 0;
  double slice_yaw_deg = 0.0;
  double threshold = 1.5;
  double ppm = 60.0;
};

// "x,y,yaw;x,y,yaw;..." (also newlines; '#' starts a comment in files).
std::vector<Pose2> parse_poses(const std::string& text, const std::string& where, bool degrees) {
  std::vector<Pose2> out;
  std::string clean;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) clean += line.substr(0, line.find('#')) + ";";
  std::istringstream items(clean);
  std::string item;
  int n = 0;
  while (std::getline(items, item, ';')) {
    if (item.find_first_not_of(" \t\r") == std::string::npos) continue;
    ++n;
    std::replace(item.begin(), item.end(), ',', ' ');
    std::istringstream in(item);
    Pose2 p;
    std::string rest;
    if (!(in >> p.x >> p.y >> p.theta) || (in >> rest) || !std::isfinite(p.x) ||
        !std::isfinite(p.y) || !std::isfinite(p.theta)) {
      throw InputError(
          {where, 0, 0},
          fmt::format("pose {} must be 'x,y,yaw' with three numbers, got '{}'", n, item));
    }
    if (degrees) p.theta *= kPi / 180.0;
    out.push_back(p);
  }
  if (out.empty()) throw InputError({where, 0, 0}, "no poses given");
  return out;
}

struct Canvas {
  Point2 lo, hi;
};

// The scene's extent and its ground-truth plan (set once per run): every picture of a run has the
// same frame, shows what is not yet observed in the "unknown" colour, and outlines the true
// obstacles faintly so that one sees where the unseen rooms are.
Canvas g_scene_canvas{{0, 0}, {0, 0}};
const ScenePlan* g_plan = nullptr;

void draw_ground_truth(TopView& v) {
  if (!g_plan) return;
  v.draw_grid(
      g_plan->occupied,
      [](std::uint8_t o) -> std::optional<Rgb> {
        if (!o) return std::nullopt;
        return Rgb{0.3, 0.3, 0.35};
      },
      0.25);
}

void fill_unknown(TopView& v, Rgb colour) {
  const std::array<Point2, 4> box{g_scene_canvas.lo - Point2{0.3, 0.3},
                                  Point2{g_scene_canvas.hi.x + 0.3, g_scene_canvas.lo.y - 0.3},
                                  g_scene_canvas.hi + Point2{0.3, 0.3},
                                  Point2{g_scene_canvas.lo.x - 0.3, g_scene_canvas.hi.y + 0.3}};
  v.draw_polygon(box, colour);
}

Canvas canvas_of(const GridGeometry&) {
  return g_scene_canvas;
}

const Rgb kUnknownGrey{0.62, 0.62, 0.66};
const Rgb kWall{0.08, 0.08, 0.1};

void draw_frames(TopView& v, const std::vector<Pose2>& poses) {
  for (const Pose2& p : poses) v.draw_arrow(p.position(), p.theta, 0.45, {0.85, 0.1, 0.1}, 0.04);
}

// Title lines in the top margin ('\n' separated).
void legend(TopView& v, const std::string& title) {
  std::istringstream in(title);
  std::string line;
  for (int k = 0; std::getline(in, line); ++k) v.draw_text_px(8, 16 + 15 * k, line, {0, 0, 0}, 13);
}

std::unique_ptr<TopView> make_view(double ppm) {
  // Extra margin on top for the title lines.
  auto v =
      std::make_unique<TopView>(g_scene_canvas.lo, g_scene_canvas.hi + Point2{0.0, 0.9}, ppm, 0.3);
  v->fill_background({1, 1, 1});
  return v;
}

Grid2D<float> project_uncertainty(const ScanState& s, const MapOptions& o, bool max) {
  const UncertaintyMap u(s);
  return max ? u.max_projection(o.band_min, o.band_max) : u.mean_projection(o.band_min, o.band_max);
}

void write_uncertainty(const fs::path& path, const ScanState& s, const MapOptions& o, bool max,
                       const std::vector<Pose2>& poses, double ppm) {
  const Grid2D<float> u = project_uncertainty(s, o, max);
  const auto view = make_view(ppm);
  TopView& v = *view;
  fill_unknown(v, colormap(1.0));
  v.draw_grid(u, [](float x) -> std::optional<Rgb> { return colormap(x); });
  draw_ground_truth(v);
  draw_frames(v, poses);
  legend(v, fmt::format("uncertainty, {} over z in [{}, {}] m\n0 (dark) known free .. 1/(1+W) "
                        "scanned surface .. 1 (yellow) unknown\nred: frames",
                        max ? "max" : "mean", o.band_min, o.band_max));
  v.write_png(path);
}

void write_validness(const fs::path& path, const ValidnessMap& val, const Traversability2D& t,
                     int bin, const std::vector<Pose2>& poses, double ppm) {
  const Grid2D<float> slice = val.slice(bin);
  const Canvas c = canvas_of(slice.geometry());
  const auto view = make_view(ppm);
  TopView& v = *view;
  fill_unknown(v, kUnknownGrey);
  v.draw_grid(t.floor, [](std::uint8_t f) -> std::optional<Rgb> {
    if (f == static_cast<std::uint8_t>(FloorState::kOccupied)) return kWall;
    if (f == static_cast<std::uint8_t>(FloorState::kUnknown)) return kUnknownGrey;
    return std::nullopt;
  });
  draw_ground_truth(v);
  for (int j = 0; j < slice.height(); ++j)
    for (int i = 0; i < slice.width(); ++i)
      if (val.free({i, j})) v.draw_cell(slice.geometry(), {i, j}, colormap(slice[Cell{i, j}]));
  draw_frames(v, poses);
  const double yaw = val.bin_yaw(bin);
  v.draw_arrow(c.lo + Point2{0.4, 0.4}, yaw, 0.8, {0.9, 0.1, 0.6}, 0.06);
  legend(v, fmt::format("validness of yaw bin {} ({:.0f} deg, magenta arrow) on free cells\n0 "
                        "(dark) .. 1 (yellow: head-on at a good range, or unknown ahead)\nblack "
                        "occupied, grey unknown, red: frames",
                        bin, yaw * 180 / kPi));
  v.write_png(path);
}

void draw_floor(TopView& v, const Traversability2D& t) {
  v.draw_grid(t.floor, [](std::uint8_t f) -> std::optional<Rgb> {
    if (f == static_cast<std::uint8_t>(FloorState::kOccupied)) return kWall;
    if (f == static_cast<std::uint8_t>(FloorState::kUnknown)) return kUnknownGrey;
    return Rgb{0.97, 0.97, 0.97};
  });
}

void write_traversability(const fs::path& path, const Traversability2D& t, const ScanState& s,
                          const std::vector<Pose2>& poses, double ppm) {
  const auto view = make_view(ppm);
  TopView& v = *view;
  fill_unknown(v, kUnknownGrey);
  draw_floor(v, t);
  draw_ground_truth(v);
  v.draw_grid(t.traversable, [](std::uint8_t x) -> std::optional<Rgb> {
    if (!x) return std::nullopt;
    return Rgb{0.55, 0.85, 0.55};
  });
  const VoxelBox& box = s.occupancy().states().box();
  for (const auto& [x, y] : s.footprint_cells())
    v.draw_cell(t.geometry(), {x - box.lo.x, y - box.lo.y}, {0.35, 0.55, 0.95}, 0.8);
  draw_frames(v, poses);
  legend(v,
         "traversability: green = a robot centre may go there, white = free but too close to\n"
         "occupied/unknown, black = occupied, grey = unknown, blue = footprints, red: frames");
  v.write_png(path);
}

void write_tasks(const fs::path& path, const Traversability2D& t, const ScanState& s,
                 const MapOptions& o, const TaskSet& tasks, const std::vector<Pose2>& poses,
                 double ppm, const std::string& source) {
  const Grid2D<float> u = project_uncertainty(s, o, false);
  const auto view = make_view(ppm);
  TopView& v = *view;
  // Mean band uncertainty, faded, under the walls.
  fill_unknown(v, colormap(1.0));
  v.draw_grid(u, [](float x) -> std::optional<Rgb> { return colormap(x); });
  v.draw_polygon(
      std::array<Point2, 4>{g_scene_canvas.lo - Point2{0.3, 0.3},
                            Point2{g_scene_canvas.hi.x + 0.3, g_scene_canvas.lo.y - 0.3},
                            g_scene_canvas.hi + Point2{0.3, 0.3},
                            Point2{g_scene_canvas.lo.x - 0.3, g_scene_canvas.hi.y + 0.3}},
      {1, 1, 1}, 0.45);
  draw_ground_truth(v);
  v.draw_grid(t.floor, [](std::uint8_t f) -> std::optional<Rgb> {
    if (f == static_cast<std::uint8_t>(FloorState::kOccupied)) return kWall;
    return std::nullopt;
  });
  draw_frames(v, poses);
  double best = 0.0;
  for (const TaskView& tv : tasks.tasks) best = std::max(best, tv.importance);
  for (std::size_t k = 0; k < tasks.tasks.size(); ++k) {
    const TaskView& tv = tasks.tasks[k];
    const Rgb col = palette_color(static_cast<int>(k));
    v.draw_segment(tv.view.position(), {tv.target.x, tv.target.y}, col, 0.015, 0.8);
    v.draw_circle({tv.target.x, tv.target.y}, 0.06, col, true);
    v.draw_arrow(tv.view.position(), tv.view.theta,
                 0.35 + 0.5 * (best > 0 ? tv.importance / best : 0), col, 0.05);
    v.draw_text(tv.view.position() + Point2{0.08, 0.08}, fmt::format("{}", k + 1), {0, 0, 0}, 11);
  }
  legend(v,
         fmt::format(
             "{} task views from '{}': arrow = view, length ~ importance, thin line to its target "
             "voxel\n"
             "numbers = extraction order; red: frames; background: mean band uncertainty (faded),\n"
             "black: occupied so far, faint grey: true walls and furniture",
             tasks.tasks.size(), source));
  v.write_png(path);
}

void run(const PlanOnceArgs& a) {
  if (a.poses.empty() == a.poses_file.empty())
    throw InvalidArgument("plan-once: give exactly one of --poses and --poses-file");
  if (a.tasks == "known_scene")
    throw InvalidArgument(
        "plan-once: known_scene needs a ground-truth reference map; use views or frontier_points");
  auto source = task_source_registry().create(a.tasks);  // an unknown name fails before any work
  std::vector<Pose2> poses;
  if (!a.poses_file.empty()) {
    poses = parse_poses(read_file_text(a.poses_file, "poses file"), a.poses_file, a.degrees);
  } else {
    poses = parse_poses(a.poses, "--poses", a.degrees);
  }
  prepare_output_dir(a.out, "--out");  // before the scene is loaded and the frames fused
  const Scene scene = load_scene(a.scene);
  {
    Point2 lo{1e18, 1e18}, hi{-1e18, -1e18};
    for (const Vec3& p : scene.mesh.vertices) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    g_scene_canvas = {lo, hi};
  }
  const ScenePlan plan = rasterize_plan(scene);
  g_plan = &plan;
  // A camera inside a wall or off the floor sees nothing useful: say so rather than draw it.
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Cell c = plan.occupied.geometry().world_to_cell(poses[k].position());
    const bool inside = plan.occupied.in_bounds(c);
    if (!inside || !plan.is_free_floor(c)) {
      throw InputError(
          {a.poses_file.empty() ? std::string("--poses") : a.poses_file},
          fmt::format("pose {} at ({:g}, {:g}) is {} of scene {}", k + 1, poses[k].x, poses[k].y,
                      !inside               ? "outside the plan"
                      : plan.is_occupied(c) ? "inside an obstacle"
                                            : "not on the floor",
                      scene.name));
    }
  }
  sim::DepthCameraOptions co;
  co.noise.enabled = !a.no_noise;
  const sim::DepthCamera camera(scene, co);
  Rng rng = Rng(static_cast<std::uint64_t>(a.seed)).split("plan-once-noise");
  ScanMaps maps;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    sim::CaptureRequest r;
    r.pose = poses[k];
    r.robot = 0;
    r.stamp_s = static_cast<double>(k);
    r.rng = &rng;
    maps.mark_footprint(poses[k].position(), maps.options().robot_radius);
    maps.integrate(camera.capture(r).frame);
  }
  const PlanningMaps pm = maps.planning_maps();
  TaskContext ctx;
  ctx.robots.assign(static_cast<std::size_t>(a.robots), poses.back());
  ctx.threshold = a.threshold;
  const TaskSet tasks = source->extract(pm, ctx);
  const TerminationCheck term = termination_test(tasks.tasks, pm.floor, ctx.robots, a.threshold);

  const fs::path out(a.out);
  const int bin = maps.validness().bin_of(a.slice_yaw_deg * kPi / 180.0);
  write_uncertainty(out / "uncertainty_max.png", maps.state(), maps.options(), true, poses, a.ppm);
  write_uncertainty(out / "uncertainty_mean.png", maps.state(), maps.options(), false, poses,
                    a.ppm);
  write_validness(out / "validness.png", maps.validness(), pm.floor, bin, poses, a.ppm);
  write_traversability(out / "traversability.png", pm.floor, maps.state(), poses, a.ppm);
  write_tasks(out / "tasks.png", pm.floor, maps.state(), maps.options(), tasks, poses, a.ppm,
              a.tasks);
  write_file_atomic(out / "map.bt", maps.state().occupancy().to_bt());
  write_ply(out / "reconstruction.ply", maps.state().tsdf().mesh(1.0f));
  std::string csv = "rank,x,y,theta,importance_m2,validness,target_x,target_y,target_z\n";
  for (std::size_t k = 0; k < tasks.tasks.size(); ++k) {
    const TaskView& t = tasks.tasks[k];
    csv += fmt::format("{},{:.3f},{:.3f},{:.4f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f}\n", k + 1,
                       t.view.x, t.view.y, t.view.theta, t.importance, t.validness, t.target.x,
                       t.target.y, t.target.z);
  }
  write_file_atomic(out / "tasks.csv", csv);

  const OccupancyMap& occ = maps.state().occupancy();
  fmt::print("scene       {}\nframes      {} ({}noise)\n", scene.name, poses.size(),
             a.no_noise ? "no " : "");
  fmt::print("occupancy   {} occupied, {} free voxels; TSDF {} blocks\n",
             occ.count(VoxelState::kOccupied), occ.count(VoxelState::kFree),
             maps.state().tsdf().block_count());
  fmt::print("tasks       {}\n", tasks.summary.brief());
  for (std::size_t k = 0; k < tasks.tasks.size(); ++k) {
    const TaskView& t = tasks.tasks[k];
    fmt::print(
        "  {:>2}  view ({:6.2f}, {:6.2f}) yaw {:6.1f} deg  importance {:6.2f} m^2  validness "
        "{:.2f}  target ({:.2f}, {:.2f}, {:.2f})\n",
        k + 1, t.view.x, t.view.y, t.view.theta * 180 / kPi, t.importance, t.validness, t.target.x,
        t.target.y, t.target.z);
  }
  fmt::print("termination {} ({} reachable tasks above {} m^2)\n", term.terminate ? "yes" : "no",
             term.reachable_tasks, a.threshold);
  fmt::print(
      "wrote       {}/{{uncertainty_max,uncertainty_mean,validness,traversability,tasks}}.png, "
      "map.bt, "
      "reconstruction.ply, tasks.csv\n",
      out.string());
}

}  // namespace

void add_plan_once_command(CLI::App& app) {
  auto a = std::make_shared<PlanOnceArgs>();
  auto* cmd = app.add_subcommand(
      "plan-once", "fuse frames at given poses, extract one interval's tasks, draw the maps");
  cmd->add_option("--scene", a->scene,
                  "scene spec: builtin:NAME, apartment:SEED:AREA, a mesh or a .world")
      ->capture_default_str();
  cmd->add_option("--poses", a->poses,
                  "camera poses 'x,y,yaw;x,y,yaw;...' (yaw in radians unless --degrees)");
  cmd->add_option("--poses-file", a->poses_file, "file with one 'x,y,yaw' per line ('#' comments)");
  cmd->add_flag("--degrees", a->degrees, "yaw values are in degrees");
  cmd->add_option("--out", a->out, "output folder")->capture_default_str();
  cmd->add_option("--tasks", a->tasks, "task source back-end (views, frontier_points)")
      ->capture_default_str();
  cmd->add_option("--robots", a->robots, "team size R (kappa * R views), all at the last pose")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_flag("--no-noise", a->no_noise, "noise-free depth");
  add_seed_option(cmd, a->seed, "seed of the depth noise, in [0, 2^63)");
  cmd->add_option("--slice-yaw", a->slice_yaw_deg, "yaw of the validness slice, degrees")
      ->check(finite_number())
      ->capture_default_str();
  cmd->add_option("--threshold", a->threshold, "importance threshold, m^2")
      ->check(finite_number() & CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--ppm", a->ppm, "pixels per metre of the pictures")
      ->check(CLI::Range(5.0, 400.0))
      ->capture_default_str();
  cmd->callback([a] { run(*a); });
}

}  // namespace omtscan::app
