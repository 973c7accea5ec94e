#include "scanner/mapping/camera_model.hpp"

#include <cmath>

#include "core/error.hpp"

namespace omtscan {

double CameraModel::hfov() const {
  return 2.0 * std::atan(0.5 * width / fx);
}
double CameraModel::vfov() const {
  return 2.0 * std::atan(0.5 * height / fy);
}

void CameraModel::validate() const {
  if (width <= 0 || height <= 0) throw InvalidArgument("CameraModel: width and height must be > 0");
  if (!(fx > 0.0) || !(fy > 0.0)) throw InvalidArgument("CameraModel: fx and fy must be > 0");
  if (downsample < 1 || width / downsample < 1 || height / downsample < 1) {
    throw InvalidArgument("CameraModel: downsample must be >= 1 and leave at least one pixel");
  }
}

}  // namespace omtscan
