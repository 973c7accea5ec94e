#include "robots/sim/depth_camera.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace omtscan::sim {
namespace {

constexpr int kTile = 4;  // 4 x 4 pixels = one 16-ray packet (two 8-ray, four 4-ray packets)

// Rays reach a little past max_range so that the pixel shift of the noise model can still read
// surfaces near the limit; the range limits are applied to the final depth.
double cast_range(const DepthCameraOptions& o) {
  return o.max_range * 1.05 + 0.05;
}

DepthFrame frame_for(Pose2 pose, double height, const CameraModel& camera) {
  DepthFrame f;
  f.origin = {pose.x, pose.y, height};
  f.yaw = pose.theta;
  f.camera = camera;
  return f;
}

// DepthFrame::ray(u, v) without a sin/cos per pixel: unit z_cam, so a distance along it is depth.
struct PixelRays {
  explicit PixelRays(const DepthFrame& f)
      : c(std::cos(f.yaw)),
        sn(std::sin(f.yaw)),
        fx(f.camera.sim_fx()),
        fy(f.camera.sim_fy()),
        cx(f.camera.sim_cx()),
        cy(f.camera.sim_cy()) {}
  Vec3 dir(int u, int v) const {
    const double xc = (u + 0.5 - cx) / fx, yc = (v + 0.5 - cy) / fy;
    return {c + xc * sn, sn - xc * c, -yc};
  }
  double c, sn, fx, fy, cx, cy;
};

struct Scratch {
  std::vector<Ray> rays;
  std::vector<RayHit> hits;
};

// Depth along the optical axis: ray directions have unit z_cam, so the hit distance is the depth.
std::vector<float> render(const RayCaster& caster, const DepthFrame& f, double far,
                          RayQueryMode mode) {
  thread_local Scratch s;
  const int w = f.width(), h = f.height();
  const int tiles_x = (w + kTile - 1) / kTile, tiles_y = (h + kTile - 1) / kTile;
  const std::size_t n = static_cast<std::size_t>(tiles_x) * tiles_y * kTile * kTile;
  s.rays.resize(n);
  s.hits.resize(n);
  const PixelRays pixel(f);
  std::size_t k = 0;
  for (int ty = 0; ty < tiles_y; ++ty) {
    for (int tx = 0; tx < tiles_x; ++tx) {
      for (int dy = 0; dy < kTile; ++dy) {
        for (int dx = 0; dx < kTile; ++dx, ++k) {
          const int u = tx * kTile + dx, v = ty * kTile + dy;
          if (u < w && v < h) {
            s.rays[k] = Ray{f.origin, pixel.dir(u, v), far};
          } else {
            s.rays[k] = Ray{f.origin, {1, 0, 0}, -1.0};  // padding lane, inactive
          }
        }
      }
    }
  }
  caster.cast(s.rays, s.hits, mode);
  std::vector<float> depth(static_cast<std::size_t>(w) * h, std::numeric_limits<float>::infinity());
  k = 0;
  for (int ty = 0; ty < tiles_y; ++ty) {
    for (int tx = 0; tx < tiles_x; ++tx) {
      for (int dy = 0; dy < kTile; ++dy) {
        for (int dx = 0; dx < kTile; ++dx, ++k) {
          const int u = tx * kTile + dx, v = ty * kTile + dy;
          if (u < w && v < h && s.hits[k].hit()) {
            depth[static_cast<std::size_t>(v) * w + u] = static_cast<float>(s.hits[k].distance);
          }
        }
      }
    }
  }
  return depth;
}

// Teammates in view: a pixel's depth becomes the nearest body's where that is nearer than the
// mesh (the ray directions have unit z_cam, so the distance along them is the depth).
void add_bodies(std::vector<float>& depth, const DepthFrame& f, std::span<const TeammateBody> all,
                int self, double far) {
  // Only bodies that can be in the image: in range and not wholly behind the camera. `far` is a
  // depth; along the image's outermost rays it is this much farther.
  if (all.empty()) return;
  const Point2 forward{std::cos(f.yaw), std::sin(f.yaw)};
  double longest = 0.0;
  for (const int u : {0, f.width() - 1})
    for (const int v : {0, f.height() - 1}) longest = std::max(longest, f.ray(u, v).norm());
  std::vector<TeammateBody> bodies;
  for (const TeammateBody& b : all) {
    const Point2 v = b.centre - Point2{f.origin.x, f.origin.y};
    if (b.robot == self || v.norm() > far * longest + b.radius || v.dot(forward) < -b.radius)
      continue;
    bodies.push_back(b);
  }
  if (bodies.empty()) return;
  const int w = f.width(), h = f.height();
  const PixelRays pixel(f);
  const Point2 right{pixel.sn, -pixel.c};  // the image's +u direction, horizontally
  for (const TeammateBody& b : bodies) {
    // The columns the body can cover: its disc seen from the camera spans the horizontal angles
    // within asin(r / d) of its centre's (all columns when the camera is that close to it).
    int u0 = 0, u1 = w - 1;
    const Point2 v = b.centre - Point2{f.origin.x, f.origin.y};
    const double d = v.norm();
    if (d > b.radius) {
      const double centre = std::atan2(v.dot(right), v.dot(forward));
      const double half = std::asin(b.radius / d);
      const double lo = centre - half, hi = centre + half;
      if (lo > -0.5 * kPi && hi < 0.5 * kPi) {
        // Pixel centre u looks along xc = (u + 0.5 - cx) / fx = tan(angle), angle towards +u.
        u0 =
            std::max(0, static_cast<int>(std::floor(pixel.cx + std::tan(lo) * pixel.fx - 0.5)) - 1);
        u1 = std::min(w - 1,
                      static_cast<int>(std::ceil(pixel.cx + std::tan(hi) * pixel.fx - 0.5)) + 1);
      }
    }
    for (int row = 0; row < h; ++row) {
      for (int u = u0; u <= u1; ++u) {
        const double t = ray_body_distance(f.origin, pixel.dir(u, row), b);
        float& z = depth[static_cast<std::size_t>(row) * w + u];
        if (t <= far && t < z) z = static_cast<float>(t);
      }
    }
  }
}

}  // namespace

void DepthCameraOptions::validate() const {
  camera.validate();
  if (!std::isfinite(mount_height))
    throw InvalidArgument("DepthCameraOptions.mount_height must be finite");
  if (!(min_range >= 0.0) || !std::isfinite(min_range)) {
    throw InvalidArgument("DepthCameraOptions.min_range must be finite and >= 0");
  }
  if (!(max_range > min_range) || !std::isfinite(max_range)) {
    throw InvalidArgument("DepthCameraOptions.max_range must be finite and > min_range");
  }
  noise.validate();
}

DepthCamera::DepthCamera(std::shared_ptr<const RayCaster> caster, double floor_z,
                         DepthCameraOptions options)
    : caster_(std::move(caster)), floor_z_(floor_z), options_(options) {
  if (!caster_) throw InvalidArgument("DepthCamera: no ray caster");
  options_.validate();
}

DepthCamera::DepthCamera(const Scene& scene, DepthCameraOptions options)
    : DepthCamera(std::make_shared<const RayCaster>(scene.mesh), scene.floor_z, options) {}

std::vector<float> DepthCamera::clean_depth(Pose2 pose) const {
  const DepthFrame f = frame_for(pose, camera_height(), options_.camera);
  return render(*caster_, f, cast_range(options_), options_.query);
}

DepthCapture DepthCamera::capture(const CaptureRequest& req) const {
  if (options_.noise.enabled && req.rng == nullptr) {
    throw InvalidArgument("DepthCamera::capture: noise is enabled but the request has no rng");
  }
  DepthCapture out;
  DepthFrame& f = out.frame;
  f = frame_for(req.pose, camera_height(), options_.camera);
  f.robot = req.robot;
  f.stamp_s = req.stamp_s;
  f.at_task_view = req.at_task_view;
  // The noise's draws depend on one draw of the request's stream only: they are made while the
  // image renders (a serial stretch otherwise), the same draws as add_depth_noise makes.
  std::vector<double> draws;
  tbb::task_group drawing;
  if (options_.noise.enabled) {
    const std::uint64_t seed = req.rng->engine()();
    const std::size_t pixels = static_cast<std::size_t>(options_.camera.sim_width()) *
                               static_cast<std::size_t>(options_.camera.sim_height());
    drawing.run([&draws, seed, pixels] { draws = depth_noise_draws(seed, pixels); });
  }
  try {
    f.depth = render(*caster_, f, cast_range(options_), options_.query);
    add_bodies(f.depth, f, req.bodies, req.robot, cast_range(options_));
  } catch (...) {
    drawing.wait();  // the task writes `draws`
    throw;
  }
  drawing.wait();
  if (options_.noise.enabled) {
    f.depth = apply_depth_noise(f.depth, options_.camera, options_.noise, draws);
  }
  const float lo = static_cast<float>(options_.min_range);
  const float hi = static_cast<float>(options_.max_range);
  const int w = f.width(), h = f.height();
  std::size_t valid = 0;
  for (float& z : f.depth) {
    if (!(z >= lo && z <= hi)) z = 0.0f;  // also catches +inf (no hit) and NaN
    valid += z > 0.0f;
  }
  out.points.reserve(valid);
  const PixelRays pixel(f);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const double d = f.depth[static_cast<std::size_t>(v) * w + u];
      if (d == 0.0) continue;
      const Vec3 r = pixel.dir(u, v);  // as DepthFrame::point(u, v)
      out.points.push_back({f.origin.x + d * r.x, f.origin.y + d * r.y, f.origin.z + d * r.z});
    }
  }
  return out;
}

std::vector<DepthCapture> DepthCamera::capture_all(std::span<const CaptureRequest> requests) const {
  std::vector<DepthCapture> out(requests.size());
  tbb::parallel_for(std::size_t{0}, requests.size(),
                    [&](std::size_t i) { out[i] = capture(requests[i]); });
  return out;
}

}  // namespace omtscan::sim
