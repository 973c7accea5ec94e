// `frontier_points`: free floor cells next to unknown ones, clustered greedily into goal points
// about `spacing` apart; each goal stands on the nearest reachable traversable cell to its
// cluster's centroid and looks towards the cluster's unknown side. No validness.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "scanner/tasks/importance.hpp"
#include "scanner/tasks/task_sources.hpp"
#include "scanner/tasks/view_search.hpp"

namespace omtscan {

namespace {

class FrontierPointsTaskSource final : public TaskSource {
 public:
  explicit FrontierPointsTaskSource(const ParamSet& p)
      : spacing_(p.get_double("spacing")),
        min_cells_(static_cast<int>(p.get_int("min_cells"))),
        snap_radius_(p.get_double("snap_radius")),
        clearance_factor_(p.get_double("clearance_factor")),
        max_points_(static_cast<std::size_t>(p.get_int("max_points"))) {
    imp_.stride_px = static_cast<int>(p.get_int("importance_stride"));
    imp_.count_z_min = p.get_double("z_min");
    imp_.count_z_max = p.get_double("z_max");
  }

  std::string name() const override { return "frontier_points"; }

  TaskSet extract(const PlanningMaps& maps, const TaskContext& context) override {
    TaskSet out;
    const Grid2D<std::uint8_t>& fl = maps.floor.floor;
    const GridGeometry& geo = fl.geometry();
    constexpr auto kFree = static_cast<std::uint8_t>(FloorState::kFree);
    constexpr auto kUnknown = static_cast<std::uint8_t>(FloorState::kUnknown);
    auto unknown = [&](Cell c) { return !fl.in_bounds(c) || fl[c] == kUnknown; };
    static constexpr int kN4[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};

    // Frontier cells and the direction of their unknown side.
    std::vector<Cell> cells;
    std::vector<Point2> sides;
    for (int j = 0; j < geo.height; ++j)
      for (int i = 0; i < geo.width; ++i) {
        if (fl[Cell{i, j}] != kFree) continue;
        Point2 side{};
        for (const auto& d : kN4)
          if (unknown({i + d[0], j + d[1]})) side += Point2{double(d[0]), double(d[1])};
        bool any = false;
        for (const auto& d : kN4) any = any || unknown({i + d[0], j + d[1]});
        if (!any) continue;
        cells.push_back({i, j});
        sides.push_back(side);
      }

    // Greedy seeds at least `spacing` apart (row-major order), then nearest-seed assignment.
    const double bucket = spacing_;
    auto key = [&](Point2 p) {
      const auto bx = static_cast<std::int64_t>(std::floor(p.x / bucket)),
                 by = static_cast<std::int64_t>(std::floor(p.y / bucket));
      return (static_cast<std::uint64_t>(bx + (1 << 30)) << 32) |
             static_cast<std::uint64_t>(by + (1 << 30));
    };
    std::unordered_map<std::uint64_t, std::vector<int>> grid;
    std::vector<Point2> seeds;
    auto nearest_seed = [&](Point2 p, double within) {
      int best = -1;
      double bd = within;
      const auto bx = static_cast<std::int64_t>(std::floor(p.x / bucket)),
                 by = static_cast<std::int64_t>(std::floor(p.y / bucket));
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const auto it = grid.find((static_cast<std::uint64_t>(bx + dx + (1 << 30)) << 32) |
                                    static_cast<std::uint64_t>(by + dy + (1 << 30)));
          if (it == grid.end()) continue;
          for (int s : it->second) {
            const double d = distance(seeds[s], p);
            if (d < bd || (d == bd && best >= 0 && s < best)) {
              bd = d;
              best = s;
            }
          }
        }
      return best;
    };
    for (const Cell& c : cells) {
      const Point2 p = geo.cell_center(c);
      if (nearest_seed(p, spacing_) >= 0) continue;
      grid[key(p)].push_back(static_cast<int>(seeds.size()));
      seeds.push_back(p);
    }
    struct Cluster {
      Point2 sum{}, side{};
      int n = 0;
    };
    std::vector<Cluster> clusters(seeds.size());
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const Point2 p = geo.cell_center(cells[k]);
      const int s = nearest_seed(p, spacing_ + 1e-9);
      if (s < 0) continue;
      clusters[s].sum += p;
      clusters[s].side += sides[k];
      ++clusters[s].n;
    }

    const Grid2D<std::uint8_t> reach = reachable_cells(maps.floor, context.robots);
    const int r = static_cast<int>(std::ceil(snap_radius_ / geo.resolution));
    // Goals keep the view positions' clearance: a raw route ending one cell from a wall whose
    // surface lies at the near edge of its voxel grazed it in the simulator.
    const double min_clear = clearance_factor_ * maps.options.robot_radius;
    for (const Cluster& cl : clusters) {
      if (cl.n < min_cells_) continue;
      ++out.heads_examined;
      const Point2 centroid = cl.sum / cl.n;
      const Cell c0 = geo.world_to_cell(centroid);
      std::optional<Cell> best;
      double bd = snap_radius_ + 1e-9;
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const Cell c{c0.ix + dx, c0.iy + dy};
          if (!maps.floor.clear(c, min_clear)) continue;  // free, in bounds, clearance > 1.5 r >= r
          if (!context.robots.empty() && !reach[c]) continue;
          const double d = distance(geo.cell_center(c), centroid);
          if (d < bd) {
            bd = d;
            best = c;
          }
        }
      if (!best) {
        ++out.unreachable;
        continue;
      }
      const Point2 p = geo.cell_center(*best);
      const Point2 dir = cl.side.norm() > 1e-9 ? cl.side : centroid - p;
      TaskView tv;
      tv.view = Pose2{p.x, p.y, std::atan2(dir.y, dir.x)};
      tv.target = Vec3{centroid.x, centroid.y, maps.options.scanner_height};
      tv.importance = view_importance(*maps.state, maps.options, tv.view, imp_).importance;
      if (!(tv.importance > context.threshold)) {
        ++out.dropped_low_importance;
        continue;
      }
      out.tasks.push_back(tv);
    }
    std::stable_sort(out.tasks.begin(), out.tasks.end(), [](const TaskView& a, const TaskView& b) {
      return a.importance > b.importance;
    });
    if (max_points_ && out.tasks.size() > max_points_) out.tasks.resize(max_points_);
    const std::string msg = fmt::format(
        "{} frontier points from {} frontier cells in {} clusters ({} unreachable, {} below {} "
        "m^2)",
        out.tasks.size(), cells.size(), seeds.size(), out.unreachable, out.dropped_low_importance,
        context.threshold);
    out.summary = out.tasks.empty() ? SolveSummary::failure(name(), SolveStatus::kNoSolution, msg)
                                    : SolveSummary::success(name(), out.heads_examined, msg);
    return out;
  }

 private:
  double spacing_;
  int min_cells_;
  double snap_radius_;
  double clearance_factor_;
  std::size_t max_points_;
  ImportanceOptions imp_;
};

}  // namespace

BackendInfo frontier_points_task_source_info() {
  using P = ParamSpec;
  return {"frontier_points",
          "frontier cells clustered into goal points facing the unknown (NoTV, SEG, AmTSP); no "
          "validness",
          {P::real("spacing", 0.5, 0.05, 10.0,
                   "goal points are about this far apart along the frontier, m"),
           P::integer("min_cells", 3, 1, 1000000, "clusters with fewer frontier cells are ignored"),
           P::real("snap_radius", 1.0, 0.0, 10.0,
                   "a goal stands on a reachable traversable cell within this of its cluster, m"),
           P::real("clearance_factor", 1.5, 1.0, 10.0,
                   "goal positions need clearance > factor * robot radius"),
           P::integer("max_points", 0, 0, 1000000,
                      "keep at most this many goals, most important first (0 = all)"),
           importance_stride_param(),
           P::real("z_min", 0.1, 0.0, 10.0, "lowest voxel centre that counts for importance, m"),
           P::real("z_max", 1.5, 0.0, 10.0, "highest voxel centre that counts for importance, m")}};
}

std::unique_ptr<TaskSource> make_frontier_points_task_source(const ParamSet& params) {
  return std::make_unique<FrontierPointsTaskSource>(params);
}

}  // namespace omtscan
