// One depth image from a robot's camera, as the mapping stage consumes it (from the simulator or
// from ROS point clouds). The camera looks horizontally along `yaw` from `origin`; optical axes:
// z forward, x right, y down.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/vec3.hpp"
#include "scanner/mapping/camera_model.hpp"

namespace omtscan {

/// Depth of a pixel a filter dropped (depth_edge_filter.hpp): fusion skips it.
inline constexpr float kDroppedDepth = -1.0f;

struct DepthFrame {
  int robot = -1;
  double stamp_s = 0.0;
  Vec3 origin{};         // camera centre, world frame (z = mount height)
  double yaw = 0.0;      // world heading of the optical axis
  CameraModel camera{};  // the image is camera.sim_width() x camera.sim_height()
  /// Row-major, metres along the optical axis; 0 = no return in range (free space along the ray
  /// up to the range); kDroppedDepth = a pixel not to be used (neither a return nor free space).
  std::vector<float> depth;
  bool at_task_view = false;  // captured because a task view was reached

  int width() const { return camera.sim_width(); }
  int height() const { return camera.sim_height(); }
  bool valid(int u, int v) const { return depth[static_cast<std::size_t>(v) * width() + u] > 0.0f; }

  /// Unit-depth ray direction (z_cam = 1) of pixel centre (u, v), in the world frame.
  Vec3 ray(double u, double v) const {
    const double xc = (u + 0.5 - camera.sim_cx()) / camera.sim_fx();
    const double yc = (v + 0.5 - camera.sim_cy()) / camera.sim_fy();
    const double c = std::cos(yaw), s = std::sin(yaw);
    // forward (c, s, 0) + xc * right (s, -c, 0) + yc * down (0, 0, -1)
    return {c + xc * s, s - xc * c, -yc};
  }
  /// World point of pixel (u, v) at its depth.
  Vec3 point(int u, int v) const {
    const double d = depth[static_cast<std::size_t>(v) * width() + u];
    const Vec3 r = ray(u, v);
    return {origin.x + d * r.x, origin.y + d * r.y, origin.z + d * r.z};
  }
};

}  // namespace omtscan
