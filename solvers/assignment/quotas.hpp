// Integer task quotas proportional to real weights (largest-remainder apportionment); shared by the
// back-ends that split every task instead of capping at C_r.
#pragma once

#include <vector>

namespace omtscan {

/// Integers q_i >= 0 with sum q_i = total and q_i as close to total * w_i / sum(w) as rounding
/// allows (largest remainder, ties to the lower index). When total >= weights.size() every q_i is
/// at least 1 (taken from the largest quotas), so that each participant gets something. All weights
/// zero: an even split.
std::vector<int> proportional_quotas(const std::vector<double>& weights, int total);

}  // namespace omtscan
