// Fuzzes the TSPLIB readers: any input must parse or throw omtscan::Error, never crash, hang or
// leak. A parsed instance must give a symmetric, finite, non-negative matrix, and small ones must
// solve to a valid tour; a parsed tour must survive its own round trip through format_tsplib_tour.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "io/tsplib.hpp"
#include "solvers/registries.hpp"
#include "solvers/routing/sequencer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const omtscan::TsplibInstance inst = omtscan::parse_tsplib(text, "fuzz.tsp");
    if (inst.dimension <= 200) {
      const omtscan::DistanceMatrix d = inst.distance_matrix();
      for (std::size_t i = 0; i < d.size(); ++i) {
        for (std::size_t j = 0; j < d.size(); ++j) {
          if (!std::isfinite(d(i, j)) || d(i, j) < 0 || d(i, j) != d(j, i)) __builtin_trap();
        }
      }
      if (inst.dimension <= 40) {
        omtscan::RoutingProblem p;
        p.end_rule = omtscan::EndRule::kClosed;
        p.distances = d;
        for (int i = 1; i < inst.dimension; ++i) p.tasks.push_back(i);
        const auto r = omtscan::sequencer_registry().create("christofides")->sequence(p);
        if (!r.summary.usable() || !p.check_route(r.order).empty()) __builtin_trap();
      }
    }
  } catch (const omtscan::Error&) {
  }
  try {
    const std::vector<int> tour = omtscan::parse_tsplib_tour(text, "fuzz.tour");
    const std::string again = omtscan::format_tsplib_tour("fuzz", tour);
    if (omtscan::parse_tsplib_tour(again, "round.tour", static_cast<int>(tour.size())) != tour)
      __builtin_trap();
  } catch (const omtscan::Error&) {
  }
  return 0;
}
