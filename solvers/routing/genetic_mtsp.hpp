// `genetic_mtsp` (the mTSP baseline): a genetic algorithm in the style of Kirk's fixed-start open
// mTSP GA. A chromosome is a permutation of the tasks plus R-1 break points; robot r takes the r-th
// stretch as an open path from its own start. Each generation the population is shuffled into
// groups of 8; the best of each group survives unchanged and seeds seven offspring: flip, swap and
// slide of a random stretch, new breaks, and the three moves combined with new breaks. Min-sum by
// default, min-max when the problem asks for it. Fixed seed; a generation cap and a stall limit end
// the run.
#pragma once

#include <cstdint>
#include <memory>

#include "core/param.hpp"
#include "solvers/routing/dispatcher.hpp"
#include "solvers/routing/route_polish.hpp"

namespace omtscan {

struct GeneticMtspOptions {
  int population = 80;          // rounded up to a multiple of 8
  int generations = 5000;       // cap
  int stall_generations = 500;  // stop after this many generations without a better best
  std::uint64_t seed = 0;
  /// Each robot's route polished afterwards (2-opt / Or-opt; none by default, the paper's mTSP).
  PolishOptions polish{};
};

BackendInfo genetic_mtsp_backend_info();
std::unique_ptr<Dispatcher> make_genetic_mtsp_dispatcher(const ParamSet& params);
std::unique_ptr<Dispatcher> make_genetic_mtsp_dispatcher(const GeneticMtspOptions& options);

}  // namespace omtscan
