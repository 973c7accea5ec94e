#include "run/topview.hpp"

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace omtscan {

Rgb palette_color(int index) {
  // Tableau 10.
  static constexpr std::array<Rgb, 10> kColors{{{0.12, 0.47, 0.71},
                                                {1.00, 0.50, 0.05},
                                                {0.17, 0.63, 0.17},
                                                {0.84, 0.15, 0.16},
                                                {0.58, 0.40, 0.74},
                                                {0.55, 0.34, 0.29},
                                                {0.89, 0.47, 0.76},
                                                {0.50, 0.50, 0.50},
                                                {0.74, 0.74, 0.13},
                                                {0.09, 0.75, 0.81}}};
  const int n = static_cast<int>(kColors.size());
  const Rgb base = kColors[((index % n) + n) % n];
  if (index < n) return base;
  const double k = 0.65;  // darker variant for the second round
  return {base.r * k, base.g * k, base.b * k};
}

Rgb colormap(double t) {
  // Five viridis anchors, linearly interpolated.
  static constexpr std::array<Rgb, 5> kAnchors{{{0.267, 0.005, 0.329},
                                                {0.230, 0.322, 0.546},
                                                {0.128, 0.567, 0.551},
                                                {0.369, 0.789, 0.383},
                                                {0.993, 0.906, 0.144}}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 4.0;
  const int i = std::min(static_cast<int>(t), 3);
  const double f = t - i;
  const Rgb a = kAnchors[i], b = kAnchors[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

struct TopView::Impl {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
};

TopView::TopView(Point2 lo, Point2 hi, double pixels_per_metre, double margin_m)
    : lo_(lo - Point2{margin_m, margin_m}),
      hi_(hi + Point2{margin_m, margin_m}),
      scale_(pixels_per_metre),
      impl_(std::make_unique<Impl>()) {
  if (!(hi.x >= lo.x) || !(hi.y >= lo.y) || !(pixels_per_metre > 0)) {
    throw InvalidArgument("TopView: empty or inverted extent");
  }
  // Keep pictures to a sane size whatever the scene.
  const double w = (hi_.x - lo_.x) * scale_, h = (hi_.y - lo_.y) * scale_;
  const double shrink = std::max({1.0, w / 4000.0, h / 4000.0});
  scale_ /= shrink;
  width_ = std::max(1, static_cast<int>(std::ceil((hi_.x - lo_.x) * scale_)));
  height_ = std::max(1, static_cast<int>(std::ceil((hi_.y - lo_.y) * scale_)));
  impl_->surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_, height_);
  impl_->cr = cairo_create(impl_->surface);
  cairo_set_line_cap(impl_->cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(impl_->cr, CAIRO_LINE_JOIN_ROUND);
  fill_background({1, 1, 1});
}

TopView::~TopView() {
  cairo_destroy(impl_->cr);
  cairo_surface_destroy(impl_->surface);
}

void TopView::fill_background(Rgb c) {
  cairo_set_source_rgb(impl_->cr, c.r, c.g, c.b);
  cairo_paint(impl_->cr);
}

void TopView::draw_cell(const GridGeometry& g, Cell c, Rgb colour, double alpha) {
  const double x0 = g.origin.x + c.ix * g.resolution, y1 = g.origin.y + (c.iy + 1) * g.resolution;
  cairo_set_source_rgba(impl_->cr, colour.r, colour.g, colour.b, alpha);
  // Slight overlap avoids hairline seams between cells.
  cairo_rectangle(impl_->cr, px(x0), py(y1), g.resolution * scale_ + 0.5,
                  g.resolution * scale_ + 0.5);
  cairo_fill(impl_->cr);
}

void TopView::draw_polyline(std::span<const Point2> pts, Rgb colour, double width_m, double alpha) {
  if (pts.size() < 2) return;
  cairo_t* cr = impl_->cr;
  cairo_set_source_rgba(cr, colour.r, colour.g, colour.b, alpha);
  cairo_set_line_width(cr, std::max(1.0, width_m * scale_));
  cairo_move_to(cr, px(pts[0].x), py(pts[0].y));
  for (std::size_t i = 1; i < pts.size(); ++i) cairo_line_to(cr, px(pts[i].x), py(pts[i].y));
  cairo_stroke(cr);
}

void TopView::draw_segment(Point2 a, Point2 b, Rgb colour, double width_m, double alpha) {
  const Point2 pts[2] = {a, b};
  draw_polyline(pts, colour, width_m, alpha);
}

void TopView::draw_polygon(std::span<const Point2> pts, Rgb fill, double alpha) {
  if (pts.size() < 3) return;
  cairo_t* cr = impl_->cr;
  cairo_set_source_rgba(cr, fill.r, fill.g, fill.b, alpha);
  cairo_move_to(cr, px(pts[0].x), py(pts[0].y));
  for (std::size_t i = 1; i < pts.size(); ++i) cairo_line_to(cr, px(pts[i].x), py(pts[i].y));
  cairo_close_path(cr);
  cairo_fill(cr);
}

void TopView::draw_circle(Point2 c, double radius_m, Rgb colour, bool filled, double line_m,
                          double alpha) {
  cairo_t* cr = impl_->cr;
  cairo_set_source_rgba(cr, colour.r, colour.g, colour.b, alpha);
  cairo_new_path(cr);
  cairo_arc(cr, px(c.x), py(c.y), std::max(1.0, radius_m * scale_), 0, kTwoPi);
  if (filled) {
    cairo_fill(cr);
  } else {
    cairo_set_line_width(cr, std::max(1.0, line_m * scale_));
    cairo_stroke(cr);
  }
}

void TopView::draw_arrow(Point2 p, double theta, double length_m, Rgb colour, double width_m) {
  const Point2 tip = p + Point2{std::cos(theta), std::sin(theta)} * length_m;
  draw_segment(p, tip, colour, width_m);
  const double head = 0.35 * length_m;
  const Point2 l = tip - Point2{std::cos(theta - 0.45), std::sin(theta - 0.45)} * head;
  const Point2 r = tip - Point2{std::cos(theta + 0.45), std::sin(theta + 0.45)} * head;
  const Point2 tri[3] = {tip, l, r};
  draw_polygon(tri, colour);
}

void TopView::draw_text(Point2 p, const std::string& text, Rgb colour, double size_px) {
  draw_text_px(px(p.x), py(p.y), text, colour, size_px);
}

void TopView::draw_text_px(double x, double y, const std::string& text, Rgb colour,
                           double size_px) {
  cairo_t* cr = impl_->cr;
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
  cairo_set_source_rgb(cr, colour.r, colour.g, colour.b);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.c_str());
}

namespace {
cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::vector<unsigned char>*>(closure);
  out->insert(out->end(), data, data + length);
  return CAIRO_STATUS_SUCCESS;
}
}  // namespace

void TopView::write_png(const std::filesystem::path& path) const {
  cairo_surface_flush(impl_->surface);
  std::vector<unsigned char> bytes;
  if (cairo_surface_write_to_png_stream(impl_->surface, append_bytes, &bytes) !=
      CAIRO_STATUS_SUCCESS) {
    throw Error("cannot encode PNG for " + path.string());
  }
  write_file_atomic(path,
                    std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace omtscan
