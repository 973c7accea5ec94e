// A dense 2D grid over the floor plane with world <-> cell transforms.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "core/error.hpp"
#include "core/geometry.hpp"

namespace omtscan {

struct Cell {
  int ix = 0;
  int iy = 0;
  bool operator==(const Cell&) const = default;
};

/// Placement of a grid: the world position of the corner of cell (0, 0), the cell size, the size.
struct GridGeometry {
  Point2 origin{};          // world coordinates of the lower-left corner of cell (0, 0)
  double resolution = 0.1;  // cell edge length in metres
  int width = 0;            // cells along x
  int height = 0;           // cells along y

  bool in_bounds(Cell c) const { return c.ix >= 0 && c.iy >= 0 && c.ix < width && c.iy < height; }
  std::size_t size() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
  std::size_t index(Cell c) const {
    return static_cast<std::size_t>(c.iy) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(c.ix);
  }
  Cell cell_of_index(std::size_t i) const {
    return {static_cast<int>(i % static_cast<std::size_t>(width)),
            static_cast<int>(i / static_cast<std::size_t>(width))};
  }
  /// The cell containing a world point (may be out of bounds). Indices saturate at +-2^30, so a
  /// far-away or NaN point lands out of bounds instead of overflowing the cast (undefined).
  Cell world_to_cell(Point2 p) const {
    return {saturated_index((p.x - origin.x) / resolution),
            saturated_index((p.y - origin.y) / resolution)};
  }
  static int saturated_index(double v) {
    constexpr double kLimit = 1 << 30;
    if (!(v > -kLimit)) return -(1 << 30);
    if (v >= kLimit) return 1 << 30;
    return static_cast<int>(std::floor(v));
  }
  /// Continuous cell coordinates: cell centres sit at integer + 0.5.
  Point2 world_to_grid(Point2 p) const { return (p - origin) / resolution; }
  /// The world position of a cell's centre.
  Point2 cell_center(Cell c) const {
    return {origin.x + (c.ix + 0.5) * resolution, origin.y + (c.iy + 0.5) * resolution};
  }
  std::optional<Cell> checked_cell(Point2 p) const {
    Cell c = world_to_cell(p);
    if (!in_bounds(c)) return std::nullopt;
    return c;
  }
  bool operator==(const GridGeometry&) const = default;
};

template <class T>
class Grid2D {
 public:
  Grid2D() = default;
  Grid2D(GridGeometry geometry, T fill = T{})
      : geom_(checked(geometry)), data_(geometry.size(), fill) {}

  const GridGeometry& geometry() const { return geom_; }
  int width() const { return geom_.width; }
  int height() const { return geom_.height; }
  double resolution() const { return geom_.resolution; }
  std::size_t size() const { return data_.size(); }
  bool in_bounds(Cell c) const { return geom_.in_bounds(c); }

  /// Unchecked access (hot loops).
  T& operator[](Cell c) { return data_[geom_.index(c)]; }
  const T& operator[](Cell c) const { return data_[geom_.index(c)]; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }

  /// Checked access: throws InvalidArgument outside the grid.
  T& at(Cell c) {
    check(c);
    return data_[geom_.index(c)];
  }
  const T& at(Cell c) const {
    check(c);
    return data_[geom_.index(c)];
  }
  /// The value under a world point, or fallback outside the grid.
  T value_at(Point2 p, T fallback) const {
    const Cell c = geom_.world_to_cell(p);
    return in_bounds(c) ? data_[geom_.index(c)] : fallback;
  }

  std::vector<T>& data() { return data_; }
  const std::vector<T>& data() const { return data_; }
  void fill(T v) { std::fill(data_.begin(), data_.end(), v); }

 private:
  static GridGeometry checked(const GridGeometry& g) {
    if (g.width < 0 || g.height < 0 || !(g.resolution > 0.0)) {
      throw InvalidArgument("Grid2D: width and height must be >= 0 and resolution > 0");
    }
    return g;
  }
  void check(Cell c) const {
    if (!in_bounds(c)) {
      throw InvalidArgument("Grid2D: cell (" + std::to_string(c.ix) + ", " + std::to_string(c.iy) +
                            ") outside " + std::to_string(geom_.width) + " x " +
                            std::to_string(geom_.height));
    }
  }
  GridGeometry geom_{};
  std::vector<T> data_;
};

}  // namespace omtscan
