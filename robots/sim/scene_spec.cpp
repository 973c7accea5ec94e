#include "robots/sim/scene_spec.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "core/param.hpp"
#include "robots/sim/scene_builtin.hpp"
#include "robots/sim/scene_procedural.hpp"

namespace omtscan {

namespace {

std::uint64_t parse_seed(std::string_view s, std::string_view spec) {
  std::uint64_t v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || p != s.data() + s.size()) {
    throw InvalidArgument(fmt::format(
        "scene '{}': seed '{}' is not a non-negative integer (apartment:SEED:AREA)", spec, s));
  }
  return v;
}

double parse_area(std::string_view s, std::string_view spec) {
  double v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) {
    throw InvalidArgument(
        fmt::format("scene '{}': area '{}' is not a number (apartment:SEED:AREA)", spec, s));
  }
  return v;
}

Scene load_file(const std::filesystem::path& path, const SceneSpecOptions& o,
                WorldLoadReport* report) {
  std::error_code dir_ec;
  if (std::filesystem::is_directory(path, dir_ec))
    throw InputError({path.string()},
                     "is a directory, not a scene file; valid forms: " + scene_spec_forms());
  if (is_world_file(path)) {
    WorldLoadOptions wo = o.world;
    if (o.floor_z) wo.floor_z = o.floor_z;
    return load_world_scene(path, wo, report);
  }
  if (is_mesh_file(path)) {
    MeshSceneOptions mo;
    mo.import = o.mesh;
    mo.floor_z = o.floor_z;
    return load_mesh_scene(path, mo);
  }
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw UnknownNameError(
        fmt::format("unknown scene '{}'; valid forms: {}", path.string(), scene_spec_forms()));
  }
  throw InputError({path.string()}, "not a scene file; valid forms: " + scene_spec_forms());
}

}  // namespace

std::string scene_spec_forms() {
  return fmt::format(
      "builtin:NAME ({}), apartment:SEED:AREA (AREA {}-{} m^2), a world file (.world, .sdf), "
      "a mesh file ({})",
      join_names(builtin_scene_names()), kApartmentMinArea, kApartmentMaxArea,
      join_names(mesh_file_extensions()));
}

void finalize_scene(Scene& scene, const PlanOptions& plan_options) {
  ScenePlan plan;
  try {
    plan = rasterize_plan(scene, plan_options);
  } catch (const InvalidArgument& e) {
    throw InputError({scene.name}, e.what());
  }
  if (scene.start_points.empty()) scene.start_points = choose_start_points(plan);
  const FloorArea area = measure_floor_area(scene, plan);
  if (scene.start_points.empty() || !(area.center_m2 > 0)) {
    throw InputError(
        {scene.name},
        fmt::format("no free floor: nowhere a robot of radius {} m can stand between {:.2f} and "
                    "{:.2f} m above the floor (z = {:g}); {:.1f} m^2 of floor, {:.1f} m^2 free",
                    plan_options.robot_radius, plan_options.band_low, plan_options.band_high,
                    scene.floor_z, area.floor_m2, area.free_m2));
  }
}

Scene load_scene(std::string_view spec, const SceneSpecOptions& options, WorldLoadReport* report) {
  if (spec.empty()) throw InvalidArgument("empty scene spec; valid forms: " + scene_spec_forms());
  if (options.floor_z && !std::isfinite(*options.floor_z))
    throw InvalidArgument(fmt::format("scene '{}': floor_z must be finite", spec));
  Scene scene;
  if (spec.starts_with("builtin:")) {
    scene = builtin_scene(spec.substr(8));
  } else if (spec.starts_with("apartment:")) {
    const std::string_view rest = spec.substr(10);
    const auto colon = rest.find(':');
    if (colon == std::string_view::npos) {
      throw InvalidArgument(fmt::format("scene '{}': expected apartment:SEED:AREA", spec));
    }
    ApartmentOptions ao;
    ao.robot_radius = options.plan.robot_radius;
    scene = apartment(parse_seed(rest.substr(0, colon), spec),
                      parse_area(rest.substr(colon + 1), spec), ao);
    scene.name = std::string(spec);
  } else {
    scene = load_file(std::filesystem::path(std::string(spec)), options, report);
  }
  finalize_scene(scene, options.plan);
  return scene;
}

}  // namespace omtscan
