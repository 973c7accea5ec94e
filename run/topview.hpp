// Top-view pictures (PNG through Cairo): a world-to-pixel canvas for floor-plan drawings such as
// scene plans, maps, clusters and paths. Every picture the toolkit writes goes through this.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include "core/geometry.hpp"
#include "core/grid2d.hpp"

namespace omtscan {

struct Rgb {
  double r = 0, g = 0, b = 0;
};

/// A qualitative colour per index (robots, clusters): distinct for the first 10, then cycling.
Rgb palette_color(int index);
/// Sequential colour map (viridis-like) for t in [0, 1].
Rgb colormap(double t);

class TopView {
 public:
  /// A canvas covering [lo, hi] in world metres at `pixels_per_metre`, with a small margin.
  TopView(Point2 lo, Point2 hi, double pixels_per_metre = 50.0, double margin_m = 0.3);
  ~TopView();
  TopView(const TopView&) = delete;
  TopView& operator=(const TopView&) = delete;

  int width_px() const { return width_; }
  int height_px() const { return height_; }

  void fill_background(Rgb c);
  /// Paints each cell with colour_of(value); cells for which `skip` says true are left alone.
  template <class T, class F>
  void draw_grid(const Grid2D<T>& grid, F colour_of, double alpha = 1.0) {
    for (int y = 0; y < grid.height(); ++y)
      for (int x = 0; x < grid.width(); ++x) {
        const Cell c{x, y};
        const auto col = colour_of(grid[c]);
        if (col) draw_cell(grid.geometry(), c, *col, alpha);
      }
  }
  void draw_cell(const GridGeometry& g, Cell c, Rgb colour, double alpha = 1.0);
  void draw_polyline(std::span<const Point2> pts, Rgb colour, double width_m, double alpha = 1.0);
  void draw_segment(Point2 a, Point2 b, Rgb colour, double width_m, double alpha = 1.0);
  void draw_polygon(std::span<const Point2> pts, Rgb fill, double alpha = 1.0);
  void draw_circle(Point2 c, double radius_m, Rgb colour, bool filled, double line_m = 0.03,
                   double alpha = 1.0);
  /// An arrow from p along theta, length in metres (task views).
  void draw_arrow(Point2 p, double theta, double length_m, Rgb colour, double width_m = 0.03);
  /// Text at a world point, size in pixels.
  void draw_text(Point2 p, const std::string& text, Rgb colour, double size_px = 12.0);
  /// Text at a pixel position (legends, titles).
  void draw_text_px(double x, double y, const std::string& text, Rgb colour, double size_px = 12.0);

  /// Writes the PNG atomically. Throws Error on failure.
  void write_png(const std::filesystem::path& path) const;

 private:
  double px(double x) const { return (x - lo_.x) * scale_; }
  double py(double y) const { return (hi_.y - y) * scale_; }
  Point2 lo_, hi_;
  double scale_;
  int width_, height_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace omtscan
