// From a depth camera's point cloud (sensor_msgs/PointCloud2 layout, any resolution, organised or
// not) to the DepthFrame the fusion consumes. DepthFrame is a horizontal pinhole image at the
// configured camera model, so the cloud is transformed to the world and re-projected into that
// model's image at the camera's origin and heading (z-buffer: the nearest point per pixel).
// Pixels without any finite point become 0, "no return within range", which the fusion treats as
// free space up to max_range: that is right for a camera whose resolution is at least the model's
// (a Kinect/Xtion cloud at 640x480 covers each 4x4 block of the default 160x120 model) and wrong
// for sparse or voxel-filtered clouds, which must not be fed in. Points beyond max_range count as
// no return; points closer than min_range keep their depth (the fusion skips them) so that an
// obstacle right in front of the camera never clears space. Knows no ROS.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/vec3.hpp"
#include "scanner/mapping/camera_model.hpp"
#include "scanner/mapping/depth_frame.hpp"

namespace omtscan::turtlebot {

/// The parts of a PointCloud2 the projection reads (no ROS types).
struct CloudLayout {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint32_t point_step = 0;
  std::uint32_t row_step = 0;
  bool big_endian = false;
  // Byte offsets of x, y, z in a point, -1 when the field is missing; datatype per
  // sensor_msgs/PointField (7 = FLOAT32, 8 = FLOAT64).
  int x_offset = -1, y_offset = -1, z_offset = -1;
  int x_type = 7, y_type = 7, z_type = 7;
  std::span<const std::uint8_t> data;
  std::size_t points() const { return static_cast<std::size_t>(width) * height; }
};

/// A rigid transform camera -> world: world = rotation * p + translation (rotation row-major).
struct RigidTransform {
  double r[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Vec3 t{};
  Vec3 apply(const Vec3& p) const {
    return {r[0][0] * p.x + r[0][1] * p.y + r[0][2] * p.z + t.x,
            r[1][0] * p.x + r[1][1] * p.y + r[1][2] * p.z + t.y,
            r[2][0] * p.x + r[2][1] * p.y + r[2][2] * p.z + t.z};
  }
  Vec3 rotate(const Vec3& p) const { return apply(p) - t; }
  /// From a unit quaternion (x, y, z, w) and a translation.
  static RigidTransform from_quaternion(double qx, double qy, double qz, double qw, Vec3 t);
};

struct ProjectionOptions {
  CameraModel camera{};
  double min_range = 0.2;
  double max_range = 3.0;
  std::size_t max_points = 1228800;  // bigger clouds are rejected
  double max_axis_tilt = 0.35;       // rad the optical axis may point up or down
};

struct ProjectionResult {
  std::optional<DepthFrame> frame;  // empty when the cloud was rejected
  std::string rejected;             // why (for the warning)
  std::size_t finite = 0;           // finite points in the cloud
  std::size_t used = 0;             // ... that landed in the image
};

/// The organised cloud of a depth image in its camera's optical frame (x right, y down, z forward):
/// x, y, z per pixel, row-major, NaN where the image has no return. The inverse of project_cloud
/// for a camera at the frame's pose (the fake Turtlebot publishes these).
std::vector<float> optical_points(const DepthFrame& frame);

/// The heading of the optical axis (camera z) of `camera_to_world`, rad.
double optical_heading(const RigidTransform& camera_to_world);

/// Why a cloud cannot be used as it is laid out (empty, oversized, fields missing or not float,
/// sizes inconsistent, foreign byte order); empty when it can.
std::string check_cloud_layout(const CloudLayout& cloud, const ProjectionOptions& options);

/// A range sensor's sweep (a lidar's PointCloud2, any layout, in the sensor's frame) in the world:
/// every finite point closer than max_range to the sensor, transformed by `sensor_to_world`.
struct RangeHits {
  std::vector<Vec3> hits;  // world frame
  std::string rejected;    // why the cloud was not used (its layout); empty when it was
};
RangeHits range_hits(const CloudLayout& cloud, const RigidTransform& sensor_to_world,
                     double max_range, std::size_t max_points);
/// The inverse for a level sensor at `at`, `height` above the floor (x forward, z up): world
/// points as x, y, z floats in its frame (the fake Turtlebot publishes these).
std::vector<float> points_in_sensor_frame(std::span<const Vec3> world, const Pose2& at,
                                          double height);

/// Checks the layout (fields, sizes, point count, byte order), transforms every finite point with
/// `camera_to_world` and re-projects it. Rejects empty clouds, clouds without a finite point,
/// oversized or inconsistent clouds and a camera whose optical axis is not near horizontal.
ProjectionResult project_cloud(const CloudLayout& cloud, const RigidTransform& camera_to_world,
                               const ProjectionOptions& options);

}  // namespace omtscan::turtlebot
