#include "run/metrics.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "core/near_points.hpp"
#include "robots/sim/ground_truth.hpp"

namespace omtscan {

namespace {

// The samples are tested on both cores; the areas are summed in sample order (the same sum
// whatever the thread count).
double covered_fraction(const sim::SurfaceSamples& samples, const NearPointIndex& index) {
  if (samples.samples.empty() || !(samples.total_area > 0) || index.size() == 0) return 0.0;
  std::vector<char> hit(samples.samples.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, hit.size(), 1024), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i)
      hit[i] = index.any_within(samples.samples[i].point) ? 1 : 0;
  });
  double covered = 0.0;
  for (std::size_t i = 0; i < hit.size(); ++i)
    if (hit[i]) covered += samples.samples[i].area;
  return covered / samples.total_area;
}

}  // namespace

double covered_area_fraction(const sim::SurfaceSamples& samples, std::span<const Vec3> points,
                             double distance) {
  if (samples.samples.empty() || !(samples.total_area > 0) || points.empty()) return 0.0;
  return covered_fraction(samples, NearPointIndex(points, distance));
}

namespace {

std::uint64_t point_hash(const Vec3& p) {
  auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  std::uint64_t h = bits(p.x) * 0x9E3779B97F4A7C15ULL;
  h = (h ^ (h >> 29) ^ bits(p.y)) * 0xbf58476d1ce4e5b9ULL;
  h = (h ^ (h >> 31) ^ bits(p.z)) * 0x94d049bb133111ebULL;
  return h ^ (h >> 32);
}

bool same_point(const Vec3& a, const Vec3& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

}  // namespace

const SurfaceDistanceCache::Slot* SurfaceDistanceCache::find(const Vec3& p) const {
  if (table_.empty()) return nullptr;
  const std::size_t mask = table_.size() - 1;
  for (std::size_t i = point_hash(p) & mask;; i = (i + 1) & mask) {
    const Slot& s = table_[i];
    if (!s.used) return nullptr;
    if (same_point(s.p, p)) return &s;
  }
}

std::vector<double> SurfaceDistanceCache::distances(const sim::RayCaster& caster,
                                                    std::span<const Vec3> points, double cap) {
  std::vector<double> out(points.size(), cap);
  std::vector<char> known(points.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 512), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      if (const Slot* s = find(points[i])) {
        out[i] = s->d;
        known[i] = 1;
      }
    }
  });
  std::vector<Vec3> ask;
  std::vector<std::size_t> at;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!known[i]) {
      ask.push_back(points[i]);
      at.push_back(i);
    }
  hits_ = points.size() - ask.size();
  const std::vector<double> fresh = sim::surface_distances(caster, ask, cap);
  for (std::size_t k = 0; k < at.size(); ++k) out[at[k]] = fresh[k];
  // The next call sees exactly these points.
  std::size_t cap_slots = 16;
  while (cap_slots < 2 * points.size()) cap_slots *= 2;
  std::vector<Slot> table(cap_slots);
  const std::size_t mask = cap_slots - 1;
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::size_t j = point_hash(points[i]) & mask;
    while (table[j].used && !same_point(table[j].p, points[i])) j = (j + 1) & mask;
    table[j] = {points[i], out[i], true};
  }
  table_ = std::move(table);
  return out;
}

ReconstructionQuality reconstruction_quality(const sim::SurfaceSamples& gt_scannable,
                                             const sim::SurfaceSamples& gt_all,
                                             std::span<const Vec3> reconstructed,
                                             const sim::RayCaster& caster,
                                             const QualityOptions& options,
                                             SurfaceDistanceCache* cache) {
  ReconstructionQuality q;
  q.reconstructed_points = reconstructed.size();
  const NearPointIndex index(reconstructed, options.inlier_distance);
  q.completeness_pct = 100.0 * covered_fraction(gt_scannable, index);
  q.completeness_all_pct = 100.0 * covered_fraction(gt_all, index);
  if (!reconstructed.empty()) {
    // TSDF zero crossings sit on a regular voxel lattice, so each point stands for about the same
    // surface area: the plain mean is the area-weighted one.
    const std::vector<double> d =
        cache ? cache->distances(caster, reconstructed, options.accuracy_cap)
              : sim::surface_distances(caster, reconstructed, options.accuracy_cap);
    double sum = 0.0, sum_sq = 0.0;
    for (double v : d) {
      const double c = std::min(v, options.accuracy_cap);
      sum += c;
      sum_sq += c * c;
    }
    q.accuracy_m = sum / static_cast<double>(d.size());
    q.accuracy_rms_m = std::sqrt(sum_sq / static_cast<double>(d.size()));
  }
  return q;
}

EnergyMetrics energy_metrics(std::span<const double> lengths, double area_m2) {
  EnergyMetrics e;
  if (lengths.empty()) return e;
  double sum = 0.0;
  for (double l : lengths) sum += l;
  e.energy_m = sum;
  e.energy_per_m2 = area_m2 > 0 ? sum / area_m2 : 0.0;
  const double mean = sum / static_cast<double>(lengths.size());
  double var = 0.0;
  for (double l : lengths) var += (l - mean) * (l - mean);
  var /= static_cast<double>(lengths.size());  // population std, as the paper's COV over the team
  e.load_balance_cov = mean > 0 ? std::sqrt(var) / mean : 0.0;
  return e;
}

double driven_off_floor_m(std::span<const PathSample> driven, const Grid2D<std::uint8_t>& floor) {
  std::vector<const PathSample*> last;
  double off = 0.0;
  for (const PathSample& s : driven) {
    if (s.robot < 0) continue;
    const auto r = static_cast<std::size_t>(s.robot);
    if (last.size() <= r) last.resize(r + 1, nullptr);
    if (const PathSample* a = last[r]) {
      const Point2 mid{0.5 * (a->x + s.x), 0.5 * (a->y + s.y)};
      const Cell c = floor.geometry().world_to_cell(mid);
      if (!floor.geometry().in_bounds(c) || floor[c] == 0)
        off += distance(Point2{a->x, a->y}, Point2{s.x, s.y});
    }
    last[r] = &s;
  }
  return off;
}

}  // namespace omtscan
