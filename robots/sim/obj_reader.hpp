// A strict Wavefront OBJ reader for geometry: v and f (v, v/vt, v//vn, v/vt/vn, negative
// relative indices), polygons fanned into triangles. assimp 5.2's OBJ parser crashes on some
// malformed files (found by fuzz_mesh_loader), so OBJ does not go through it. A group or object
// named after a surface label ("g wall", as omtscan writes) labels its faces; other statements
// (vt, vn, o, usemtl, mtllib, s, l, p, ...) carry no surface and are skipped.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "robots/sim/scene.hpp"

namespace omtscan {

/// Parses OBJ bytes. `submesh`, when not empty, keeps only the faces under "o" or "g" of that
/// name. Throws InputError naming `name` and the line for malformed vertices and faces and for
/// indices out of range.
TriangleMesh read_obj(std::span<const std::uint8_t> data, std::string_view name,
                      std::string_view submesh = {});

}  // namespace omtscan
