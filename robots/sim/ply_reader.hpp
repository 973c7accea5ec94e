// A strict, bounded PLY reader (ASCII, binary little- and big-endian). assimp 5.2's PLY parser
// hangs or reads out of bounds on some malformed files, so PLY does not go through it. Polygons
// are fanned into triangles; a per-face "label" property (as omtscan writes) is kept.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "robots/sim/scene.hpp"

namespace omtscan {

/// Parses PLY bytes. Throws InputError naming `name` and the header line (or the element) that
/// is wrong: bad header, unknown type, missing x/y/z or vertex_indices, truncated data, counts
/// larger than the data could hold, indices out of range.
TriangleMesh read_ply(std::span<const std::uint8_t> data, std::string_view name);

}  // namespace omtscan
