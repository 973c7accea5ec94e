// Geodesic fields and distance transforms on a 125 m^2-sized grid (0.1 m cells).
#include <benchmark/benchmark.h>

#include "formulations/grid/distance_field.hpp"
#include "formulations/grid/geodesic.hpp"

namespace {

omtscan::TraversableGrid room_grid() {
  omtscan::TraversableGrid g(omtscan::GridGeometry{{0, 0}, 0.1, 125, 100}, 1);
  for (int y = 0; y < 80; ++y) g[omtscan::Cell{60, y}] = 0;
  return g;
}

void BM_GeodesicField(benchmark::State& state) {
  const auto g = room_grid();
  const omtscan::Cell src[] = {{5, 5}};
  for (auto _ : state) benchmark::DoNotOptimize(omtscan::geodesic_field(g, src));
}
BENCHMARK(BM_GeodesicField)->Unit(benchmark::kMillisecond);

// One source, distances only (the route oracle's fields).
void BM_GeodesicDistance(benchmark::State& state) {
  const auto g = room_grid();
  for (auto _ : state) benchmark::DoNotOptimize(omtscan::geodesic_distance(g, {5, 5}));
}
BENCHMARK(BM_GeodesicDistance)->Unit(benchmark::kMillisecond);

void BM_DistanceTransform(benchmark::State& state) {
  auto g = room_grid();
  for (auto& c : g.data()) c = c ? 0 : 1;
  for (auto _ : state) benchmark::DoNotOptimize(omtscan::euclidean_distance_transform(g));
}
BENCHMARK(BM_DistanceTransform)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
