// Internal: minimum-weight perfect matching on a complete graph, by LEMON's Edmonds blossom
// implementation. Kept behind this C++17-clean interface because LEMON 1.3's graph maps use
// std::allocator members removed in C++20: min_weight_matching.cpp alone is compiled as C++17.
#pragma once

#include <vector>

namespace omtscan::routing_detail {

/// k nodes (k even), weights row-major k x k (symmetric; +inf marks a forbidden pair).
/// Returns mate[i] for every node, or an empty vector when no perfect matching exists.
std::vector<int> min_weight_perfect_matching(int k, const std::vector<double>& weights);

}  // namespace omtscan::routing_detail
