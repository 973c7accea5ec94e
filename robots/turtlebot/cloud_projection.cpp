#include "robots/turtlebot/cloud_projection.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/geometry.hpp"

namespace omtscan::turtlebot {

RigidTransform RigidTransform::from_quaternion(double x, double y, double z, double w, Vec3 t) {
  const double n = std::sqrt(x * x + y * y + z * z + w * w);
  if (n > 0) x /= n, y /= n, z /= n, w /= n;
  RigidTransform T;
  T.r[0][0] = 1 - 2 * (y * y + z * z);
  T.r[0][1] = 2 * (x * y - z * w);
  T.r[0][2] = 2 * (x * z + y * w);
  T.r[1][0] = 2 * (x * y + z * w);
  T.r[1][1] = 1 - 2 * (x * x + z * z);
  T.r[1][2] = 2 * (y * z - x * w);
  T.r[2][0] = 2 * (x * z - y * w);
  T.r[2][1] = 2 * (y * z + x * w);
  T.r[2][2] = 1 - 2 * (x * x + y * y);
  T.t = t;
  return T;
}

std::vector<float> optical_points(const DepthFrame& f) {
  const int w = f.width(), h = f.height();
  std::vector<float> out(static_cast<std::size_t>(w) * h * 3,
                         std::numeric_limits<float>::quiet_NaN());
  const double fx = f.camera.sim_fx(), fy = f.camera.sim_fy(), cx = f.camera.sim_cx(),
               cy = f.camera.sim_cy();
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const float d = f.depth[i];
      if (!(d > 0.0f) || !std::isfinite(d)) continue;
      out[3 * i] = static_cast<float>((u + 0.5 - cx) / fx * d);
      out[3 * i + 1] = static_cast<float>((v + 0.5 - cy) / fy * d);
      out[3 * i + 2] = d;
    }
  }
  return out;
}

double optical_heading(const RigidTransform& T) {
  return std::atan2(T.r[1][2], T.r[0][2]);
}

namespace {

double read_field(const std::uint8_t* p, int type) {
  if (type == 7) {
    float f;
    std::memcpy(&f, p, sizeof f);
    return f;
  }
  double d;
  std::memcpy(&d, p, sizeof d);
  return d;
}

// Calls fn(point) for every finite point of a cloud whose layout passed check_cloud_layout.
template <class Fn>
void for_each_finite_point(const CloudLayout& c, Fn&& fn) {
  for (std::uint32_t row = 0; row < c.height; ++row) {
    const std::uint8_t* rp = c.data.data() + static_cast<std::size_t>(row) * c.row_step;
    for (std::uint32_t col = 0; col < c.width; ++col) {
      const std::uint8_t* p = rp + static_cast<std::size_t>(col) * c.point_step;
      const Vec3 pc{read_field(p + c.x_offset, c.x_type), read_field(p + c.y_offset, c.y_type),
                    read_field(p + c.z_offset, c.z_type)};
      if (std::isfinite(pc.x) && std::isfinite(pc.y) && std::isfinite(pc.z)) fn(pc);
    }
  }
}

}  // namespace

std::string check_cloud_layout(const CloudLayout& c, const ProjectionOptions& o) {
  if (c.points() == 0) return "empty cloud (0 points)";
  if (c.points() > o.max_points)
    return fmt::format("oversized cloud: {} points (limit {})", c.points(), o.max_points);
  if (c.big_endian != (std::endian::native == std::endian::big))
    return "cloud byte order differs from this machine";
  const int offsets[3] = {c.x_offset, c.y_offset, c.z_offset};
  const int types[3] = {c.x_type, c.y_type, c.z_type};
  for (int k = 0; k < 3; ++k) {
    if (offsets[k] < 0) return fmt::format("cloud has no '{}' field", "xyz"[k]);
    if (types[k] != 7 && types[k] != 8)
      return fmt::format("cloud field '{}' is not FLOAT32 or FLOAT64", "xyz"[k]);
    const std::uint32_t size = types[k] == 7 ? 4 : 8;
    if (static_cast<std::uint32_t>(offsets[k]) + size > c.point_step) {
      return fmt::format("cloud field '{}' lies outside point_step {}", "xyz"[k], c.point_step);
    }
  }
  if (static_cast<std::uint64_t>(c.point_step) * c.width > c.row_step) {
    return fmt::format("row_step {} is less than width {} x point_step {}", c.row_step, c.width,
                       c.point_step);
  }
  if (static_cast<std::uint64_t>(c.row_step) * c.height != c.data.size()) {
    return fmt::format("cloud data has {} bytes, expected row_step {} x height {}", c.data.size(),
                       c.row_step, c.height);
  }
  return {};
}

ProjectionResult project_cloud(const CloudLayout& c, const RigidTransform& T,
                               const ProjectionOptions& o) {
  ProjectionResult out;
  if (std::string why = check_cloud_layout(c, o); !why.empty()) {
    out.rejected = std::move(why);
    return out;
  }
  const Vec3 axis = T.rotate({0, 0, 1});
  if (!std::isfinite(axis.z) ||
      std::abs(std::asin(std::clamp(axis.z, -1.0, 1.0))) > o.max_axis_tilt) {
    out.rejected = fmt::format("optical axis tilted {:.0f} deg from horizontal",
                               std::asin(std::clamp(axis.z, -1.0, 1.0)) * 180.0 / kPi);
    return out;
  }
  DepthFrame f;
  f.camera = o.camera;
  f.origin = T.t;
  f.yaw = optical_heading(T);
  const int w = f.width(), h = f.height();
  constexpr float kNone = std::numeric_limits<float>::infinity();
  f.depth.assign(static_cast<std::size_t>(w) * h, kNone);
  const double cs = std::cos(f.yaw), sn = std::sin(f.yaw);
  const double fx = o.camera.sim_fx(), fy = o.camera.sim_fy(), cx = o.camera.sim_cx(),
               cy = o.camera.sim_cy();
  for_each_finite_point(c, [&](const Vec3& pc) {
    ++out.finite;
    const Vec3 d = T.apply(pc) - f.origin;
    const double zc = d.x * cs + d.y * sn;  // along the heading
    if (zc <= 1e-6) return;
    const double xc = d.x * sn - d.y * cs;  // right
    const double yc = -d.z;                 // down
    const double u = xc / zc * fx + cx, v = yc / zc * fy + cy;
    if (!(u >= 0.0 && u < w && v >= 0.0 && v < h)) return;
    ++out.used;
    float& px = f.depth[static_cast<std::size_t>(v) * w + static_cast<std::size_t>(u)];
    px = std::min(px, static_cast<float>(zc));
  });
  if (out.finite == 0) {
    out.rejected = fmt::format("cloud of {} points has no finite point", c.points());
    return out;
  }
  for (float& px : f.depth) {
    if (px == kNone || px > o.max_range) px = 0.0f;  // no return within range
  }
  out.frame = std::move(f);
  return out;
}

RangeHits range_hits(const CloudLayout& c, const RigidTransform& T, double max_range,
                     std::size_t max_points) {
  RangeHits out;
  if (c.points() == 0) return out;  // a sweep without any return
  ProjectionOptions limits;
  limits.max_points = max_points;
  if (std::string why = check_cloud_layout(c, limits); !why.empty()) {
    out.rejected = std::move(why);
    return out;
  }
  for_each_finite_point(c, [&](const Vec3& p) {
    if (p.x * p.x + p.y * p.y + p.z * p.z < max_range * max_range) out.hits.push_back(T.apply(p));
  });
  return out;
}

std::vector<float> points_in_sensor_frame(std::span<const Vec3> world, const Pose2& at,
                                          double height) {
  std::vector<float> xyz;
  xyz.reserve(world.size() * 3);
  const double c = std::cos(at.theta), s = std::sin(at.theta);
  for (const Vec3& h : world) {
    const double dx = h.x - at.x, dy = h.y - at.y;
    xyz.push_back(static_cast<float>(c * dx + s * dy));
    xyz.push_back(static_cast<float>(-s * dx + c * dy));
    xyz.push_back(static_cast<float>(h.z - height));
  }
  return xyz;
}

}  // namespace omtscan::turtlebot
