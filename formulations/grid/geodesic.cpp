#include "formulations/grid/geodesic.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <queue>

#include "core/error.hpp"

namespace omtscan {

namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

bool open(const TraversableGrid& g, Cell c) {
  return g.in_bounds(c) && g[c] != 0;
}

// A diagonal step needs both orthogonal neighbours open so that paths never clip a corner.
bool step_allowed(const TraversableGrid& g, Cell c, int k) {
  if (k < 4) return true;
  return open(g, {c.ix + kDx[k], c.iy}) && open(g, {c.ix, c.iy + kDy[k]});
}

}  // namespace

namespace {

// The 8-connected steps out of cell i: relax(j, cost) for each open neighbour j, a diagonal only
// when both orthogonal cells beside it are open (no corner is cut); the cost is the step's length
// times the mean of the two cells' costs.
template <class Relax>
[[gnu::always_inline]] inline void for_each_step(const std::uint8_t* open_cell, int w, int h,
                                                 std::uint32_t i, double hs, double hd,
                                                 Relax&& relax) {
  const std::ptrdiff_t ii = i, W = w;
  const int x = static_cast<int>(i % static_cast<std::uint32_t>(w)),
            y = static_cast<int>(i / static_cast<std::uint32_t>(w));
  const bool ol = x > 0 && open_cell[ii - 1], orr = x + 1 < w && open_cell[ii + 1];
  const bool od = y > 0 && open_cell[ii - W], ou = y + 1 < h && open_cell[ii + W];
  const double fi = open_cell[ii];
  const auto step = [&](std::ptrdiff_t j, double length) __attribute__((always_inline)) {
    relax(j, length * 0.5 * (fi + open_cell[j]));
  };
  if (ol) step(ii - 1, hs);
  if (orr) step(ii + 1, hs);
  if (od) step(ii - W, hs);
  if (ou) step(ii + W, hs);
  if (ol && od && open_cell[ii - W - 1]) step(ii - W - 1, hd);
  if (orr && od && open_cell[ii - W + 1]) step(ii - W + 1, hd);
  if (ol && ou && open_cell[ii + W - 1]) step(ii + W - 1, hd);
  if (orr && ou && open_cell[ii + W + 1]) step(ii + W + 1, hd);
}

// 8-connected Dijkstra over `free` (step cost: length times the mean of the two cells' costs);
// `label`, when given, receives the index of each cell's nearest source.
void dijkstra(const TraversableGrid& free, std::span<const Cell> sources, double* dist,
              std::int32_t* label) {
  const GridGeometry& geo = free.geometry();
  const int w = geo.width, h = geo.height;
  const std::uint8_t* open_cell = free.data().data();
  // Popped by distance, then by cell index (a cell is pushed again only with a smaller distance).
  using Item = std::pair<double, std::uint32_t>;
  std::vector<Item> heap;
  heap.reserve(geo.size() / 4 + 16);
  const auto push = [&heap](double d, std::uint32_t i) {
    heap.emplace_back(d, i);
    std::push_heap(heap.begin(), heap.end(), std::greater<>());
  };
  for (std::size_t s = 0; s < sources.size(); ++s) {
    const Cell c = sources[s];
    if (!open(free, c)) continue;
    const std::size_t i = geo.index(c);
    if (dist[i] == 0.0) continue;  // duplicate source: first one wins
    dist[i] = 0.0;
    if (label) label[i] = static_cast<std::int32_t>(s);
    push(0.0, static_cast<std::uint32_t>(i));
  }
  const double hs = geo.resolution, hd = geo.resolution * std::sqrt(2.0);
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), std::greater<>());
    // Plain variables, not a structured binding: clang 14 cannot capture those in a lambda.
    const double d = heap.back().first;
    const std::uint32_t i = heap.back().second;
    heap.pop_back();
    if (d > dist[i]) continue;
    const std::int32_t li = label ? label[i] : 0;
    for_each_step(
        open_cell, w, h, i, hs,
        hd, [&](std::ptrdiff_t j, double cost) __attribute__((always_inline)) {
          const double nd = d + cost;
          if (nd < dist[j]) {
            dist[j] = nd;
            if (label) label[j] = li;
            push(nd, static_cast<std::uint32_t>(j));
          }
        });
  }
}

}  // namespace

GeodesicField geodesic_field(const TraversableGrid& free, std::span<const Cell> sources) {
  const GridGeometry& geo = free.geometry();
  GeodesicField f{Grid2D<double>(geo, kUnreachable), Grid2D<std::int32_t>(geo, -1)};
  dijkstra(free, sources, f.distance.data().data(), f.source.data().data());
  return f;
}

Grid2D<double> geodesic_distance(const TraversableGrid& free, Cell source) {
  // Buckets one straight step of the cheapest cell wide (Dial's algorithm): every step costs at
  // least that, so a relaxation never lands in the bucket being emptied and a bucket's cells are
  // final in any order; a rounding that lands one there anyway is re-examined when popped. The
  // distance of each cell is then the minimum over its neighbours, as Dijkstra's: the same
  // values, far fewer branches than a heap.
  const GridGeometry& geo = free.geometry();
  Grid2D<double> out(geo, kUnreachable);
  if (!open(free, source)) return out;
  const int w = geo.width, h = geo.height;
  const std::uint8_t* open_cell = free.data().data();
  double* dist = out.data().data();
  const double hs = geo.resolution, hd = geo.resolution * std::sqrt(2.0);
  const double inv_width = 1.0 / hs;
  // A step reaches at most hd * 255 / hs buckets ahead (cell costs are bytes): no pass over the
  // grid for its largest cost, and a larger ring of buckets costs nothing per field.
  const std::size_t nb = static_cast<std::size_t>(std::ceil(hd * 255.0 * inv_width)) + 3;
  struct Item {
    double d;
    std::uint32_t i;
  };
  // Kept per thread: their capacity is what the next field needs (all empty between calls).
  thread_local std::vector<std::vector<Item>> buckets;
  if (buckets.size() < nb) buckets.resize(nb);
  const std::size_t src = geo.index(source);
  dist[src] = 0.0;
  buckets[0].push_back({0.0, static_cast<std::uint32_t>(src)});
  std::size_t pending = 1;
  for (std::size_t cur = 0; pending > 0; ++cur) {
    std::vector<Item>& bucket = buckets[cur % nb];
    while (!bucket.empty()) {
      const Item top = bucket.back();
      bucket.pop_back();
      --pending;
      const double d = top.d;
      if (d > dist[top.i]) continue;
      for_each_step(
          open_cell, w, h, top.i, hs,
          hd, [&](std::ptrdiff_t j, double cost) __attribute__((always_inline)) {
            const double nd = d + cost;
            if (nd < dist[j]) {
              dist[j] = nd;
              const std::size_t k = std::max(cur, static_cast<std::size_t>(nd * inv_width));
              buckets[k % nb].push_back({nd, static_cast<std::uint32_t>(j)});
              ++pending;
            }
          });
    }
  }
  return out;
}

std::vector<Cell> descend_path(const TraversableGrid& free, const Grid2D<double>& distance,
                               Cell from) {
  std::vector<Cell> path;
  if (!distance.in_bounds(from) || !std::isfinite(distance[from])) return path;
  const double h = distance.resolution();
  Cell c = from;
  path.push_back(c);
  while (distance[c] > 0.0) {
    // The predecessor minimises distance[n] + step(c, n) over the moves Dijkstra allows.
    Cell best = c;
    double best_through = kUnreachable;
    for (int k = 0; k < 8; ++k) {
      const Cell n{c.ix + kDx[k], c.iy + kDy[k]};
      if (!open(free, n) || !step_allowed(free, c, k) || !(distance[n] < distance[c])) continue;
      const double length = k < 4 ? h : h * std::sqrt(2.0);
      const double factor = 0.5 * (static_cast<double>(free[c]) + static_cast<double>(free[n]));
      const double through = distance[n] + length * factor;  // the step cost Dijkstra used
      if (through < best_through) {
        best_through = through;
        best = n;
      }
    }
    if (best == c) break;  // cannot happen on a Dijkstra field; guards against a corrupt one
    c = best;
    path.push_back(c);
  }
  return path;
}

std::optional<Cell> nearest_free_cell(const TraversableGrid& free, Point2 p, double max_radius_m) {
  const GridGeometry& geo = free.geometry();
  const Cell c0 = geo.world_to_cell(p);
  if (open(free, c0)) return c0;
  if (!(max_radius_m >= 0.0)) return std::nullopt;
  // Only the part of the search square inside the grid is scanned, so a huge radius or a point
  // far off the grid costs at most one pass over the grid.
  const double r = std::ceil(std::min(max_radius_m / geo.resolution, 4.0 * (1 << 30)));
  const auto lo = [r](int c0) { return static_cast<int>(std::max(0.0, c0 - r)); };
  const auto hi = [r](int c0, int n) { return static_cast<int>(std::min(n - 1.0, c0 + r)); };
  std::optional<Cell> best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int iy = lo(c0.iy); iy <= hi(c0.iy, geo.height); ++iy) {
    for (int ix = lo(c0.ix); ix <= hi(c0.ix, geo.width); ++ix) {
      const Cell c{ix, iy};
      if (!open(free, c)) continue;
      const double d2 = squared_distance(geo.cell_center(c), p);
      if (d2 < best_d2 && d2 <= max_radius_m * max_radius_m + 1e-12) {
        best_d2 = d2;
        best = c;
      }
    }
  }
  return best;
}

GeodesicOracle::GeodesicOracle(TraversableGrid free, double snap_radius_m)
    : free_(std::move(free)),
      snap_radius_m_(snap_radius_m),
      unreachable_(free_.geometry(), kUnreachable) {
  if (!(std::isfinite(snap_radius_m) && snap_radius_m >= 0.0))
    throw InvalidArgument("GeodesicOracle: snap_radius_m must be finite and >= 0");
}

const Grid2D<double>* GeodesicOracle::field_for(Cell c) const {
  const std::size_t key = free_.geometry().index(c);
  {
    std::lock_guard lock(mutex_);
    auto it = cache_.find(key);
    if (it != cache_.end()) return it->second.get();
  }
  // Computed outside the lock so that several threads can fill the cache at once.
  auto field = std::make_unique<Grid2D<double>>(geodesic_distance(free_, c));
  std::lock_guard lock(mutex_);
  auto [it, inserted] = cache_.emplace(key, std::move(field));
  return it->second.get();  // another thread's identical field when it won the race
}

void GeodesicOracle::prefetch(std::span<const Point2> points) const {
  std::vector<Cell> missing;
  {
    std::lock_guard lock(mutex_);
    for (const Point2& p : points) {
      const auto c = snap(p);
      if (c && !cache_.count(free_.geometry().index(*c))) missing.push_back(*c);
    }
  }
  std::sort(missing.begin(), missing.end(),
            [](Cell a, Cell b) { return a.iy != b.iy ? a.iy < b.iy : a.ix < b.ix; });
  missing.erase(std::unique(missing.begin(), missing.end()), missing.end());
  tbb::parallel_for(std::size_t{0}, missing.size(), [&](std::size_t i) { field_for(missing[i]); });
}

double GeodesicOracle::distance(Point2 a, Point2 b) const {
  const auto ca = snap(a);
  const auto cb = snap(b);
  if (!ca || !cb) return kUnreachable;
  return (*field_for(*ca))[*cb];
}

std::vector<double> GeodesicOracle::matrix(std::span<const Point2> points) const {
  prefetch(points);
  const std::size_t n = points.size();
  std::vector<double> m(n * n, kUnreachable);
  std::vector<std::optional<Cell>> cells(n);
  for (std::size_t i = 0; i < n; ++i) cells[i] = snap(points[i]);
  for (std::size_t i = 0; i < n; ++i) {
    m[i * n + i] = cells[i] ? 0.0 : kUnreachable;
    if (!cells[i]) continue;
    const Grid2D<double>& f = *field_for(*cells[i]);
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!cells[j]) continue;
      m[i * n + j] = m[j * n + i] = f[*cells[j]];
    }
  }
  return m;
}

std::vector<Point2> GeodesicOracle::path(Point2 a, Point2 b) const {
  const auto ca = snap(a);
  const auto cb = snap(b);
  if (!ca || !cb) return {};
  // Descending b's field from a walks from a to b.
  const std::vector<Cell> cells = descend_path(free_, *field_for(*cb), *ca);
  std::vector<Point2> out;
  out.reserve(cells.size());
  for (const Cell& c : cells) out.push_back(free_.geometry().cell_center(c));
  return out;
}

const Grid2D<double>& GeodesicOracle::field_from(Point2 a) const {
  const auto ca = snap(a);
  if (!ca) return unreachable_;
  return *field_for(*ca);
}

}  // namespace omtscan
