// `omtscan scene info|export|png SPEC ...`: load any scene (builtin, procedural apartment, mesh
// file, Gazebo world) and report its size, floor and labels, write its mesh, or draw its plan.
#include <fmt/format.h>

#include <array>
#include <cctype>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/cli_checks.hpp"
#include "apps/commands.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/text.hpp"
#include "io/atomic_file.hpp"
#include "io/output_path.hpp"
#include "robots/sim/mesh_builder.hpp"
#include "robots/sim/scene_mesh_loader.hpp"
#include "robots/sim/scene_plan.hpp"
#include "robots/sim/scene_spec.hpp"
#include "robots/sim/scene_world_loader.hpp"
#include "run/topview.hpp"

namespace omtscan::app {

namespace {

struct SceneCliOptions {
  std::string spec;
  std::string out;
  double scale = 1.0;
  std::string up = "auto";
  std::optional<double> floor_z;
  std::vector<std::string> model_paths;
  bool collision = false;
  double robot_radius = 0.18;
  double pixels_per_metre = 40.0;
};

void add_load_options(CLI::App* cmd, SceneCliOptions& o) {
  cmd->add_option("spec", o.spec, "builtin:NAME, apartment:SEED:AREA, a mesh file or a world file")
      ->required();
  cmd->add_option("--scale", o.scale, "mesh files: uniform scale to metres")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--up", o.up, "mesh files: up axis (auto: y for glTF, z otherwise)")
      ->check(CLI::IsMember({"auto", "y", "z"}));
  cmd->add_option("--floor-z", o.floor_z, "floor height (default: detected)")
      ->check(finite_number());
  cmd->add_option("--model-path", o.model_paths, "worlds: extra folders searched for model://NAME");
  cmd->add_flag("--collision", o.collision, "worlds: use collision instead of visual geometry");
  cmd->add_option("--robot-radius", o.robot_radius, "robot radius for the free-floor check")
      ->check(CLI::Range(0.01, 1.0));
}

// Options that only one kind of scene reads are worth a warning elsewhere: they change nothing.
void warn_ignored(const SceneCliOptions& o) {
  const bool generated = o.spec.starts_with("builtin:") || o.spec.starts_with("apartment:");
  const bool world = !generated && is_world_file(o.spec);
  const bool mesh = !generated && !world && is_mesh_file(o.spec);
  const auto warn = [&](const char* option, const char* kind) {
    log::warn("{} applies to {} only; {} ignores it", option, kind, o.spec);
  };
  if (!mesh && o.scale != 1.0) warn("--scale", "mesh files");
  if (!mesh && o.up != "auto") warn("--up", "mesh files");
  if (!world && !o.model_paths.empty()) warn("--model-path", "world files");
  if (!world && o.collision) warn("--collision", "world files");
  if (generated && o.floor_z) warn("--floor-z", "mesh and world files");
}

Scene load(const SceneCliOptions& o) {
  warn_ignored(o);
  SceneSpecOptions so;
  so.mesh.scale = o.scale;
  so.mesh.up = parse_up_axis(o.up);
  so.floor_z = o.floor_z;
  for (const auto& p : o.model_paths) so.world.model_paths.emplace_back(p);
  so.world.use_collision = o.collision;
  so.plan.robot_radius = o.robot_radius;
  return load_scene(o.spec, so);
}

void info(const SceneCliOptions& o) {
  const Scene s = load(o);
  PlanOptions po;
  po.robot_radius = o.robot_radius;
  const ScenePlan plan = rasterize_plan(s, po);
  const FloorArea a = measure_floor_area(s, plan);
  const Bounds3 b = mesh_bounds(s.mesh);
  fmt::print("scene      {}\n", s.name);
  fmt::print("triangles  {}  (vertices {})\n", s.mesh.triangle_count(), s.mesh.vertices.size());
  const auto f2 = [](double v) { return fixed(v, 2); };  // a 1e300 scale must not print pages
  fmt::print("bounds     x [{}, {}]  y [{}, {}]  z [{}, {}]\n", f2(b.lo.x), f2(b.hi.x), f2(b.lo.y),
             f2(b.hi.y), f2(b.lo.z), f2(b.hi.z));
  fmt::print("size       {} x {} x {} m\n", f2(b.hi.x - b.lo.x), f2(b.hi.y - b.lo.y),
             f2(b.hi.z - b.lo.z));
  fmt::print(
      "floor      z = {}; floor {:.1f} m^2{}, free {:.1f} m^2, reachable {:.1f} m^2 "
      "(robot radius {} m, {} piece{} of free space)\n",
      fixed(s.floor_z, 3), a.floor_m2,
      plan.floor_inferred ? " (inside the walls: too little floor geometry)" : "", a.free_m2,
      a.reachable_m2, o.robot_radius, a.components, a.components == 1 ? "" : "s");
  fmt::print("surface    {} m^2\n", fixed(total_area(s.mesh), 1));
  const auto areas = area_by_label(s.mesh);
  std::array<std::size_t, 6> counts{};
  for (SurfaceLabel l : s.mesh.labels) ++counts[static_cast<std::size_t>(l)];
  for (std::size_t l = 0; l < counts.size(); ++l) {
    if (counts[l] == 0) continue;
    fmt::print("label      {:<10} {:>8} triangles {:>9.1f} m^2\n",
               label_name(static_cast<SurfaceLabel>(l)), counts[l], areas[l]);
  }
  for (const Point2& p : s.start_points) fmt::print("start      ({}, {})\n", f2(p.x), f2(p.y));
}

void export_mesh(const SceneCliOptions& o) {
  const std::filesystem::path out(o.out);
  const std::string ext = to_lower(out.extension().string());
  if (ext != ".ply" && ext != ".obj")
    throw InvalidArgument("scene export: output must end in .ply or .obj");
  check_output_file(out, "output", {".ply", ".obj"}, {o.spec});
  const Scene s = load(o);
  write_file_atomic(out, mesh_file_bytes(s.mesh, ext.substr(1)));
  fmt::print("wrote {} ({} triangles)\n", out.string(), s.mesh.triangle_count());
}

void png(const SceneCliOptions& o) {
  check_output_file(o.out, "output", {".png"}, {o.spec});
  const Scene s = load(o);
  PlanOptions po;
  po.robot_radius = o.robot_radius;
  const ScenePlan plan = rasterize_plan(s, po);
  const FloorArea a = measure_floor_area(s, plan);
  const TraversableGrid free = robot_free_space(plan, o.robot_radius);
  const Grid2D<std::uint8_t> reach = reachable_cells(free, s.start_points);
  const GridGeometry& g = plan.occupied.geometry();
  const Point2 lo = g.origin,
               hi = g.origin + Point2{g.width * g.resolution, g.height * g.resolution};
  TopView view(lo, hi, o.pixels_per_metre, 0.2);
  view.fill_background({1, 1, 1});
  // Floor grey, reachable floor light blue, walls dark, furniture brown, the rest grey-blue.
  Grid2D<std::uint8_t> shade(g, 0);
  for (std::size_t i = 0; i < shade.size(); ++i) {
    if (plan.occupied[i]) {
      shade[i] = static_cast<std::uint8_t>(10 + plan.occupied[i]);
    } else if (plan.floor[i]) {
      shade[i] = reach[i] ? 2 : 1;
    }
  }
  view.draw_grid(shade, [](std::uint8_t v) -> std::optional<Rgb> {
    if (v == 0) return std::nullopt;
    if (v == 1) return Rgb{0.86, 0.86, 0.86};
    if (v == 2) return Rgb{0.80, 0.89, 0.97};
    const auto label = static_cast<SurfaceLabel>(v - 11);
    switch (label) {
      case SurfaceLabel::kWall:
        return Rgb{0.15, 0.15, 0.18};
      case SurfaceLabel::kFurniture:
        return Rgb{0.70, 0.45, 0.20};
      case SurfaceLabel::kDoor:
        return Rgb{0.55, 0.25, 0.55};
      default:
        return Rgb{0.45, 0.50, 0.60};
    }
  });
  for (const Point2& p : s.start_points)
    view.draw_circle(p, o.robot_radius, {0.85, 0.1, 0.1}, true);
  const Bounds3 b = mesh_bounds(s.mesh);
  view.draw_text_px(
      8, 18,
      fmt::format("{}  {:.1f} x {:.1f} m, free floor {:.1f} m^2, reachable {:.1f} m^2", s.name,
                  b.hi.x - b.lo.x, b.hi.y - b.lo.y, a.free_m2, a.reachable_m2),
      {0, 0, 0}, 13);
  view.write_png(o.out);
  fmt::print("wrote {} ({} x {} px)\n", o.out, view.width_px(), view.height_px());
}

}  // namespace

void add_scene_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "scene", "inspect, export or draw a scene (builtin, apartment, mesh, world)");
  cmd->require_subcommand(1);
  auto opts = std::make_shared<SceneCliOptions>();

  auto* info_cmd =
      cmd->add_subcommand("info", "triangles, bounds, floor area, labels and start points");
  add_load_options(info_cmd, *opts);
  info_cmd->callback([opts] { info(*opts); });

  auto* export_cmd = cmd->add_subcommand("export", "write the scene mesh as PLY or OBJ");
  add_load_options(export_cmd, *opts);
  export_cmd->add_option("out", opts->out, "output file (.ply or .obj)")->required();
  export_cmd->callback([opts] { export_mesh(*opts); });

  auto* png_cmd = cmd->add_subcommand("png", "top-view picture of the scene's floor plan");
  add_load_options(png_cmd, *opts);
  png_cmd->add_option("out", opts->out, "output PNG")->required();
  png_cmd->add_option("--ppm", opts->pixels_per_metre, "pixels per metre")
      ->check(CLI::Range(1.0, 400.0));
  png_cmd->callback([opts] { png(*opts); });
}

}  // namespace omtscan::app
