// Weighted set cover (the coverage oracle, issue 19): elements with weights (surface samples and
// the area each stands for), sets of elements (what one candidate view validly scans); choose few
// sets whose union reaches a target weight. Greedy (largest uncovered weight first, lazily
// re-evaluated) is within H(max set size) of the fewest sets; exact search is for tests and tiny
// instances only.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/solve_status.hpp"

namespace omtscan {

struct SetCoverProblem {
  std::vector<double> weights;                   // per element, >= 0
  std::vector<std::vector<std::uint32_t>> sets;  // element indices
  double target = 0.0;                           // weight to reach (capped at what all sets cover)
  /// Empty when well formed, else the broken field and why.
  std::string validate() const;
};

struct SetCoverResult {
  std::vector<int> chosen;  // set indices, in the order chosen
  double covered = 0.0;     // weight of the union of the chosen sets
  double coverable = 0.0;   // weight of the union of all sets
  SolveSummary summary;     // kSuccess when the target (or all that is coverable) was reached
};

/// Called after each set greedy chooses (its index); true ends the cover there (a goal measured
/// otherwise than by the problem's own weights).
using SetCoverStop = std::function<bool(int chosen)>;

/// Greedy: repeatedly the set that adds the most uncovered weight (ties: lower index), until the
/// target or everything coverable is covered, no set adds more than min_gain, or `stop` says so.
/// Elements marked in `covered` (one flag per element, or empty) count as covered already.
SetCoverResult greedy_set_cover(const SetCoverProblem& problem, double min_gain = 0.0,
                                const SetCoverStop& stop = {},
                                const std::vector<char>& covered = {});
/// The fewest sets reaching min(target, coverable) (ties: the larger covered weight, then the
/// lexicographically smallest indices), by exhaustive search. Throws InvalidArgument for more
/// than 24 sets.
SetCoverResult exact_set_cover(const SetCoverProblem& problem);

}  // namespace omtscan
