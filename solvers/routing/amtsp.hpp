// `amtsp` (the AmTSP baseline, after Faigl et al. 2012): cluster the goals by k-means with K = R,
// price every (robot, cluster) pair by the length of an open TSP path from the robot through the
// cluster, and give clusters to robots by an optimal assignment (Hungarian; bottleneck for
// min-max). A few seeded restarts of the clustering keep the best result; there is no refinement.
// With task positions k-means runs in the plane (Lloyd); without, k-medoids on the distance matrix.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "core/param.hpp"
#include "solvers/routing/dispatcher.hpp"

namespace omtscan {

struct AmtspOptions {
  int restarts = 3;             // clusterings tried (k-means++ seeds from the run seed)
  int kmeans_iterations = 100;  // cap per clustering
  std::string sequencer =
      "christofides";  // prices and orders each cluster (a registered sequencer)
  std::uint64_t seed = 0;
};

BackendInfo amtsp_backend_info();
std::unique_ptr<Dispatcher> make_amtsp_dispatcher(const ParamSet& params);
std::unique_ptr<Dispatcher> make_amtsp_dispatcher(const AmtspOptions& options);

}  // namespace omtscan
