#include "robots/sim/range_sensor.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace omtscan::sim {

void RangeSensorOptions::validate() const {
  const auto fail = [](const std::string& what) {
    throw InvalidArgument("RangeSensorOptions." + what);
  };
  if (!(std::isfinite(height) && height >= 0.0)) fail("height must be finite and >= 0");
  if (rings < 1 || rings > 1024) fail("rings must be in [1, 1024]");
  if (!(vertical_fov_deg >= 0.0 && vertical_fov_deg < 180.0))
    fail("vertical_fov_deg must be in [0, 180)");
  if (beams < 1 || beams > 100000) fail("beams must be in [1, 100000]");
  if (!(std::isfinite(max_range) && max_range > 0.0)) fail("max_range must be finite and > 0");
  if (!(std::isfinite(trigger_distance) && trigger_distance >= 0.0))
    fail("trigger_distance must be finite and >= 0");
}

std::vector<Vec3> range_sweep(const RayCaster& caster, double floor_z, const Pose2& at,
                              const RangeSensorOptions& options,
                              std::span<const TeammateBody> bodies, int self) {
  options.validate();
  const auto rings = static_cast<std::size_t>(options.rings),
             beams = static_cast<std::size_t>(options.beams);
  const double fov = options.vertical_fov_deg * kPi / 180.0;
  const Vec3 origin{at.x, at.y, floor_z + options.height};
  std::vector<Ray> rays;
  rays.reserve(rings * beams);
  for (std::size_t r = 0; r < rings; ++r) {
    const double el =
        rings == 1 ? 0.0
                   : -0.5 * fov + fov * static_cast<double>(r) / static_cast<double>(rings - 1);
    for (std::size_t k = 0; k < beams; ++k) {
      const double az = at.theta + 2.0 * kPi * static_cast<double>(k) / static_cast<double>(beams);
      rays.push_back({origin,
                      Vec3{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)},
                      options.max_range});
    }
  }
  std::vector<RayHit> hits(rays.size());
  caster.cast(rays, hits, RayQueryMode::kPacket16);  // a ring's neighbouring beams are coherent
  std::vector<Vec3> out;
  for (std::size_t k = 0; k < rays.size(); ++k) {
    double t = hits[k].hit() ? hits[k].distance : std::numeric_limits<double>::infinity();
    if (!bodies.empty()) {
      const double tb = ray_bodies_distance(origin, rays[k].direction, bodies, self);
      if (tb <= options.max_range && tb < t) t = tb;
    }
    if (std::isfinite(t)) out.push_back(origin + rays[k].direction * t);
  }
  return out;
}

}  // namespace omtscan::sim
