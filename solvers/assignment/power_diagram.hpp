// power_diagram (NoLloyd baseline): capacity-constrained centroidal power diagrams (Xin et al.
// 2016) of the task positions, Euclidean, with CGAL's Regular_triangulation_2 (all CGAL code
// lives in power_diagram.cpp).
//
// Per connected component of the free space (robots only take tasks they can reach), the
// component's tasks are shared out by integer quotas proportional to C_r (largest remainder) —
// every task is assigned, so quotas exceed ceil(C_r) when the capacities sum to less than K
// (unequal speeds). Sites start at the robots. One iteration:
//  1. Weights, so that every power cell (power distance |x - s_r|^2 - w_r) holds exactly its
//     quota. The capacitated least-squares assignment of the tasks to the sites (transport with
//     cost |x - s_r|^2 and the quotas, solved exactly by the network simplex of transport.hpp) is
//     a power diagram (Aurenhammer, Hoffmann and Aronov 1998). Its weights are the solutions of
//     the difference constraints w_j - w_i <= min_{t in cell i} (c(t, j) - c(t, i)) - m: feasible
//     for every margin m up to the minimum cycle mean of those bounds (Karp's algorithm over the
//     sites), and solved by Bellman-Ford; we take m = half that mean, so every task lies strictly
//     inside its cell. Only if no positive margin exists (cost-rounding ties) or CGAL disagrees,
//     a cell-side auction polishes the weights: while a cell holds more than its quota, the most
//     over-full one lowers its weight to halfway between the margins of its q-th and (q+1)-th
//     task. Weights only fall, so a cell that reached its quota never drops below it again; the
//     auction ends (with a step cap as a safeguard).
//  2. Cells. The regular triangulation of the weighted sites locates every task in its power cell
//     (nearest_power_vertex, exact predicates); that is the assignment.
//  3. Sites move to the mean of their cell's tasks.
// Repeated until the cells stop changing or max_iterations. Tasks and sites are moved by a fixed
// sub-millimetre spiral offset (simulation of simplicity) so that coincident tasks or robots can
// still be split by a power diagram.
#pragma once

#include "solvers/assignment/assigner.hpp"

namespace omtscan {

struct PowerDiagramOptions {
  int max_iterations = 50;       // centroid (Lloyd) iterations
  int max_weight_steps = 20000;  // auction steps per weight polish (rarely needed)
};

class PowerDiagramAssigner final : public Assigner {
 public:
  explicit PowerDiagramAssigner(PowerDiagramOptions options = {});
  std::string_view name() const override { return "power_diagram"; }

 protected:
  AssignmentResult solve(const AssignmentGeodesics& geo) const override;

 private:
  PowerDiagramOptions options_;
};

}  // namespace omtscan
