// Local search that shortens a route without changing its start (and fixed end): 2-opt (reverse a
// stretch) and Or-opt (move a run of 1-3 tasks elsewhere, either way round). Candidate moves come
// from neighbour lists and a queue of "dirty" nodes (don't-look bits), so a pass over n = 1000
// nodes costs O(n k) evaluations rather than O(n^2). Usable after any sequencer, on closed tours
// and on open paths; a move is applied only when it shortens the route, so polish never worsens it.
#pragma once

#include <string>
#include <vector>

#include "core/param.hpp"
#include "formulations/routing/routing_problem.hpp"

namespace omtscan {

enum class PolishMove { kTwoOpt, kOrOpt };
const EnumNames<PolishMove>& polish_move_names();  // "two_opt", "or_opt"

struct PolishOptions {
  std::vector<PolishMove> moves;  // applied in this order, repeated until none improves
  int neighbors = 10;             // candidate list length per node
  int max_rounds = 100;           // cap on repetitions of the whole list
};

struct PolishStats {
  int improvements = 0;  // moves applied
  int rounds = 0;
  double before = 0.0;
  double after = 0.0;
};

/// Polishes `order` (node indices, a valid route of `problem`) in place.
PolishStats polish_route(const RoutingProblem& problem, std::vector<int>& order,
                         const PolishOptions& options);

/// The declared parameters every sequencer offers: `polish` (list of two_opt, or_opt) and
/// `polish_neighbors`.
std::vector<ParamSpec> polish_param_specs();
/// Reads those parameters from a resolved parameter set.
PolishOptions polish_options_from(const ParamSet& params);

namespace routing_detail {
struct LocalRoute;
/// The same on a route in local ids (solvers/routing/local_route.hpp).
PolishStats polish_local(const LocalRoute& route, std::vector<int>& order,
                         const PolishOptions& options);
}  // namespace routing_detail

}  // namespace omtscan
