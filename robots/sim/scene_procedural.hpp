// Seeded procedural apartments (35-300 m^2) for the benchmark: a rectangular footprint split into
// rooms by recursive partition, 0.9 m doors joining all rooms (a spanning tree plus a few loops),
// walls 0.1 m thick and 2.6 m high, furniture as boxes (beds, tables, sofas, shelves, cabinets,
// wardrobes, chairs) against walls and in rooms, floor and ceiling, and a start point.
//
// Same seed and area, same scene, byte for byte, on every platform: all draws come from the raw
// 64-bit output of omtscan::Rng's engine (not std:: distributions, whose algorithms differ between
// standard libraries). Every room stays reachable by a robot of the given radius (checked with
// 0.1 m to spare): a furniture piece that would cut off part of the free floor is not placed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "robots/sim/scene.hpp"

namespace omtscan {

struct ApartmentOptions {
  double wall_thickness = 0.1;
  double wall_height = 2.6;
  double door_width = 0.9;
  double door_height = 2.0;
  double min_room_side = 2.4;      // partition never makes a room narrower than this
  double furniture_density = 1.0;  // 0: empty rooms; 1: typical; 2: cluttered
  double loop_probability = 0.3;   // chance that an extra door (a loop) joins two adjacent rooms
  double robot_radius = 0.18;      // connectivity is kept at this clearance plus 0.1 m
};

struct Rect2 {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  double area() const { return width() * height(); }
  Point2 center() const { return {(x0 + x1) / 2, (y0 + y1) / 2}; }
  bool contains(Point2 p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
  bool overlaps(const Rect2& o, double gap = 0.0) const {
    return x0 < o.x1 + gap && o.x0 < x1 + gap && y0 < o.y1 + gap && o.y0 < y1 + gap;
  }
};

struct ApartmentRoom {
  Rect2 rect;        // floor inside the walls
  std::string kind;  // living, bedroom, kitchen, office, bath
};

struct ApartmentDoor {
  Point2 center;              // middle of the opening, on the wall's centre line
  bool wall_along_x = false;  // the wall runs along x (the opening spans x)
  int room_a = -1, room_b = -1;
  bool loop = false;  // an extra door beyond the spanning tree
};

struct ApartmentLayout {
  double target_area_m2 = 0;
  double floor_area_m2 = 0;  // sum of the rooms' floor rectangles
  std::vector<ApartmentRoom> rooms;
  std::vector<ApartmentDoor> doors;
  std::vector<Rect2> furniture;  // footprints
  Scene scene;
};

/// The full layout (rooms, doors, furniture footprints) and its scene. Throws InvalidArgument for
/// an area outside [35, 2000] m^2 or options out of range.
ApartmentLayout generate_apartment(std::uint64_t seed, double target_area_m2,
                                   const ApartmentOptions& options = {});

/// The scene only, named "apartment:SEED:AREA".
Scene apartment(std::uint64_t seed, double target_area_m2, const ApartmentOptions& options = {});

inline constexpr double kApartmentMinArea = 35.0;
inline constexpr double kApartmentMaxArea = 2000.0;  // a 1000 m^2 office floor (issue 22)

}  // namespace omtscan
