#include "scanner/mapping/map_options.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace omtscan {

void MapOptions::validate() const {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw InvalidArgument(std::string("MapOptions: ") + what);
  };
  require(std::isfinite(scanner_height) && scanner_height > 0.0, "scanner_height must be > 0");
  require(band_min >= 0.0 && band_max > band_min, "need 0 <= band_min < band_max");
  require(robot_radius > 0.0, "robot_radius must be > 0");
  require(overhang_reach >= 0.0 && std::isfinite(overhang_reach), "overhang_reach must be >= 0");
  require(near_obstacle_cost >= 1 && near_obstacle_cost <= 255,
          "near_obstacle_cost must be in [1, 255]");
  if (region) {
    const auto& [x0, y0, x1, y1] = *region;
    require(std::isfinite(x0) && std::isfinite(y0) && std::isfinite(x1) && std::isfinite(y1) &&
                x0 < x1 && y0 < y1,
            "region must be finite with x0 < x1 and y0 < y1");
  }
  require(yaw_bins >= 4, "yaw_bins must be >= 4");
  require(validness_sigma > 0.0, "validness_sigma must be > 0");
  require(d_min > 0.0 && d_max >= d_min && d_inf > d_max, "need 0 < d_min <= d_max < d_inf");
  require(min_range >= 0.0 && max_range > min_range, "need 0 <= min_range < max_range");
  camera.validate();
}

CameraModel camera_model_from_config(const ResolvedConfig& config) {
  const ParamSet& sensor = config.params("sensor");
  CameraModel c;
  c.width = static_cast<int>(sensor.get_int("width"));
  c.height = static_cast<int>(sensor.get_int("height"));
  c.fx = sensor.get_double("fx");
  c.fy = sensor.get_double("fy");
  c.downsample = static_cast<int>(sensor.get_int("downsample"));
  c.validate();
  return c;
}

MapOptions map_options_from_config(const ResolvedConfig& config) {
  const ParamSet& sensor = config.params("sensor");
  const ParamSet& maps = config.params("maps");
  MapOptions o;
  o.scanner_height = sensor.get_double("mount_height");
  o.band_min = maps.get_double("band_min");
  o.band_max = maps.get_double("band_max");
  o.seen_min = maps.get_double("seen_min");
  o.overhang_reach =
      config.params("robots").get_bool("physical") ? maps.get_double("overhang_reach") : 0.0;
  o.robot_radius = config.params("robots").get_double("radius");
  o.near_obstacle_cost = static_cast<int>(maps.get_int("near_obstacle_cost"));
  o.yaw_bins = static_cast<int>(maps.get_int("yaw_bins"));
  o.validness_sigma = maps.get_double("validness_sigma");
  o.d_min = maps.get_double("d_min");
  o.d_max = maps.get_double("d_max");
  o.d_inf = maps.get_double("d_inf");
  o.camera = camera_model_from_config(config);
  o.min_range = sensor.get_double("min_range");
  o.max_range = sensor.get_double("max_range");
  o.validate();
  return o;
}

ScanStateOptions scan_state_options_from_config(const ResolvedConfig& config) {
  const ParamSet& sensor = config.params("sensor");
  const ParamSet& maps = config.params("maps");
  ScanStateOptions o;
  o.occupancy.resolution = maps.get_double("occupancy_resolution");
  o.occupancy.min_range = o.tsdf.min_range = sensor.get_double("min_range");
  o.occupancy.max_range = o.tsdf.max_range = sensor.get_double("max_range");
  o.tsdf.voxel_size = maps.get_double("tsdf_voxel");
  o.tsdf.truncation = maps.get_double("tsdf_truncation");
  o.edge_max_jump = sensor.get_double("edge_filter");
  o.validate();
  return o;
}

}  // namespace omtscan
