// Small constructed scenes for the assignment tests. A Scene owns its oracle, so its problem stays
// valid as long as the Scene lives (keep Scenes in place: the problem points at the oracle).
#pragma once

#include <memory>
#include <vector>

#include "core/rng.hpp"
#include "formulations/assignment/assignment_problem.hpp"
#include "formulations/grid/geodesic.hpp"

namespace omtscan::test {

struct Scene {
  std::unique_ptr<GeodesicOracle> oracle;
  AssignmentProblem problem;

  Scene() = default;
  Scene(Scene&&) = default;
  Scene& operator=(Scene&&) = default;

  explicit Scene(TraversableGrid grid) : oracle(std::make_unique<GeodesicOracle>(std::move(grid))) {
    problem.geodesic = oracle.get();
  }
  Scene& robot(double x, double y, double speed = 0.3) {
    problem.robots.push_back({{x, y, 0.0}, speed});
    return *this;
  }
  Scene& task(double x, double y, double importance = 1.0) {
    problem.tasks.push_back({{x, y, 0.0}, importance});
    return *this;
  }
  const TraversableGrid& grid() const { return oracle->grid(); }
};

/// An open w x h metre room of 0.1 m cells (all free).
inline TraversableGrid open_room(double w, double h, double res = 0.1) {
  return TraversableGrid(
      GridGeometry{{0, 0}, res, static_cast<int>(w / res + 0.5), static_cast<int>(h / res + 0.5)},
      1);
}

/// Blocks the cells whose centres lie in [x0, x1] x [y0, y1].
inline void block(TraversableGrid& g, double x0, double y0, double x1, double y1) {
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const Point2 c = g.geometry().cell_center({x, y});
      if (c.x >= x0 && c.x <= x1 && c.y >= y0 && c.y <= y1) g[Cell{x, y}] = 0;
    }
  }
}

/// A uniformly random free point of the grid (cell centre), from rng.
inline Point2 random_free_point(const TraversableGrid& g, Rng& rng) {
  while (true) {
    const Cell c{static_cast<int>(rng.integer(0, g.width() - 1)),
                 static_cast<int>(rng.integer(0, g.height() - 1))};
    if (g[c] != 0) return g.geometry().cell_center(c);
  }
}

/// A 6 x 5 m room with an internal wall (door at the top), `tasks` random tasks, `robots` robots
/// near (1, 1), speeds all `speed`.
inline Scene random_room(std::uint64_t seed, int robots, int tasks, double speed = 0.3) {
  TraversableGrid g = open_room(6.0, 5.0);
  block(g, 3.0, 0.0, 3.1, 3.8);
  Scene s(std::move(g));
  Rng rng(seed);
  for (int r = 0; r < robots; ++r) s.robot(0.6 + 0.2 * r, 0.8 + 0.1 * (r % 3), speed);
  for (int t = 0; t < tasks; ++t) {
    const Point2 p = random_free_point(s.grid(), rng);
    s.task(p.x, p.y, rng.uniform(1.5, 10.0));
  }
  return s;
}

}  // namespace omtscan::test
