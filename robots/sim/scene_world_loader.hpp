// Gazebo worlds (.world, model.sdf) through libsdformat 12 and assimp: models (nested too) with
// their link and visual poses; mesh (with scale), box, cylinder, sphere, capsule, ellipsoid and
// plane geometry tessellated. Visual geometry by default, collision geometry as an option and as
// the fallback for a link whose visual mesh is missing.
//
// Real worlds are untidy, so these are warnings, not errors: remote (http/https) includes are
// skipped; a model or mesh that cannot be found is skipped (a file name differing only in case is
// used); a model far outside the bulk of the scene (beyond max(10 x 1.4826 x MAD, 25 m) from the
// median model position on any axis) is dropped; a ground plane larger than the scene is cut to
// it. An unreadable world, or one with no geometry left, is an InputError naming the file.
//
// model://NAME resolves against, in order: the given model paths, <world dir>/models,
// <world dir>/../models (the ROS package layout: worlds/ beside models/), the world's folder and
// its parent, then $GAZEBO_MODEL_PATH, $GZ_SIM_RESOURCE_PATH and $SDF_PATH. file://PATH (relative)
// resolves against the world's folder, its parent and the referring SDF file's folder.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "robots/sim/scene.hpp"

namespace omtscan {

struct WorldLoadOptions {
  std::vector<std::filesystem::path> model_paths;  // searched first for model://NAME
  bool use_collision = false;                      // collision instead of visual geometry
  bool use_environment_paths = true;               // $GAZEBO_MODEL_PATH and friends
  std::optional<double> floor_z;                   // given, or detected near z = 0 (else 0)
  double outlier_mad_factor = 10.0;
  double outlier_min_distance_m = 25.0;
};

struct WorldLoadReport {
  std::vector<std::string> warnings;  // also logged through omtscan::log::warn
  int models = 0;                     // model instances that contributed geometry
  int dropped_models = 0;             // far outside the bulk
  int remote_includes = 0;            // skipped http(s) includes
  int missing_models = 0;
  int missing_meshes = 0;
  int collision_fallbacks = 0;  // links drawn from collision geometry for a missing mesh
  int case_mismatches = 0;
};

/// True for .world and .sdf files (any case).
bool is_world_file(const std::filesystem::path& path);

/// Loads a world or model file. Start points are left empty (load_scene chooses them).
Scene load_world_scene(const std::filesystem::path& path, const WorldLoadOptions& options = {},
                       WorldLoadReport* report = nullptr);

/// The same from SDF text; relative references resolve against `base_dir` (which need not exist).
Scene load_world_string(std::string_view sdf, const std::filesystem::path& base_dir,
                        const WorldLoadOptions& options = {}, WorldLoadReport* report = nullptr,
                        std::string_view name = "<string>");

}  // namespace omtscan
