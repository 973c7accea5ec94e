// Pinhole depth camera intrinsics (Xtion / Kinect v1 by default) at a simulation downsample.
#pragma once

#include "core/geometry.hpp"

namespace omtscan {

struct CameraModel {
  int width = 640;  // native
  int height = 480;
  double fx = 570.3;  // native focal lengths, px
  double fy = 570.3;
  int downsample = 4;  // simulate at 160 x 120 by default

  int sim_width() const { return width / downsample; }
  int sim_height() const { return height / downsample; }
  double sim_fx() const { return fx / downsample; }
  double sim_fy() const { return fy / downsample; }
  double sim_cx() const { return 0.5 * sim_width(); }
  double sim_cy() const { return 0.5 * sim_height(); }
  /// Full horizontal / vertical field of view, radians (58 x 45 deg at the defaults).
  double hfov() const;
  double vfov() const;
  /// Throws InvalidArgument naming the broken field.
  void validate() const;
};

}  // namespace omtscan
