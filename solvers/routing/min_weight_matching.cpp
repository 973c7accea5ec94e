// Compiled as C++17 (see min_weight_matching.hpp); include nothing from the project but the header.
#include "solvers/routing/min_weight_matching.hpp"

#include <lemon/matching.h>
#include <lemon/smart_graph.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace omtscan::routing_detail {

std::vector<int> min_weight_perfect_matching(int k, const std::vector<double>& weights) {
  if (k == 0) return {};
  if (k % 2 != 0 || weights.size() != static_cast<std::size_t>(k) * static_cast<std::size_t>(k))
    return {};
  const auto w = [&](int i, int j) {
    return weights[static_cast<std::size_t>(i) * static_cast<std::size_t>(k) + j];
  };
  double max_w = 0.0;
  for (int i = 0; i < k; ++i) {
    for (int j = i + 1; j < k; ++j) {
      if (std::isfinite(w(i, j))) max_w = std::max(max_w, w(i, j));
    }
  }
  lemon::SmartGraph g;
  g.reserveNode(k);
  g.reserveEdge(k * (k - 1) / 2);
  std::vector<lemon::SmartGraph::Node> nodes;
  nodes.reserve(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) nodes.push_back(g.addNode());
  // Every perfect matching has k/2 edges, so maximising (C - w) minimises w; C > max w keeps the
  // transformed weights positive.
  lemon::SmartGraph::EdgeMap<double> gain(g);
  const double c = max_w + 1.0;
  for (int i = 0; i < k; ++i) {
    for (int j = i + 1; j < k; ++j) {
      if (!std::isfinite(w(i, j))) continue;
      gain[g.addEdge(nodes[i], nodes[j])] = c - w(i, j);
    }
  }
  lemon::MaxWeightedPerfectMatching<lemon::SmartGraph, lemon::SmartGraph::EdgeMap<double>> matching(
      g, gain);
  if (!matching.run()) return {};
  std::vector<int> mate(static_cast<std::size_t>(k), -1);
  for (int i = 0; i < k; ++i) {
    const lemon::SmartGraph::Node other = matching.mate(nodes[i]);
    if (other == lemon::INVALID) return {};
    mate[static_cast<std::size_t>(i)] = g.id(other);
  }
  return mate;
}

}  // namespace omtscan::routing_detail
