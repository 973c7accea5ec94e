#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "robots/sim/depth_camera.hpp"
#include "robots/sim/depth_noise.hpp"
#include "tests/sim/sensing_fixtures.hpp"

namespace omtscan::sim {
namespace {

constexpr double kFx = 570.3;
// Quantisation steps of the two stages (m) at depth z: Z^2 / (8 b f) and Z^2 * 100 / 35130.
double disparity_step(double z) {
  return z * z / (kFx * 0.075 / 0.125);
}
double kinect_step(double z) {
  return z * z * 100.0 / 35130.0;
}
// Predicted spread: two independent uniform quantisation errors.
double predicted_std(double z) {
  return std::sqrt((std::pow(disparity_step(z), 2) + std::pow(kinect_step(z), 2)) / 12.0);
}

struct Stats {
  double mean = 0.0;
  double std = 0.0;
};
Stats stats(const std::vector<double>& e) {
  Stats s;
  for (double x : e) s.mean += x;
  s.mean /= static_cast<double>(e.size());
  for (double x : e) s.std += (x - s.mean) * (x - s.mean);
  s.std = std::sqrt(s.std / static_cast<double>(e.size() - 1));
  return s;
}

TEST(DepthNoise, NormalStreamIsStandardNormal) {
  NormalStream a(17), b(17), c(18);
  constexpr int kN = 1000000;
  double sum = 0, sum2 = 0, sum4 = 0;
  int below[5] = {0, 0, 0, 0, 0};
  const double at[5] = {-2.0, -1.0, 0.0, 0.5, 3.6};  // the last point is in the ziggurat's tail
  int same = 0, differ = 0;
  for (int i = 0; i < kN; ++i) {
    const double x = a();
    same += x == b();
    differ += x != c();
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
    for (int k = 0; k < 5; ++k) below[k] += x < at[k];
  }
  EXPECT_EQ(same, kN);
  EXPECT_GT(differ, kN - 10);
  EXPECT_NEAR(sum / kN, 0.0, 0.005);
  EXPECT_NEAR(sum2 / kN, 1.0, 0.005);
  EXPECT_NEAR(sum4 / kN, 3.0, 0.05);
  for (int k = 0; k < 5; ++k) {
    const double cdf = 0.5 * std::erfc(-at[k] / std::sqrt(2.0));
    EXPECT_NEAR(static_cast<double>(below[k]) / kN, cdf, 0.0025) << "at " << at[k];
  }
  EXPECT_GT(kN - below[4], 60);  // P(x > 3.6) = 1.6e-4: the tail is sampled
}

TEST(DepthNoise, QuantisationStaysWithinHalfAStep) {
  const DepthNoiseOptions o;
  for (double z = 0.2; z <= 3.2; z += 0.0137) {
    EXPECT_LE(std::abs(quantise_disparity(z, kFx, o) - z), 0.5 * disparity_step(z) * 1.01 + 1e-9)
        << z;
    EXPECT_LE(std::abs(kinect_quantise(z, 0.0, o) - z), 0.5 * kinect_step(z) * 1.01 + 1e-9) << z;
  }
  // A large draw moves the disparity by a whole step: the depth moves by about one step.
  const double z = 2.0, base = kinect_quantise(z, 0.0, o);
  EXPECT_GT(std::abs(kinect_quantise(z, 6.0, o) - base), 0.5 * kinect_step(z));
  EXPECT_EQ(kinect_quantise(0.0, 0.0, o), 0.0);
  EXPECT_EQ(kinect_quantise(std::numeric_limits<double>::infinity(), 0.0, o), 0.0);
}

// Over depths spread around each distance (+-15%, more than one period of the beat between the
// two quantisers' grids) the error has no bias and a spread ~ Z^2.
TEST(DepthNoise, PointStatisticsBiasFreeAndGrowingWithZSquared) {
  const DepthNoiseOptions o;
  Rng rng(11);
  std::vector<double> ratio;
  for (double z0 : {0.5, 1.0, 1.5, 2.0, 2.5, 3.0}) {
    std::vector<double> err;
    for (int i = 0; i < 20000; ++i) {
      const double z = z0 * (1.0 + rng.uniform(-0.15, 0.15));
      err.push_back(kinect_quantise(quantise_disparity(z, kFx, o), rng.normal(), o) - z);
    }
    const Stats s = stats(err);
    EXPECT_LT(std::abs(s.mean), 0.1 * kinect_step(z0)) << "z = " << z0;
    EXPECT_GT(s.std, 0.85 * predicted_std(z0)) << "z = " << z0;
    EXPECT_LT(s.std, 1.3 * predicted_std(z0)) << "z = " << z0;
    ratio.push_back(s.std / (z0 * z0));
  }
  for (double r : ratio) EXPECT_NEAR(r / ratio.front(), 1.0, 0.2);
}

// The camera applies the same model: facing a wall at random distances around each distance,
// the per-pixel errors have the same statistics.
TEST(DepthNoise, ImageStatisticsFacingAWall) {
  const Scene s = test::box_room(-6, -6, 6, 6);
  DepthCameraOptions clean_opt;
  clean_opt.noise.enabled = false;
  clean_opt.camera.downsample = 16;  // 40 x 30: many frames, cheaply
  DepthCameraOptions noisy_opt = clean_opt;
  noisy_opt.noise.enabled = true;
  const DepthCamera clean_cam(s, clean_opt);
  const DepthCamera noisy_cam(s, noisy_opt);
  Rng rng(5), place(6);
  std::vector<double> ratio;
  for (double dist : {1.0, 1.5, 2.0, 2.5}) {
    std::vector<double> err;
    for (int k = 0; k < 150; ++k) {
      const Pose2 pose{6.0 - dist * (1.0 + place.uniform(-0.15, 0.15)), place.uniform(-1, 1), 0.0};
      const auto a = clean_cam.capture({pose, 0, 0.0, false, nullptr});
      const auto b = noisy_cam.capture({pose, 0, 0.0, false, &rng});
      for (int v = 6; v < 24; ++v) {  // the wall between floor and ceiling
        for (int u = 0; u < 40; ++u) {
          const std::size_t i = static_cast<std::size_t>(v) * 40 + u;
          if (a.frame.depth[i] > 0 && b.frame.depth[i] > 0)
            err.push_back(b.frame.depth[i] - a.frame.depth[i]);
        }
      }
    }
    ASSERT_GT(err.size(), 100000u);
    const Stats st = stats(err);
    EXPECT_LT(std::abs(st.mean), 0.12 * kinect_step(dist)) << "at " << dist << " m";
    EXPECT_GT(st.std, 0.8 * predicted_std(dist)) << "at " << dist << " m";
    EXPECT_LT(st.std, 1.35 * predicted_std(dist)) << "at " << dist << " m";
    ratio.push_back(st.std / (dist * dist));
  }
  for (double r : ratio) EXPECT_NEAR(r / ratio.front(), 1.0, 0.3);
}

TEST(DepthNoise, PixelShiftBlursEdgesNotFlatWalls) {
  // A wall with a box in front: the noise-free edge stays an edge, shifted reads near the edge
  // take depths of either side (or in between), never outside the two depths' range.
  Scene s = test::box_room(-6, -6, 5, 6);
  test::add_box(s.mesh, {3.5, -0.3, 0.0}, {3.6, 5.0, 2.6});  // 1 m ahead, covering the left
  DepthNoiseOptions only_shift;
  only_shift.disparity_step_px = 1e-9;  // effectively no quantisation
  only_shift.kinect_constant = 1e9;
  only_shift.kinect_sigma = 0.0;
  only_shift.pixel_shift_sigma_px = 4.0;  // exaggerated
  DepthCameraOptions clean_opt;
  clean_opt.noise.enabled = false;
  const DepthCamera cam(s, clean_opt);
  const auto clean = cam.clean_depth({2.5, 0.0, 0.0});  // wall 2.5 m ahead
  Rng rng(1);
  const auto noisy = add_depth_noise(clean, clean_opt.camera, only_shift, rng);
  int changed = 0;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    if (!std::isfinite(clean[i])) {
      continue;
    }
    EXPECT_GE(noisy[i], 1.0 - 1e-3);
    EXPECT_LE(noisy[i], 2.5 + 1e-3);
    changed += std::abs(noisy[i] - clean[i]) > 0.1;
  }
  EXPECT_GT(changed, 0);
  EXPECT_LT(changed, 400);  // only around the box's edge (column ~122)
  // The flat wall facing the camera (right of the box) is unchanged.
  for (int v = 0; v < 120; ++v) {
    for (int u = 126; u < 160; ++u)
      EXPECT_NEAR(noisy[static_cast<std::size_t>(v) * 160 + u], 2.5, 1e-4);
  }
}

TEST(DepthNoise, ImageModelIsTheComposedSteps) {
  // Without the random parts the image model is exactly step 3 after step 2, pixel by pixel.
  CameraModel cam;
  std::vector<float> img(160 * 120);
  for (std::size_t i = 0; i < img.size(); ++i)
    img[i] = static_cast<float>(0.15 + 3.2 * i / img.size());
  DepthNoiseOptions o;
  o.pixel_shift_sigma_px = 0.0;
  o.kinect_sigma = 0.0;
  Rng rng(1);
  const auto out = add_depth_noise(img, cam, o, rng);
  for (std::size_t i = 0; i < img.size(); ++i) {
    EXPECT_NEAR(out[i], kinect_quantise(quantise_disparity(img[i], cam.fx, o), 0.0, o), 1e-6) << i;
  }
}

// The camera makes the draws while the image renders: the two halves give add_depth_noise's image
// bit for bit from the same stream, which they advance by the same one draw.
TEST(DepthNoise, DrawsThenApplyIsAddDepthNoise) {
  CameraModel cam;
  std::vector<float> img(160 * 120);
  for (std::size_t i = 0; i < img.size(); ++i)
    img[i] = static_cast<float>(0.3 + 2.5 * ((i * 7919) % img.size()) / img.size());
  const DepthNoiseOptions o;
  Rng a(11), b(11);
  const std::vector<float> whole = add_depth_noise(img, cam, o, a);
  const std::vector<double> draws = depth_noise_draws(b.engine()(), img.size());
  const std::vector<float> halves = apply_depth_noise(img, cam, o, draws);
  ASSERT_EQ(whole.size(), halves.size());
  int moved = 0;
  for (std::size_t i = 0; i < img.size(); ++i) {
    EXPECT_EQ(whole[i], halves[i]) << i;
    moved += whole[i] != img[i];
  }
  EXPECT_GT(moved, static_cast<int>(img.size()) / 2);  // the noise did something
  EXPECT_EQ(a.engine()(), b.engine()());
  EXPECT_THROW(apply_depth_noise(img, cam, o, std::span<const double>(draws).first(10)),
               InvalidArgument);
}

TEST(DepthNoise, MissesStayMissesAndSizesAreChecked) {
  CameraModel cam;
  cam.downsample = 40;  // 16 x 12
  std::vector<float> img(16 * 12, std::numeric_limits<float>::infinity());
  img[5] = 0.0f;
  Rng rng(3);
  const DepthNoiseOptions o;
  for (float d : add_depth_noise(img, cam, o, rng)) EXPECT_EQ(d, 0.0f);
  img.pop_back();
  EXPECT_THROW(add_depth_noise(img, cam, o, rng), InvalidArgument);
  DepthNoiseOptions bad;
  bad.pixel_shift_sigma_px = -1;
  EXPECT_THROW(bad.validate(), InvalidArgument);
}

}  // namespace
}  // namespace omtscan::sim
