#include "robots/sim/depth_noise.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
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

namespace {

// floor(x) for 0 <= x < 2^62 without a libm call (the hot loop runs it twice per pixel).
double floor_nonneg(double x) {
  return static_cast<double>(static_cast<std::int64_t>(x));
}
constexpr double kMaxSteps = 4.0e18;

// Steps 2 and 3 with the constants folded: with K = b f / step and C' = 35130 / 100,
//   r = round(K / Z), Z_q = K / r, q = floor(C' / Z_q + s n + 0.5) = floor(C' r / K + s n + 0.5),
//   Z' = C' / q,
// two divisions per pixel instead of six.
struct Quantiser {
  double k, c, c_over_k, sigma;
  Quantiser(double fx_native, const DepthNoiseOptions& o)
      : k(o.baseline_m * fx_native / o.disparity_step_px),
        c(o.kinect_constant / 100.0),
        c_over_k(c / k),
        sigma(o.kinect_sigma) {}
  double steps(double z) const {
    const double a = k / z + 0.5;
    return a < kMaxSteps ? floor_nonneg(a) : 0.0;
  }
  double disparity_only(double z) const {
    if (!(z > 0.0) || !std::isfinite(z)) return 0.0;
    const double r = steps(z);
    return r > 0.0 ? k / r : 0.0;
  }
  double kinect_only(double z, double n) const {
    if (!(z > 0.0) || !std::isfinite(z)) return 0.0;
    const double d = c / z + sigma * n + 0.5;
    return d >= 1.0 && d < kMaxSteps ? c / floor_nonneg(d) : 0.0;
  }
  double both(double z, double n) const {
    if (!(z > 0.0) || !std::isfinite(z)) return 0.0;
    const double r = steps(z);
    if (!(r > 0.0)) return 0.0;
    const double d = r * c_over_k + sigma * n + 0.5;
    return d >= 1.0 && d < kMaxSteps ? c / floor_nonneg(d) : 0.0;
  }
};

}  // namespace

double quantise_disparity(double z_m, double fx_native, const DepthNoiseOptions& o) {
  return Quantiser(fx_native, o).disparity_only(z_m);
}

double kinect_quantise(double z_m, double standard_normal, const DepthNoiseOptions& o) {
  // (int)(x + 0.5): nearest eighth pixel (see the header for this reading of the formula).
  return Quantiser(1.0, o).kinect_only(z_m, standard_normal);  // step 3 needs no focal length
}

namespace {

bool has_return(float z) {
  return z > 0.0f && std::isfinite(z);
}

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

// Marsaglia & Tsang's ziggurat tables (128 strips), built once.
struct ZigguratTables {
  std::array<std::uint32_t, 128> k{};
  std::array<double, 128> w{};
  std::array<double, 128> f{};
  ZigguratTables() {
    const double m1 = 2147483648.0;  // 2^31
    const double vn = 9.91256303526217e-3;
    double dn = 3.442619855899, tn = dn;
    const double q = vn / std::exp(-0.5 * dn * dn);
    k[0] = static_cast<std::uint32_t>((dn / q) * m1);
    k[1] = 0;
    w[0] = q / m1;
    w[127] = dn / m1;
    f[0] = 1.0;
    f[127] = std::exp(-0.5 * dn * dn);
    for (int i = 126; i >= 1; --i) {
      dn = std::sqrt(-2.0 * std::log(vn / dn + std::exp(-0.5 * dn * dn)));
      k[i + 1] = static_cast<std::uint32_t>((dn / tn) * m1);
      tn = dn;
      f[i] = std::exp(-0.5 * dn * dn);
      w[i] = dn / m1;
    }
  }
};

const ZigguratTables& tables() {
  static const ZigguratTables t;
  return t;
}

}  // namespace

NormalStream::NormalStream(std::uint64_t seed) {
  for (auto& w : s_) {  // splitmix64, as the xoshiro authors recommend for seeding
    std::uint64_t z = (seed += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    w = z ^ (z >> 31);
  }
}

std::uint64_t NormalStream::next() {
  auto rotl = [](std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); };
  const std::uint64_t r = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return r;
}

double NormalStream::uniform() {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

double NormalStream::operator()() {
  const ZigguratTables& z = tables();
  for (;;) {
    const auto hz = static_cast<std::int32_t>(static_cast<std::uint32_t>(next() >> 32));
    const int iz = hz & 127;
    const std::uint32_t mag = hz < 0 ? static_cast<std::uint32_t>(-static_cast<std::int64_t>(hz))
                                     : static_cast<std::uint32_t>(hz);
    const double x = hz * z.w[iz];
    if (mag < z.k[iz]) return x;  // inside the strip's rectangle: ~99% of draws
    if (iz == 0) {                // the tail beyond r
      constexpr double r = 3.442619855899;
      double tx, ty;
      do {
        tx = -std::log(1.0 - uniform()) / r;
        ty = -std::log(1.0 - uniform());
      } while (ty + ty < tx * tx);
      return hz > 0 ? r + tx : -r - tx;
    }
    if (z.f[iz] + uniform() * (z.f[iz - 1] - z.f[iz]) < std::exp(-0.5 * x * x)) return x;
  }
}

std::vector<float> add_depth_noise(std::span<const float> clean, const CameraModel& camera,
                                   const DepthNoiseOptions& o, Rng& rng) {
  const int w = camera.sim_width(), h = camera.sim_height();
  if (clean.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h)) {
    throw InvalidArgument("add_depth_noise: image has " + std::to_string(clean.size()) +
                          " pixels, the camera " + std::to_string(w) + " x " + std::to_string(h));
  }
  const std::uint64_t seed = rng.engine()();  // one draw of the caller's stream per image
  return apply_depth_noise(clean, camera, o, depth_noise_draws(seed, clean.size()));
}

std::vector<double> depth_noise_draws(std::uint64_t seed, std::size_t pixels) {
  // Three per pixel, in pixel order.
  NormalStream normal(seed);
  std::vector<double> draws(3 * pixels);
  for (double& d : draws) d = normal();
  return draws;
}

std::vector<float> apply_depth_noise(std::span<const float> clean, const CameraModel& camera,
                                     const DepthNoiseOptions& o, std::span<const double> draws) {
  const int w = camera.sim_width(), h = camera.sim_height();
  if (clean.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h) ||
      draws.size() != 3 * clean.size()) {
    throw InvalidArgument("apply_depth_noise: image has " + std::to_string(clean.size()) +
                          " pixels and " + std::to_string(draws.size()) + " draws, the camera " +
                          std::to_string(w) + " x " + std::to_string(h));
  }
  std::vector<float> out(clean.size(), 0.0f);
  const double shift_sigma = o.pixel_shift_sigma_px / camera.downsample;
  const Quantiser quant(camera.fx, o);
  // The pixels row by row on both cores.
  tbb::parallel_for(0, h, [&](int v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const double dx = shift_sigma * draws[3 * i];
      const double dy = shift_sigma * draws[3 * i + 1];
      const double n = draws[3 * i + 2];
      const double z = bilinear(clean, w, h, u + dx, v + dy);
      if (!(z > 0.0)) continue;
      out[i] = static_cast<float>(quant.both(z, n));
    }
  });
  return out;
}

}  // namespace omtscan::sim
