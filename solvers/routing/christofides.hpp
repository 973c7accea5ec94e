// `christofides`: minimum spanning tree + minimum-weight perfect matching of the odd-degree
// vertices (LEMON's blossom algorithm, exact) + Euler walk + shortcutting.
//
// Closed tours: the classic algorithm (<= 1.5 x optimum on metric instances).
// Open paths from the robot, two variants:
//  - "paper" (the default, as in the paper): the end is the fixed end, or else the task farthest
//  from
//    the robot; the tree is forced to contain the edge end-start, the tour is built as usual with
//    its Euler circuit read from the end through the start, and that edge is dropped.
//  - "hoogeveen" (Hoogeveen 1991): match odd(T) xor {s, t} and walk an Euler path from s to t
//    (<= 5/3 x the optimal s-t path). With a free end, odd(T) xor {s} is matched with one vertex
//    left to a dummy; that vertex becomes the end (<= 1.5 x the optimal path from s).
#pragma once

#include <memory>

#include "core/param.hpp"
#include "solvers/routing/sequencer.hpp"

namespace omtscan {

enum class ChristofidesVariant { kPaper, kHoogeveen };
const EnumNames<ChristofidesVariant>& christofides_variant_names();  // "paper", "hoogeveen"

BackendInfo christofides_backend_info();
std::unique_ptr<Sequencer> make_christofides_sequencer(const ParamSet& params);

}  // namespace omtscan
