// One entry point for every way to get a scene, from a spec string:
//   builtin:NAME          narrow_cross, empty_square, suncg1_like, mp3d1_like
//   apartment:SEED:AREA   procedural apartment, AREA in [35, 2000] m^2
//   PATH.world | PATH.sdf Gazebo world or model (libsdformat)
//   PATH.obj|ply|dae|glb|gltf|stl  mesh file (assimp), any case
// Every scene that comes out has start points and free floor a robot can reach from them;
// otherwise it is an error naming the spec.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "robots/sim/scene.hpp"
#include "robots/sim/scene_mesh_loader.hpp"
#include "robots/sim/scene_plan.hpp"
#include "robots/sim/scene_world_loader.hpp"

namespace omtscan {

struct SceneSpecOptions {
  MeshImportOptions mesh;         // mesh files: scale, up axis
  std::optional<double> floor_z;  // mesh files and worlds: given instead of detected
  WorldLoadOptions world;         // worlds: model paths, collision geometry, outlier rule
  PlanOptions plan;               // robot radius and band for the free-floor check
};

/// Loads the scene a spec names. Throws UnknownNameError for an unknown builtin name or spec
/// kind (listing the valid ones), InvalidArgument for a malformed apartment spec, InputError for
/// a file that is missing or wrong, and InputError when the scene has no reachable free floor.
/// World warnings are logged and, when `report` is given, returned there.
Scene load_scene(std::string_view spec, const SceneSpecOptions& options = {},
                 WorldLoadReport* report = nullptr);

/// Chooses start points when the scene has none and checks that a robot can stand and move on
/// free floor from them; throws InputError naming the scene otherwise.
void finalize_scene(Scene& scene, const PlanOptions& plan = {});

/// One line per spec form, for help texts and error messages.
std::string scene_spec_forms();

}  // namespace omtscan
