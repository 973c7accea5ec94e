#include <gtest/gtest.h>

#include "scanner/loop/run_config.hpp"

namespace omtscan {
namespace {

TEST(RunConfig, DefaultsMatchDesignTable) {
  const ResolvedConfig c = default_config(run_config_schema());
  EXPECT_DOUBLE_EQ(c.params("robots").get_double("speed"), 0.3);
  EXPECT_DOUBLE_EQ(c.params("robots").get_double("radius"), 0.18);
  EXPECT_DOUBLE_EQ(c.params("sensor").get_double("mount_height"), 1.1);
  EXPECT_DOUBLE_EQ(c.params("sensor").get_double("fx"), 570.3);
  EXPECT_EQ(c.params("sensor").get_int("downsample"), 4);
  EXPECT_DOUBLE_EQ(c.params("maps").get_double("occupancy_resolution"), 0.1);
  EXPECT_DOUBLE_EQ(c.params("maps").get_double("tsdf_voxel"), 0.05);
  EXPECT_EQ(c.params("maps").get_int("yaw_bins"), 72);
  EXPECT_DOUBLE_EQ(c.params("maps").get_double("validness_sigma"), 0.6);
  EXPECT_DOUBLE_EQ(c.params("loop").get_double("horizon_s"), 15.0);
  EXPECT_DOUBLE_EQ(c.params("loop").get_double("termination_threshold"), 1.5);
}

TEST(RunConfig, EveryFamilyHasASection) {
  const ConfigSchema s = run_config_schema();
  for (const char* name :
       {"tasks", "assignment", "routing", "dispatch", "smoothing", "coordination"}) {
    ASSERT_NE(s.find(name), nullptr) << name;
    EXPECT_TRUE(s.find(name)->is_family) << name;
  }
  EXPECT_EQ(all_families().size(), 6u);
}

}  // namespace
}  // namespace omtscan
