#include "solvers/assignment/transport.hpp"

#include <lemon/network_simplex.h>
#include <lemon/smart_graph.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "formulations/grid/geodesic.hpp"

namespace omtscan {

void TransportProblem::validate() const {
  auto bad = [](const std::string& what) { throw InvalidArgument("TransportProblem: " + what); };
  if (robots < 0 || tasks < 0) bad("robots and tasks must be >= 0");
  if (cost.size() != static_cast<std::size_t>(robots) * static_cast<std::size_t>(tasks)) {
    bad("cost must hold robots x tasks = " + std::to_string(robots * tasks) + " entries, got " +
        std::to_string(cost.size()));
  }
  for (std::size_t i = 0; i < cost.size(); ++i) {
    if (std::isnan(cost[i]) || cost[i] < 0.0)
      bad("cost[" + std::to_string(i) + "] must be >= 0 or infinite");
  }
  if (capacity.size() != static_cast<std::size_t>(robots))
    bad("capacity must hold one value per robot");
  for (std::size_t r = 0; r < capacity.size(); ++r) {
    if (capacity[r] < 0) bad("capacity[" + std::to_string(r) + "] must be >= 0");
  }
  if (!std::isfinite(unassigned_cost)) bad("unassigned_cost must be finite");
}

double TransportProblem::default_unassigned_cost() const {
  double sum = 0.0;
  for (int t = 0; t < tasks; ++t) {
    double worst = 0.0;
    for (int r = 0; r < robots; ++r) {
      const double c = cost_of(r, t);
      if (std::isfinite(c)) worst = std::max(worst, c);
    }
    sum += worst;
  }
  return 1.0 + sum;
}

double transport_cost(const TransportProblem& p, const std::vector<int>& robot_of_task) {
  if (robot_of_task.size() != static_cast<std::size_t>(p.tasks)) return kUnreachable;
  std::vector<int> load(static_cast<std::size_t>(p.robots), 0);
  const double skip = p.effective_unassigned_cost();
  double total = 0.0;
  for (int t = 0; t < p.tasks; ++t) {
    const int r = robot_of_task[static_cast<std::size_t>(t)];
    if (r < 0) {
      total += skip;
      continue;
    }
    if (r >= p.robots ||
        ++load[static_cast<std::size_t>(r)] > p.capacity[static_cast<std::size_t>(r)]) {
      return kUnreachable;
    }
    total += p.cost_of(r, t);
  }
  return total;
}

TransportSolution solve_transport(const TransportProblem& p) {
  p.validate();
  TransportSolution out;
  out.robot_of_task.assign(static_cast<std::size_t>(p.tasks), -1);
  if (p.tasks == 0) {
    out.optimal = true;
    return out;
  }
  const double skip = p.effective_unassigned_cost();
  double max_cost = skip;
  for (double c : p.cost)
    if (std::isfinite(c)) max_cost = std::max(max_cost, c);
  // Integer costs keep the simplex exact; the total stays far below 2^63.
  const double n = static_cast<double>(p.tasks) + 1.0;
  const double scale = std::min(1e6, 1e18 / (n * (max_cost + 1.0)));
  auto to_int = [scale](double c) { return static_cast<std::int64_t>(std::llround(c * scale)); };

  using Graph = lemon::SmartDigraph;
  Graph g;
  std::vector<Graph::Node> task_node, robot_node;
  for (int t = 0; t < p.tasks; ++t) task_node.push_back(g.addNode());
  for (int r = 0; r < p.robots; ++r) robot_node.push_back(g.addNode());
  const Graph::Node sink = g.addNode();
  Graph::ArcMap<int> upper(g);
  Graph::ArcMap<std::int64_t> cost(g);
  Graph::NodeMap<int> supply(g, 0);
  struct Pair {
    Graph::Arc arc;
    int robot, task;
  };
  std::vector<Pair> pairs;
  for (int t = 0; t < p.tasks; ++t) {
    supply[task_node[static_cast<std::size_t>(t)]] = 1;
    const Graph::Arc bypass = g.addArc(task_node[static_cast<std::size_t>(t)], sink);
    upper[bypass] = 1;
    cost[bypass] = to_int(skip);
    for (int r = 0; r < p.robots; ++r) {
      const double c = p.cost_of(r, t);
      if (!std::isfinite(c) || p.capacity[static_cast<std::size_t>(r)] == 0) continue;
      const Graph::Arc a =
          g.addArc(task_node[static_cast<std::size_t>(t)], robot_node[static_cast<std::size_t>(r)]);
      upper[a] = 1;
      cost[a] = to_int(c);
      pairs.push_back({a, r, t});
    }
  }
  for (int r = 0; r < p.robots; ++r) {
    const Graph::Arc a = g.addArc(robot_node[static_cast<std::size_t>(r)], sink);
    upper[a] = p.capacity[static_cast<std::size_t>(r)];
    cost[a] = 0;
  }
  supply[sink] = -p.tasks;

  lemon::NetworkSimplex<Graph, int, std::int64_t> ns(g);
  ns.upperMap(upper).costMap(cost).supplyMap(supply);
  if (ns.run() != lemon::NetworkSimplex<Graph, int, std::int64_t>::OPTIMAL) {
    out.cost = transport_cost(p, out.robot_of_task);
    return out;
  }
  for (const Pair& pr : pairs) {
    if (ns.flow(pr.arc) > 0) out.robot_of_task[static_cast<std::size_t>(pr.task)] = pr.robot;
  }
  out.cost = transport_cost(p, out.robot_of_task);
  out.optimal = true;
  return out;
}

}  // namespace omtscan
