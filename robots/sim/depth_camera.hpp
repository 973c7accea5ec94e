// The simulated depth camera: a pinhole (Xtion intrinsics at the simulation downsample) at height
// h_s above the scene floor, looking horizontally along the robot's camera yaw. Rays are cast
// against the scene's RayCaster in 4x4-pixel packets; depth is measured along the optical axis;
// Kinect noise (depth_noise.hpp) is optional; pixels outside [min_range, max_range] are 0.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "core/rng.hpp"
#include "core/vec3.hpp"
#include "robots/sim/bodies.hpp"
#include "robots/sim/depth_noise.hpp"
#include "robots/sim/ray_caster.hpp"
#include "robots/sim/scene.hpp"
#include "scanner/mapping/camera_model.hpp"
#include "scanner/mapping/depth_frame.hpp"

namespace omtscan::sim {

struct DepthCameraOptions {
  CameraModel camera{};
  double mount_height = 1.1;  // h_s, metres above Scene::floor_z
  double min_range = 0.2;     // depth along the optical axis kept, metres
  double max_range = 3.0;
  DepthNoiseOptions noise{};
  RayQueryMode query = RayQueryMode::kPacket16;
  /// Throws InvalidArgument naming the broken field.
  void validate() const;
};

struct CaptureRequest {
  Pose2 pose{};  // robot position and camera yaw (theta)
  int robot = -1;
  double stamp_s = 0.0;
  bool at_task_view = false;
  Rng* rng = nullptr;  // noise stream; required when noise is enabled
  /// Moving bodies in view besides the mesh (teammates); one whose owner is `robot` is skipped.
  std::vector<TeammateBody> bodies{};
};

struct DepthCapture {
  DepthFrame frame;
  std::vector<Vec3> points;  // world points of the valid pixels, row-major order
};

class DepthCamera {
 public:
  /// Shares a ray caster built for the scene's mesh (build once, use for every robot).
  DepthCamera(std::shared_ptr<const RayCaster> caster, double floor_z,
              DepthCameraOptions options = {});
  /// Builds its own ray caster for the scene.
  explicit DepthCamera(const Scene& scene, DepthCameraOptions options = {});

  const DepthCameraOptions& options() const { return options_; }
  const RayCaster& caster() const { return *caster_; }
  std::shared_ptr<const RayCaster> shared_caster() const { return caster_; }
  double camera_height() const { return floor_z_ + options_.mount_height; }
  double floor_z() const { return floor_z_; }

  /// One image on the calling thread.
  DepthCapture capture(const CaptureRequest& request) const;
  /// Several images at once (robots capturing in the same step), one task per image on TBB.
  /// Each request's rng is used by its own task only, so results do not depend on scheduling.
  std::vector<DepthCapture> capture_all(std::span<const CaptureRequest> requests) const;

  /// The noise-free depth (m along the optical axis) of every pixel, +inf where nothing is hit
  /// within the cast range (no range limits applied). For tests and benchmarks.
  std::vector<float> clean_depth(Pose2 pose) const;

 private:
  std::shared_ptr<const RayCaster> caster_;
  double floor_z_ = 0.0;
  DepthCameraOptions options_;
};

}  // namespace omtscan::sim
