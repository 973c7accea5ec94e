// The fixed scenes of the benchmark, by name (spec "builtin:NAME"):
// - narrow_cross: four corridors 1.5 m wide and 6 m long meeting at a 1.5 m square centre
//   (13.5 m tip to tip), start at the centre (robot-count study).
// - empty_square: one empty 12 x 12 m room, start at the centre (robot-count study).
// - suncg1_like: stand-in for the paper's SUNCG test scene: apartment(seed 11, 110 m^2).
// - mp3d1_like: stand-in for the paper's Matterport3D test scene, more clutter:
//   apartment(seed 23, 125 m^2, furniture_density 1.8).
// - table_pass: the blind-spot case (issue 18): room A (3 x 3 m, start) -> a 1.2 m corridor east
//   -> round a corner into a 1.4 m corridor north -> room B (3.4 x 3 m). Just round the corner a
//   wall desk's top (0.70-0.74 m) overhangs 0.65 m of the corridor on two thin legs at the wall:
//   the low lidar sees only the legs, so a robot that drives where only the lidar has looked
//   runs into the top; the route beside it (0.75 m) is free.
// All have walls 0.1 m thick and 2.6 m high, floor at z = 0 and a ceiling. They are fixed forever:
// results across versions compare only if these never change (a test pins their content hash).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "robots/sim/scene.hpp"

namespace omtscan {

/// The names builtin_scene() accepts.
std::vector<std::string> builtin_scene_names();

/// A builtin scene by name; throws UnknownNameError listing the valid names.
Scene builtin_scene(std::string_view name);

Scene narrow_cross_scene();
Scene empty_square_scene();
Scene suncg1_like_scene();
Scene mp3d1_like_scene();
Scene table_pass_scene();

/// 64-bit FNV-1a over the mesh's vertices, triangles and labels (bitwise), floor and starts.
std::uint64_t scene_content_hash(const Scene& scene);

}  // namespace omtscan
