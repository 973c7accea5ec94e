#include "solvers/routing/local_route.hpp"

namespace omtscan::routing_detail {

LocalRoute::LocalRoute(const RoutingProblem& p) : end_rule(p.end_rule) {
  nodes.reserve(p.tasks.size() + 1);
  nodes.push_back(p.start);
  nodes.insert(nodes.end(), p.tasks.begin(), p.tasks.end());
  const std::size_t m = nodes.size();
  dist.resize(m * m);
  for (std::size_t i = 0; i < m; ++i) {
    const auto row = p.distances.row(static_cast<std::size_t>(nodes[i]));
    for (std::size_t j = 0; j < m; ++j) dist[i * m + j] = row[static_cast<std::size_t>(nodes[j])];
  }
  if (p.end_rule == EndRule::kFixed) {
    for (std::size_t k = 0; k < p.tasks.size(); ++k) {
      if (p.tasks[k] == p.end) end = static_cast<int>(k + 1);
    }
  }
}

double LocalRoute::length(const std::vector<int>& order) const {
  double len = 0.0;
  for (std::size_t k = 1; k < order.size(); ++k) len += (*this)(order[k - 1], order[k]);
  if (end_rule == EndRule::kClosed && order.size() > 1) len += (*this)(order.back(), order.front());
  return len;
}

std::vector<int> LocalRoute::to_nodes(const std::vector<int>& order) const {
  std::vector<int> out;
  out.reserve(order.size());
  for (int v : order) out.push_back(nodes[static_cast<std::size_t>(v)]);
  return out;
}

}  // namespace omtscan::routing_detail
