#include "run/oracle.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/error.hpp"
#include "core/near_points.hpp"
#include "run/metrics.hpp"

namespace omtscan {

std::string OracleOptions::validate() const {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!(std::isfinite(target_pct) && target_pct >= 0.0 && target_pct <= 100.0))
    return "target_pct must be in [0, 100]";
  if (!positive(spacing)) return "spacing must be > 0";
  if (yaws < 1) return "yaws must be >= 1";
  if (!(positive(max_angle_deg) && max_angle_deg <= 90.0))
    return "max_angle_deg must be in (0, 90]";
  if (!(std::isfinite(min_gain) && min_gain >= 0.0)) return "min_gain must be >= 0";
  if (!(std::isfinite(d_min) && d_min >= 0.0 && positive(d_max) && d_min < d_max))
    return "d_min must be >= 0 and below d_max";
  if (!positive(inlier_distance)) return "inlier_distance must be > 0";
  if (coarsen < 1) return "coarsen must be >= 1";
  return {};
}

namespace {

// The ground-truth samples in a uniform hash grid of cells `distance` wide: the samples within
// `distance` of a point lie in the 27 cells around it.
class SampleIndex {
 public:
  SampleIndex(const sim::SurfaceSamples& samples, double distance)
      : samples_(samples), inv_(1.0 / distance), d2_(distance * distance) {
    for (std::uint32_t i = 0; i < samples.samples.size(); ++i) {
      const Vec3& p = samples.samples[i].point;
      grid_[spatial_cell_key(cell(p.x), cell(p.y), cell(p.z))].push_back(i);
    }
  }
  template <class F>
  void for_each_near(const Vec3& p, F&& f) const {
    const long cx = cell(p.x), cy = cell(p.y), cz = cell(p.z);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const auto it = grid_.find(spatial_cell_key(cx + dx, cy + dy, cz + dz));
          if (it == grid_.end()) continue;
          for (std::uint32_t i : it->second)
            if ((samples_.samples[i].point - p).squared_norm() <= d2_) f(i);
        }
  }

 private:
  long cell(double v) const { return static_cast<long>(std::floor(v * inv_)); }
  const sim::SurfaceSamples& samples_;
  double inv_, d2_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> grid_;
};

// Candidate positions: cell centres of `centres` on a lattice `spacing` apart.
std::vector<Point2> candidate_positions(const Grid2D<std::uint8_t>& centres, double spacing) {
  const GridGeometry& g = centres.geometry();
  const int step = std::max(1, static_cast<int>(std::lround(spacing / g.resolution)));
  std::vector<Point2> out;
  for (int y = step / 2; y < g.height; y += step)
    for (int x = step / 2; x < g.width; x += step)
      if (centres[Cell{x, y}]) out.push_back(g.cell_center({x, y}));
  return out;
}

}  // namespace

OracleCandidates oracle_candidates(const sim::SurfaceSamples& scannable,
                                   const sim::DepthCamera& camera,
                                   const Grid2D<std::uint8_t>& centres,
                                   const OracleOptions& options) {
  if (const std::string err = options.validate(); !err.empty())
    throw InvalidArgument("oracle: " + err);
  const std::vector<Point2> positions = candidate_positions(centres, options.spacing);
  OracleCandidates out;
  std::vector<Pose2>& views = out.views;
  for (Point2 p : positions)
    for (int k = 0; k < options.yaws; ++k)
      views.push_back({p.x, p.y, wrap_angle(kTwoPi * k / options.yaws)});
  const SampleIndex index(scannable, options.inlier_distance);
  sim::DepthCameraOptions coarse = camera.options();
  coarse.camera.downsample *= options.coarsen;
  coarse.noise.enabled = false;
  const sim::DepthCamera cast(camera.shared_caster(), camera.floor_z(), coarse);
  const double cos_max = std::cos(options.max_angle_deg * kPi / 180.0);
  const double d_min2 = options.d_min * options.d_min, d_max2 = options.d_max * options.d_max;
  SetCoverProblem& problem = out.problem;
  problem.sets.resize(views.size());
  out.seen.resize(views.size());
  problem.weights.reserve(scannable.samples.size());
  for (const sim::SurfaceSample& s : scannable.samples) problem.weights.push_back(s.area);
  tbb::parallel_for(std::size_t{0}, views.size(), [&](std::size_t v) {
    sim::CaptureRequest req;
    req.pose = views[v];
    const sim::DepthCapture cap = cast.capture(req);
    const Vec3 origin{views[v].x, views[v].y, cast.camera_height()};
    std::vector<std::uint32_t>& set = problem.sets[v];
    std::vector<std::uint32_t>& seen = out.seen[v];
    for (const Vec3& p : cap.points) {
      const double d2 = (p - origin).squared_norm();
      const bool valid_range = d2 >= d_min2 && d2 <= d_max2;
      index.for_each_near(p, [&](std::uint32_t i) {
        seen.push_back(i);
        if (!valid_range) return;
        const sim::SurfaceSample& s = scannable.samples[i];
        const Vec3 to_camera = origin - s.point;
        const double n = to_camera.norm();
        // Faces may be wound either way: the angle to the nearer side of the normal.
        if (n > 0.0 && std::abs(to_camera.dot(s.normal)) >= cos_max * n) set.push_back(i);
      });
    }
    for (auto* list : {&set, &seen}) {
      std::sort(list->begin(), list->end());
      list->erase(std::unique(list->begin(), list->end()), list->end());
    }
  });
  problem.target = options.target_pct / 100.0 * scannable.total_area;
  return out;
}

OracleCover oracle_cover(const sim::SurfaceSamples& scannable, const sim::DepthCamera& camera,
                         const Grid2D<std::uint8_t>& centres, const OracleOptions& options) {
  const OracleCandidates c = oracle_candidates(scannable, camera, centres, options);
  const std::vector<Pose2>& views = c.views;
  const SetCoverProblem& valid = c.problem;
  const double goal = valid.target;
  // What the chosen views give as the metric counts it, kept up as they are chosen.
  std::vector<char> seen(scannable.samples.size(), 0);
  double seen_area = 0.0;
  std::vector<TaskView> chosen;
  std::vector<std::vector<std::uint32_t>> chosen_samples;
  const auto take = [&](int v) {
    TaskView tv;
    tv.view = views[static_cast<std::size_t>(v)];
    for (std::uint32_t i : c.seen[static_cast<std::size_t>(v)]) {
      if (seen[i]) continue;
      seen[i] = 1;
      tv.importance += scannable.samples[i].area;
    }
    seen_area += tv.importance;
    chosen.push_back(tv);
    chosen_samples.push_back(c.seen[static_cast<std::size_t>(v)]);
    return seen_area >= goal;
  };
  // By valid scans first; then, when they cannot get there, by what the metric counts (or by
  // that alone: cover_by_metric).
  if (!options.cover_by_metric) greedy_set_cover(valid, options.min_gain, take);
  SetCoverResult second;
  if (seen_area < goal) {
    const SetCoverProblem by_metric{valid.weights, c.seen, goal};
    second = greedy_set_cover(by_metric, options.min_gain, take, seen);
  }

  OracleCover out;
  out.views = std::move(chosen);
  out.view_samples = std::move(chosen_samples);
  out.candidates = static_cast<int>(views.size());
  out.observable.assign(scannable.samples.size(), 0);
  for (const auto& set : valid.sets)
    for (std::uint32_t i : set) out.observable[i] = 1;
  const double total = scannable.total_area > 0.0 ? scannable.total_area : 1.0;
  double observable_area = 0.0;
  for (std::size_t i = 0; i < out.observable.size(); ++i)
    if (out.observable[i]) observable_area += valid.weights[i];
  out.observable_pct = 100.0 * observable_area / total;
  out.covered_pct = 100.0 * seen_area / total;
  const bool reached = seen_area + 1e-9 * total >= goal;
  const std::string msg = fmt::format(
      "{} of {} candidate views ({} beyond valid scans): {:.1f} % covered as the metric counts "
      "it (goal {:.1f} %), {:.1f} % validly observable",
      out.views.size(), out.candidates, second.chosen.size(), out.covered_pct, 100.0 * goal / total,
      out.observable_pct);
  out.summary = reached ? SolveSummary::success("oracle", static_cast<int>(out.views.size()), msg)
                        : SolveSummary::failure("oracle", SolveStatus::kNoSolution, msg);
  return out;
}

double observable_completeness_pct(const sim::SurfaceSamples& scannable,
                                   const std::vector<char>& observable,
                                   const std::vector<Vec3>& reconstructed, double inlier_distance) {
  if (observable.size() != scannable.samples.size())
    throw InvalidArgument("observable_completeness_pct: one flag per sample expected");
  sim::SurfaceSamples seen;
  for (std::size_t i = 0; i < observable.size(); ++i) {
    if (!observable[i]) continue;
    seen.samples.push_back(scannable.samples[i]);
    seen.total_area += scannable.samples[i].area;
  }
  return 100.0 * covered_area_fraction(seen, reconstructed, inlier_distance);
}

}  // namespace omtscan
