// Kinect-style depth noise after Handa et al. 2014 (ICL-NUIM), as in their simkinect code:
//   1. every pixel reads the clean image at a random sub-pixel offset, N(0, 0.5^2) native px per
//      axis, by bilinear interpolation;
//   2. the depth becomes a disparity d = b f / Z (baseline b = 0.075 m, f = native fx in px),
//      rounded to 1/8 px, and back: Z = b f / d_q;
//   3. Z' = 35130 / round(35130 / Z_cm + N(0,1) / 6 + 0.5) / 100.
//
// Reading of step 3 (units): Z_cm is the depth in centimetres; 35130 ~= 8 px^-1 x 7.5 cm x 585 px,
// so 35130 / Z_cm is the disparity in eighths of a pixel of the Kinect's IR camera, N(0,1)/6 is a
// Gaussian jitter of 1/6 of an eighth pixel, the integer is the quantised disparity, and
// 35130 / q is a depth in cm again, / 100 -> metres. "round(x + 0.5)" is read as the integer part
// of x + 0.5 (C's (int)(x + 0.5), the original ICL-NUIM code), i.e. rounding to the nearest
// eighth pixel. Applying a true round() after adding 0.5 (as numpy ports do) would shift every
// disparity up by half a step, a systematic bias toward the camera of Z^2 / 702.6 m (1.3 cm at
// 3 m), contradicting the unbiased noise the model is meant to produce. Z_cm is not rounded to
// whole centimetres first (simkinect does, an artefact of its integer depth images).
//
// The result's statistics: mean error ~0 over a range of depths, spread proportional to Z^2
// (quantisation steps of Z^2 / 342 m and Z^2 / 351 m: std about 1.3e-3 Z^2, 5 mm at 2 m).
// For one exact depth the quantisation is deterministic up to the small jitter; the two grids beat
// with a period of about 38 disparity steps, so statistics need a spread of depths.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/rng.hpp"
#include "scanner/mapping/camera_model.hpp"

namespace omtscan::sim {

struct DepthNoiseOptions {
  bool enabled = true;
  double pixel_shift_sigma_px = 0.5;  // native sensor pixels; divided by the simulation downsample
  double baseline_m = 0.075;
  double disparity_step_px = 0.125;  // 1/8 px
  double kinect_constant = 35130.0;  // cm x eighth-pixels
  double kinect_sigma = 1.0 / 6.0;   // in eighth-pixels
  /// Throws InvalidArgument naming the broken field.
  void validate() const;
};

/// Standard normal draws for the per-pixel noise: Marsaglia & Tsang's ziggurat over xoshiro256**
/// (Blackman & Vigna), seeded from one draw of an omtscan::Rng; several times faster than
/// std::normal_distribution over mt19937_64, which matters at three draws per pixel.
class NormalStream {
 public:
  explicit NormalStream(std::uint64_t seed);
  double operator()();
  double uniform();  // [0, 1), 53 bits

 private:
  std::uint64_t next();
  std::uint64_t s_[4]{};
};

/// Step 2: depth (m) through a disparity quantised to disparity_step_px at focal length fx_native.
double quantise_disparity(double z_m, double fx_native, const DepthNoiseOptions& options);

/// Step 3 with a given standard-normal draw; returns 0 when the disparity rounds to <= 0.
double kinect_quantise(double z_m, double standard_normal, const DepthNoiseOptions& options);

/// Applies steps 1-3 to a clean depth image (row-major, metres along the optical axis, values <= 0
/// or non-finite mean "no return"). Takes one 64-bit draw from `rng` per image and draws the
/// three normals per pixel (row-major) from a fast generator seeded with it, so the same stream
/// gives the same image. Output pixels with no return are 0. Range limits are the caller's (the
/// camera applies them after the noise).
std::vector<float> add_depth_noise(std::span<const float> clean, const CameraModel& camera,
                                   const DepthNoiseOptions& options, Rng& rng);

/// The two halves of add_depth_noise, so that the draws can be made while the image renders: the
/// seed is the one draw add_depth_noise takes from its rng, `pixels` the image's size.
std::vector<double> depth_noise_draws(std::uint64_t seed, std::size_t pixels);
std::vector<float> apply_depth_noise(std::span<const float> clean, const CameraModel& camera,
                                     const DepthNoiseOptions& options,
                                     std::span<const double> draws);

}  // namespace omtscan::sim
