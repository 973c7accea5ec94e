// The ground-truth world a simulation runs in: a labelled triangle mesh (z up, metres, floor at
// z = 0), where robots may start, and what is known of its floor. Scenes are made by the
// procedural generator, the hand-made builders, or loaded from mesh files and Gazebo worlds.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/vec3.hpp"

namespace omtscan {

enum class SurfaceLabel : std::uint8_t { kUnknown = 0, kWall, kFloor, kCeiling, kFurniture, kDoor };

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<SurfaceLabel> labels;  // one per triangle

  std::size_t triangle_count() const { return triangles.size(); }
  bool empty() const { return triangles.empty(); }
};

struct Bounds3 {
  Vec3 lo{};
  Vec3 hi{};
};

struct Scene {
  std::string name;  // "builtin:empty_square", "apartment:7:120", a file path, ...
  TriangleMesh mesh;
  double floor_z = 0.0;              // height of the walkable floor
  std::vector<Point2> start_points;  // robots start within robots.start_spread of one of these
};

}  // namespace omtscan
