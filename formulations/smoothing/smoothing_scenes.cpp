#include "formulations/smoothing/smoothing_scenes.hpp"

#include <cmath>

#include "core/rng.hpp"

namespace omtscan {

namespace {

struct Box {
  double x0, y0, x1, y1;
  bool contains(Point2 p) const { return p.x > x0 && p.x < x1 && p.y > y0 && p.y < y1; }
};

// Occupied everywhere except inside the union of `open` boxes, then `solid` boxes put back.
Grid2D<std::uint8_t> carve(Point2 lo, Point2 hi, double res, const std::vector<Box>& open,
                           const std::vector<Box>& solid) {
  const GridGeometry g{lo, res, static_cast<int>(std::lround((hi.x - lo.x) / res)),
                       static_cast<int>(std::lround((hi.y - lo.y) / res))};
  Grid2D<std::uint8_t> occ(g, 1);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const Point2 c = g.cell_center({x, y});
      bool free = false;
      for (const Box& b : open) free = free || b.contains(c);
      for (const Box& b : solid) free = free && !b.contains(c);
      occ[Cell{x, y}] = free ? 0 : 1;
    }
  }
  return occ;
}

Box shifted(Box b, Point2 o) {
  return {b.x0 + o.x, b.y0 + o.y, b.x1 + o.x, b.y1 + o.y};
}
Pose2 shifted(Pose2 p, Point2 o) {
  return {p.x + o.x, p.y + o.y, p.theta};
}

}  // namespace

SmoothingProblem SmoothingScene::problem(std::size_t r) const {
  return build_smoothing_problem(robots.at(r), views.at(r), *oracle, eta, settings);
}

void finish_scene(SmoothingScene& s, double inflation) {
  auto eta = std::make_shared<DistanceField>(DistanceField::from_occupancy(s.occupied));
  TraversableGrid free(s.occupied.geometry(), 0);
  for (std::size_t i = 0; i < free.size(); ++i) {
    free[i] = eta->grid()[i] >= s.settings.clearance + inflation ? 1 : 0;
  }
  s.eta = std::move(eta);
  s.settings.traversable = std::make_shared<const TraversableGrid>(free);  // shared by the robots
  s.oracle = std::make_shared<GeodesicOracle>(std::move(free));
}

SmoothingScene corridor_turn_scene(Point2 o) {
  SmoothingScene s;
  s.name = "corridor_turn";
  s.occupied = carve(Point2{-0.5, -0.5} + o, Point2{6.5, 6.5} + o, 0.1,
                     {shifted({0.0, 0.0, 6.0, 1.2}, o), shifted({4.8, 0.0, 6.0, 6.0}, o)}, {});
  s.robots = {shifted(Pose2{0.6, 0.6, 0.0}, o)};
  s.views = {{shifted(Pose2{2.5, 0.6, kPi / 2}, o), shifted(Pose2{5.4, 2.8, kPi}, o),
              shifted(Pose2{5.4, 5.4, -kPi / 2}, o)}};
  finish_scene(s);
  return s;
}

SmoothingScene two_boxes_scene(Point2 o) {
  SmoothingScene s;
  s.name = "two_boxes";
  s.occupied =
      carve(Point2{-0.5, -0.5} + o, Point2{6.5, 4.5} + o, 0.1, {shifted({0.0, 0.0, 6.0, 4.0}, o)},
            {shifted({2.5, -1.0, 3.5, 1.55}, o), shifted({2.5, 2.45, 3.5, 5.0}, o)});
  s.robots = {shifted(Pose2{1.0, 0.7, 0.5}, o)};
  s.views = {{shifted(Pose2{5.0, 3.3, 2.0}, o)}};
  finish_scene(s);
  return s;
}

SmoothingScene open_room_scene(Point2 o) {
  SmoothingScene s;
  s.name = "open_room";
  s.occupied = carve(Point2{-0.5, -0.5} + o, Point2{8.5, 6.5} + o, 0.1,
                     {shifted({0.0, 0.0, 8.0, 6.0}, o)}, {shifted({3.5, 2.5, 4.5, 3.5}, o)});
  s.robots = {shifted(Pose2{1.2, 1.2, 0.0}, o)};
  s.views = {{shifted(Pose2{6.8, 1.5, 1.0}, o), shifted(Pose2{6.5, 4.8, 3.0}, o),
              shifted(Pose2{1.5, 4.8, -2.0}, o)}};
  finish_scene(s);
  return s;
}

SmoothingScene random_room_scene(std::uint64_t seed, int robots, std::size_t samples) {
  Rng rng = Rng(seed).split("random_room_scene");
  SmoothingScene s;
  s.name = "random_room";
  std::vector<Box> boxes;
  for (int k = 0; k < 25; ++k) {
    const double w = rng.uniform(0.4, 1.2), h = rng.uniform(0.4, 1.2);
    const double x = rng.uniform(1.0, 15.0 - w), y = rng.uniform(1.0, 15.0 - h);
    boxes.push_back({x, y, x + w, y + h});
  }
  s.occupied = carve({-0.5, -0.5}, {16.5, 16.5}, 0.1, {{0.0, 0.0, 16.0, 16.0}}, boxes);
  finish_scene(s);
  const TraversableGrid& free = s.oracle->grid();
  const GridGeometry& g = free.geometry();
  auto random_free_point = [&](double min_eta) {
    for (;;) {
      const Cell c{static_cast<int>(rng.integer(0, g.width - 1)),
                   static_cast<int>(rng.integer(0, g.height - 1))};
      if (free[c] && s.eta->grid()[c] >= min_eta) return g.cell_center(c);
    }
  };
  const double target = static_cast<double>(samples) * s.settings.spacing;
  while (static_cast<int>(s.robots.size()) < robots) {
    const Point2 r = random_free_point(0.5);
    Pose2 robot{r.x, r.y, rng.uniform(-kPi, kPi)};
    std::vector<Pose2> views;
    Point2 from = r;
    double length = 0.0;
    for (int tries = 0; tries < 500 && target - length > 1.0; ++tries) {
      const Point2 v = random_free_point(1.5 * s.settings.clearance);
      const double d = s.oracle->distance(from, v);
      if (!std::isfinite(d) || d < 1.0 || d > std::max(1.5, target - length)) continue;
      views.push_back({v.x, v.y, rng.uniform(-kPi, kPi)});
      length += d;
      from = v;
    }
    if (views.empty()) continue;
    s.robots.push_back(robot);
    s.views.push_back(std::move(views));
  }
  return s;
}

}  // namespace omtscan
