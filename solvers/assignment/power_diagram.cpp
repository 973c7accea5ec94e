// The only translation unit that includes CGAL (slow to compile).
#include "solvers/assignment/power_diagram.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Regular_triangulation_face_base_2.h>
#include <CGAL/Regular_triangulation_vertex_base_2.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "solvers/assignment/quotas.hpp"
#include "solvers/assignment/transport.hpp"

namespace omtscan {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb =
    CGAL::Triangulation_vertex_base_with_info_2<int, Kernel,
                                                CGAL::Regular_triangulation_vertex_base_2<Kernel>>;
using Fb = CGAL::Regular_triangulation_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Regular = CGAL::Regular_triangulation_2<Kernel, Tds>;
using WPoint = Kernel::Weighted_point_2;
using BPoint = Kernel::Point_2;

// Vogel spiral: distinct, deterministic, sub-millimetre offsets.
Point2 spiral(std::size_t i, std::size_t n, double radius) {
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  const double rho = radius * std::sqrt((static_cast<double>(i) + 0.5) /
                                        static_cast<double>(std::max<std::size_t>(n, 1)));
  return {rho * std::cos(golden * static_cast<double>(i)),
          rho * std::sin(golden * static_cast<double>(i))};
}

constexpr double kTaskJitter = 1e-4;  // m
constexpr double kSiteJitter = 1e-5;  // m

// One connected component: its tasks, robots and quotas, and the diagram's state.
struct Component {
  std::vector<int> tasks;   // global task indices
  std::vector<int> robots;  // global robot indices
  std::vector<int> quota;   // per local robot
  std::vector<Point2> points;
  std::vector<Point2> sites;
  std::vector<double> weight;
  std::vector<int> cell;  // per local task: local robot
  bool converged = false;
  bool exact = true;  // cells hold exactly their quotas
};

double power(const Component& c, std::size_t i, std::size_t p) {
  return squared_distance(c.points[p], c.sites[i]) - c.weight[i];
}

std::size_t best_cell(const Component& c, std::size_t p) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < c.sites.size(); ++i) {
    if (power(c, i, p) < power(c, best, p)) best = i;
  }
  return best;
}

// The cell-side auction; true when every cell holds its quota.
bool solve_weights(Component& c, int max_steps) {
  const std::size_t M = c.sites.size(), N = c.points.size();
  std::vector<std::size_t> owner(N);
  std::vector<int> count(M);
  std::vector<double> margin;
  for (int step = 0;; ++step) {
    std::fill(count.begin(), count.end(), 0);
    for (std::size_t p = 0; p < N; ++p) ++count[owner[p] = best_cell(c, p)];
    std::size_t worst = M;
    int excess = 0;
    for (std::size_t i = 0; i < M; ++i) {
      if (count[i] - c.quota[i] > excess) {
        excess = count[i] - c.quota[i];
        worst = i;
      }
    }
    if (worst == M) return true;
    if (step >= max_steps) return false;
    // Task p stays in `worst` iff margin_p < w_worst.
    margin.clear();
    for (std::size_t p = 0; p < N; ++p) {
      if (owner[p] != worst) continue;
      double other = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < M; ++j) {
        if (j != worst) other = std::min(other, power(c, j, p));
      }
      margin.push_back(squared_distance(c.points[p], c.sites[worst]) - other);
    }
    std::sort(margin.begin(), margin.end());
    const int q = c.quota[worst];
    c.weight[worst] =
        q == 0
            ? margin.front() - 1e-6 * (1.0 + std::abs(margin.front()))
            : 0.5 * (margin[static_cast<std::size_t>(q - 1)] + margin[static_cast<std::size_t>(q)]);
  }
}

// Exact weights. The capacitated least-squares assignment (transport with cost |x - s|^2 and
// the quotas as capacities) is a power diagram (Aurenhammer, Hoffmann and Aronov 1998): with
// d_ij = min over tasks t of cell i of (c(t, j) - c(t, i)), weights with
// w_j - w_i <= d_ij - margin put every task strictly inside its cell. These are difference
// constraints: a margin is feasible iff it is at most the minimum cycle mean of d (Karp), and
// Bellman-Ford then gives the weights. We take half the minimum cycle mean as the margin.
// Returns false when the transport failed or left no positive margin (rounding ties).
bool exact_weights(Component& c) {
  const std::size_t M = c.sites.size(), N = c.points.size();
  TransportProblem tp;
  tp.robots = static_cast<int>(M);
  tp.tasks = static_cast<int>(N);
  tp.cost.resize(M * N);
  for (std::size_t i = 0; i < M; ++i)
    for (std::size_t p = 0; p < N; ++p)
      tp.cost[i * N + p] = squared_distance(c.points[p], c.sites[i]);
  tp.capacity = c.quota;
  const TransportSolution sol = solve_transport(tp);
  if (!sol.optimal) return false;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(M * M, inf);
  for (std::size_t p = 0; p < N; ++p) {
    const int owner = sol.robot_of_task[p];
    if (owner < 0) return false;
    const std::size_t i = static_cast<std::size_t>(owner);
    for (std::size_t j = 0; j < M; ++j) {
      if (j != i) d[i * M + j] = std::min(d[i * M + j], tp.cost[j * N + p] - tp.cost[i * N + p]);
    }
  }
  // Karp: F[k][v] = least weight of a k-edge walk ending at v (from any start).
  std::vector<double> F((M + 1) * M, inf);
  for (std::size_t v = 0; v < M; ++v) F[v] = 0.0;
  for (std::size_t k = 1; k <= M; ++k)
    for (std::size_t u = 0; u < M; ++u) {
      if (!std::isfinite(F[(k - 1) * M + u])) continue;
      for (std::size_t v = 0; v < M; ++v) {
        if (std::isfinite(d[u * M + v]))
          F[k * M + v] = std::min(F[k * M + v], F[(k - 1) * M + u] + d[u * M + v]);
      }
    }
  double lambda = inf;
  for (std::size_t v = 0; v < M; ++v) {
    if (!std::isfinite(F[M * M + v])) continue;
    double worst = -inf;
    for (std::size_t k = 0; k < M; ++k) {
      if (std::isfinite(F[k * M + v]))
        worst = std::max(worst, (F[M * M + v] - F[k * M + v]) / static_cast<double>(M - k));
    }
    lambda = std::min(lambda, worst);
  }
  if (!(lambda > 0.0)) return false;
  const double margin = std::isfinite(lambda) ? 0.5 * lambda : 1.0;
  std::vector<double> w(M, 0.0);  // Bellman-Ford from a virtual source joined to every site
  for (std::size_t round = 0; round < M; ++round) {
    bool changed = false;
    for (std::size_t i = 0; i < M; ++i)
      for (std::size_t j = 0; j < M; ++j) {
        if (std::isfinite(d[i * M + j]) && w[i] + d[i * M + j] - margin < w[j]) {
          w[j] = w[i] + d[i * M + j] - margin;
          changed = true;
        }
      }
    if (!changed) break;
  }
  c.weight = w;
  return true;
}

// The power cells by the regular triangulation (exact predicates).
std::vector<int> locate_cells(const Component& c) {
  Regular rt;
  for (std::size_t i = 0; i < c.sites.size(); ++i) {
    auto v = rt.insert(WPoint(BPoint(c.sites[i].x, c.sites[i].y), c.weight[i]));
    v->info() = static_cast<int>(i);
  }
  std::vector<int> cell(c.points.size(), 0);
  for (std::size_t p = 0; p < c.points.size(); ++p) {
    cell[p] = rt.nearest_power_vertex(BPoint(c.points[p].x, c.points[p].y))->info();
  }
  return cell;
}

}  // namespace

PowerDiagramAssigner::PowerDiagramAssigner(PowerDiagramOptions options) : options_(options) {
  if (options_.max_iterations < 1)
    throw InvalidArgument("power_diagram: max_iterations must be >= 1");
  if (options_.max_weight_steps < 1)
    throw InvalidArgument("power_diagram: max_weight_steps must be >= 1");
}

AssignmentResult PowerDiagramAssigner::solve(const AssignmentGeodesics& geo) const {
  const std::size_t R = geo.robots(), K = geo.tasks();
  // Components: a task belongs with the robots that reach it (reachability is an equivalence).
  std::vector<Component> comps;
  std::vector<int> comp_of_first_robot(R, -1);
  for (std::size_t t = 0; t < K; ++t) {
    std::vector<int> reach;
    for (std::size_t r = 0; r < R; ++r)
      if (geo.reachable(r, t)) reach.push_back(static_cast<int>(r));
    if (reach.empty()) continue;
    int& ci = comp_of_first_robot[static_cast<std::size_t>(reach.front())];
    if (ci < 0) {
      ci = static_cast<int>(comps.size());
      comps.emplace_back();
      comps.back().robots = reach;
    }
    comps[static_cast<std::size_t>(ci)].tasks.push_back(static_cast<int>(t));
  }
  bool within_caps = true;
  for (Component& c : comps) {
    std::vector<double> w;
    for (int r : c.robots) w.push_back(geo.capacities()[static_cast<std::size_t>(r)]);
    c.quota = proportional_quotas(w, static_cast<int>(c.tasks.size()));
    for (std::size_t i = 0; i < c.robots.size(); ++i) {
      if (c.quota[i] > capacity_limit(geo.capacities()[static_cast<std::size_t>(c.robots[i])]))
        within_caps = false;
      c.sites.push_back(geo.robot_position(static_cast<std::size_t>(c.robots[i])) +
                        spiral(static_cast<std::size_t>(c.robots[i]), R, kSiteJitter));
    }
    for (int t : c.tasks) {
      c.points.push_back(geo.task_position(static_cast<std::size_t>(t)) +
                         spiral(static_cast<std::size_t>(t), K, kTaskJitter));
    }
    c.weight.assign(c.robots.size(), 0.0);
    c.cell.assign(c.tasks.size(), -1);
    if (c.robots.size() == 1) {  // nothing to split
      std::fill(c.cell.begin(), c.cell.end(), 0);
      c.converged = true;
    }
  }

  auto labels = [&] {
    std::vector<int> l(K, -1);
    for (const Component& c : comps) {
      for (std::size_t p = 0; p < c.tasks.size(); ++p) {
        if (c.cell[p] >= 0)
          l[static_cast<std::size_t>(c.tasks[p])] = c.robots[static_cast<std::size_t>(c.cell[p])];
      }
    }
    return l;
  };

  AssignmentResult result;
  int it = 0, solves = 0, polished = 0;
  bool all_converged =
      std::all_of(comps.begin(), comps.end(), [](const Component& c) { return c.converged; });
  while (!all_converged && it < options_.max_iterations) {
    ++it;
    for (Component& c : comps) {
      if (c.converged) continue;
      auto locate = [&c](std::vector<int>& count) {
        const std::vector<int> cell = locate_cells(c);
        count.assign(c.sites.size(), 0);
        for (int i : cell) ++count[static_cast<std::size_t>(i)];
        return cell;
      };
      std::vector<int> count;
      std::vector<int> cell;
      if (exact_weights(c)) cell = locate(count);
      if (cell.empty() || count != c.quota) {  // no strict margin, or a disagreement at a boundary
        solve_weights(c, options_.max_weight_steps);
        cell = locate(count);
        ++polished;
      }
      ++solves;
      c.exact = count == c.quota;
      c.converged = cell == c.cell;
      c.cell = cell;
      for (std::size_t i = 0; i < c.sites.size(); ++i) {
        if (count[i] == 0) continue;
        Point2 sum{};
        for (std::size_t p = 0; p < cell.size(); ++p)
          if (cell[p] == static_cast<int>(i)) sum += c.points[p];
        c.sites[i] = sum / static_cast<double>(count[i]) +
                     spiral(static_cast<std::size_t>(c.robots[i]), R, kSiteJitter);
      }
    }
    result.objective_history.push_back(
        evaluate_objective(geo, Assignment::from_labels(labels(), R)).total());
    all_converged =
        std::all_of(comps.begin(), comps.end(), [](const Component& c) { return c.converged; });
  }
  const bool exact =
      std::all_of(comps.begin(), comps.end(), [](const Component& c) { return c.exact; });
  result.assignment = Assignment::from_labels(labels(), R);
  result.respects_capacities = within_caps && exact;
  const std::string weights =
      fmt::format("{} weight solves, {} needed the auction polish", solves, polished);
  if (all_converged && exact) {
    result.summary = SolveSummary::success("", it, weights);
  } else {
    result.summary =
        SolveSummary::failure("", SolveStatus::kApproximate,
                              (!exact ? "some cell does not hold its quota (auction step cap); "
                                      : "stopped at the iteration cap; ") +
                                  weights);
    result.summary.iterations = it;
  }
  return result;
}

}  // namespace omtscan
