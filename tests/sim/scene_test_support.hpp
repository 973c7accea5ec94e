// Helpers for the scene tests: a scratch folder per test and small file writers.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "robots/sim/mesh_builder.hpp"
#include "robots/sim/scene.hpp"

namespace omtscan::test {

/// A fresh folder removed when the object goes out of scope.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ =
        std::filesystem::temp_directory_path() / ("omtscan_scenes_" + std::to_string(::getpid()) +
                                                  "_" + (info ? std::string(info->name()) : "x"));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& rel) const { return path_ / rel; }

 private:
  std::filesystem::path path_;
};

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

/// Signed volume by the divergence theorem: positive for a closed, outward-facing mesh.
inline double signed_volume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

inline double extent_x(const Bounds3& b) {
  return b.hi.x - b.lo.x;
}
inline double extent_y(const Bounds3& b) {
  return b.hi.y - b.lo.y;
}
inline double extent_z(const Bounds3& b) {
  return b.hi.z - b.lo.z;
}

}  // namespace omtscan::test
