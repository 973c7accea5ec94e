#include "robots/sim/depth_noise.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "core/error.hpp"

namespace omtscan::sim {

void DepthNoiseOptions::validate() const {
  auto positive = [](double v, const char* field) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw InvalidArgument(std::string("DepthNoiseOptions.") + field + " must be finite and > 0");
    }
  };
  if (!(pixel_shift_sigma_px >= 0.0) || !std::isfinite(pixel_shift_sigma_px)) {
    throw InvalidArgument("DepthNoiseOptions.pixel_shift_sigma_px must be finite and >= 0");
  }
  positive(baseline_m, "baseline_m");
  positive(disparity_step_px, "disparity_step_px");
  positive(kinect_constant, "kinect_constant");
  if (!(kinect_sigma >= 0.0) || !std::isfinite(kinect_sigma)) {
    throw InvalidArgument("DepthNoiseOptions.kinect_sigma must be finite and >= 0");
  }
}

double quantise_disparity(double z_m, double fx_native, const DepthNoiseOptions& o) {
  if (!(z_m > 0.0) || !std::isfinite(z_m)) return 0.0;
  const double bf = o.baseline_m * fx_native;
  const double steps = std::round(bf / z_m / o.disparity_step_px);
  if (steps <= 0.0) return 0.0;
  return bf / (steps * o.disparity_step_px);
}

double kinect_quantise(double z_m, double standard_normal, const DepthNoiseOptions& o) {
  if (!(z_m > 0.0) || !std::isfinite(z_m)) return 0.0;
  const double z_cm = 100.0 * z_m;
  // (int)(x + 0.5): nearest eighth pixel (see the header for this reading of the formula).
  const double q = std::floor(o.kinect_constant / z_cm + o.kinect_sigma * standard_normal + 0.5);
  if (q <= 0.0) return 0.0;
  return o.kinect_constant / q / 100.0;
}

namespace {

bool has_return(float z) { return z > 0.0f && std::isfinite(z); }

// Bilinear read at continuous pixel coordinates (pixel centres at integers). When a tap with
// weight is a miss, mixing it in would invent a depth, so the nearest tap is used instead.
double bilinear(std::span<const float> img, int w, int h, double x, double y) {
  x = std::clamp(x, 0.0, static_cast<double>(w - 1));
  y = std::clamp(y, 0.0, static_cast<double>(h - 1));
  const int x0 = std::min(static_cast<int>(x), w - 1), y0 = std::min(static_cast<int>(y), h - 1);
  const int x1 = std::min(x0 + 1, w - 1), y1 = std::min(y0 + 1, h - 1);
  const double fx = x - x0, fy = y - y0;
  const float z00 = img[static_cast<std::size_t>(y0) * w + x0];
  const float z10 = img[static_cast<std::size_t>(y0) * w + x1];
  const float z01 = img[static_cast<std::size_t>(y1) * w + x0];
  const float z11 = img[static_cast<std::size_t>(y1) * w + x1];
  const bool all = has_return(z00) && has_return(z10) && has_return(z01) && has_return(z11);
  if (all) {
    return (1 - fy) * ((1 - fx) * z00 + fx * z10) + fy * ((1 - fx) * z01 + fx * z11);
  }
  const int xn = fx < 0.5 ? x0 : x1, yn = fy < 0.5 ? y0 : y1;
  const float zn = img[static_cast<std::size_t>(yn) * w + xn];
  return has_return(zn) ? zn : 0.0;
}

}  // namespace

std::vector<float> add_depth_noise(std::span<const float> clean, const CameraModel& camera,
                                   const DepthNoiseOptions& o, Rng& rng) {
  const int w = camera.sim_width(), h = camera.sim_height();
  if (clean.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h)) {
    throw InvalidArgument("add_depth_noise: image has " + std::to_string(clean.size()) +
                          " pixels, the camera " + std::to_string(w) + " x " + std::to_string(h));
  }
  std::vector<float> out(clean.size(), 0.0f);
  const double shift_sigma = o.pixel_shift_sigma_px / camera.downsample;
  // One distribution object for the whole image: it keeps the second value of each polar pair.
  std::normal_distribution<double> normal(0.0, 1.0);
  auto& engine = rng.engine();
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const double dx = shift_sigma * normal(engine);
      const double dy = shift_sigma * normal(engine);
      const double n = normal(engine);
      const double z = bilinear(clean, w, h, u + dx, v + dy);
      if (!(z > 0.0)) continue;
      const double zq = quantise_disparity(z, camera.fx, o);
      out[static_cast<std::size_t>(v) * w + u] = static_cast<float>(kinect_quantise(zq, n, o));
    }
  }
  return out;
}

}  // namespace omtscan::sim
