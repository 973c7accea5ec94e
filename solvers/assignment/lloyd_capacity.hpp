// lloyd_capacity: the paper's OMT solver (DESIGN.md section 5).
//
// Clusters start as one per robot, seeded at the robot's cell. One Lloyd iteration is
//  1. a capacitated assignment on geodesic distance to the cluster centres: all (task, cluster)
//     pairs in increasing distance, a task taking the first cluster with room; a task left over
//     (total capacity too small) joins its nearest cluster, which is then over capacity;
//  2. capacity relaxation after Balzer et al. 2009: moves into clusters with spare room and
//     pairwise swaps between clusters (best gains first), each lowering the summed distance while
//     no capacity is exceeded, until none helps;
//  3. each centre moves to its set's centroid, snapped like the objective's w_r
//     (formulations/assignment/assignment_geodesics.hpp), within the seed's reachable space.
// Iterations repeat until neither the assignment nor a centre changes. Then, with `refine`,
// clustering refinement: in every cluster whose farthest task is more than `delta` from the
// centre, or that holds more than its capacity, that most off-centre task becomes a new seed (K
// grows), and Lloyd runs again; until no cluster yields a seed or `max_iterations` Lloyd
// iterations are spent. Finally the robot-seeded clusters are matched to the robots by the
// Hungarian method on gamma(R_r, w_c) + (|c| - C_r)^2 (kept only where it beats the identity);
// clusters seeded by refinement stay unassigned this interval.
//
// Capacities: strategy `energy` caps robot r's cluster at ceil(C_r) and refinement seeds (the
// leftover clusters) at the largest robot cap. Strategy `time` is plain K = R (no refinement)
// with quotas proportional to speed that share out every reachable task, so every robot works.
// Tasks no robot can reach are never clustered. Deterministic: no randomness.
#pragma once

#include "core/enum_names.hpp"
#include "solvers/assignment/assigner.hpp"

namespace omtscan {

enum class LloydStrategy { kEnergy, kTime };
const EnumNames<LloydStrategy>& lloyd_strategy_names();

struct LloydCapacityOptions {
  double delta = 1.0;  // m; refinement distance
  bool refine = true;  // false = the NoRefine ablation
  LloydStrategy strategy = LloydStrategy::kEnergy;
  int max_iterations = 100;  // Lloyd iterations over all refinement rounds
};

class LloydCapacityAssigner final : public Assigner {
 public:
  explicit LloydCapacityAssigner(LloydCapacityOptions options = {});
  std::string_view name() const override { return "lloyd_capacity"; }
  const LloydCapacityOptions& options() const { return options_; }

 protected:
  AssignmentResult solve(const AssignmentGeodesics& geo) const override;

 private:
  LloydCapacityOptions options_;
};

}  // namespace omtscan
