// Fuzzes the mesh loader (assimp PLY and OBJ from memory): any input must load or throw
// omtscan::Error, never crash. A loaded mesh must be valid, labelled by orientation without
// trouble, and survive a round trip through our own PLY writer.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>

#include "core/error.hpp"
#include "robots/sim/mesh_builder.hpp"
#include "robots/sim/scene_mesh_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Files starting "ply" go to the PLY reader, everything else to the OBJ reader.
  const bool ply = size >= 3 && std::memcmp(data, "ply", 3) == 0;
  try {
    omtscan::TriangleMesh m = omtscan::import_mesh_memory({data, size}, ply ? "ply" : "obj");
    omtscan::validate_mesh(m);  // the loader's promise: indices in range, finite, one label each
    if (m.empty()) __builtin_trap();
    omtscan::detect_floor_height(m);
    omtscan::label_by_orientation(m, omtscan::mesh_bounds(m).lo.z);
    const std::string again = omtscan::mesh_file_bytes(m, "ply");
    try {
      const omtscan::TriangleMesh r = omtscan::import_mesh_memory(
          {reinterpret_cast<const std::uint8_t*>(again.data()), again.size()}, "ply");
      if (r.triangle_count() != m.triangle_count()) __builtin_trap();
    } catch (const omtscan::InputError&) {
      // Coordinates beyond float range become non-finite in the PLY: a clear error is right.
    }
  } catch (const omtscan::Error&) {
  }
  return 0;
}
