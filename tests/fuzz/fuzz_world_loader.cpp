// Fuzzes the SDF world loader (libsdformat + our traversal, primitives, URI resolution, outlier
// rule) from text: any input must load or throw omtscan::Error, never crash. A loaded scene must
// have a valid, non-empty mesh; small ones also go through the plan and start-point check.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.hpp"
#include "core/log.hpp"
#include "robots/sim/mesh_builder.hpp"
#include "robots/sim/scene_spec.hpp"
#include "robots/sim/scene_world_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  omtscan::WorldLoadOptions o;
  o.use_environment_paths = false;
  omtscan::log::set_level(omtscan::log::level::off);
  try {
    omtscan::WorldLoadReport report;
    omtscan::Scene s =
        omtscan::load_world_string(text, "/nonexistent/omtscan-fuzz", o, &report, "fuzz.world");
    omtscan::validate_mesh(s.mesh);
    if (s.mesh.empty()) __builtin_trap();
    const omtscan::Bounds3 b = omtscan::mesh_bounds(s.mesh);
    if ((b.hi - b.lo).norm() < 60.0) omtscan::finalize_scene(s);
  } catch (const omtscan::Error&) {
  }
  return 0;
}
