#include "solvers/routing/amtsp.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/rng.hpp"
#include "solvers/registries.hpp"
#include "solvers/routing/hungarian.hpp"
#include "solvers/routing/sequencer.hpp"

namespace omtscan {

namespace {

// Squared distance between tasks a and b (indices into problem.tasks): in the plane when positions
// are given, else the squared matrix distance.
struct TaskMetric {
  const MultiRoutingProblem& p;
  double operator()(int a, int b) const {
    if (!p.task_positions.empty())
      return squared_distance(p.task_positions[a], p.task_positions[b]);
    const double d =
        p.distances(static_cast<std::size_t>(p.tasks[a]), static_cast<std::size_t>(p.tasks[b]));
    return d * d;
  }
};

// k-means++ seeding: the first centre uniformly, each next one with probability ~ D^2.
std::vector<int> seed_centres(int n, int k, const TaskMetric& d2, Rng& rng) {
  std::vector<int> centres{static_cast<int>(rng.integer(0, n - 1))};
  std::vector<double> best(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  while (static_cast<int>(centres.size()) < k) {
    double total = 0.0;
    for (int i = 0; i < n; ++i) {
      best[i] = std::min(best[i], d2(i, centres.back()));
      total += best[i];
    }
    int pick = -1;
    if (total > 0.0) {
      double r = rng.uniform(0.0, total);
      for (int i = 0; i < n && pick < 0; ++i) {
        r -= best[i];
        if (r <= 0.0 && best[i] > 0.0) pick = i;
      }
    }
    if (pick < 0) {  // all remaining points coincide with centres (or rounding): first unused point
      for (int i = 0; i < n && pick < 0; ++i) {
        if (std::find(centres.begin(), centres.end(), i) == centres.end()) pick = i;
      }
    }
    centres.push_back(pick);
  }
  return centres;
}

// Cluster label of each task, k clusters (k <= n), every cluster non-empty.
std::vector<int> cluster(const MultiRoutingProblem& p, int k, int max_iter, Rng& rng,
                         int& iterations) {
  const int n = static_cast<int>(p.tasks.size());
  const TaskMetric d2{p};
  const std::vector<int> seeds = seed_centres(n, k, d2, rng);
  const bool planar = !p.task_positions.empty();
  std::vector<Point2> centroid(static_cast<std::size_t>(k));
  std::vector<int> medoid(seeds);
  if (planar) {
    for (int c = 0; c < k; ++c) centroid[c] = p.task_positions[seeds[c]];
  }
  auto dist_to = [&](int i, int c) {
    return planar ? squared_distance(p.task_positions[i], centroid[c]) : d2(i, medoid[c]);
  };
  std::vector<int> label(static_cast<std::size_t>(n), -1);
  iterations = 0;
  for (int it = 0; it < max_iter; ++it) {
    ++iterations;
    bool changed = false;
    for (int i = 0; i < n; ++i) {
      int best = 0;
      for (int c = 1; c < k; ++c) {
        if (dist_to(i, c) < dist_to(i, best)) best = c;
      }
      if (label[i] != best) changed = true;
      label[i] = best;
    }
    // An empty cluster takes the task farthest from its own centre, so that K stays R.
    std::vector<int> count(static_cast<std::size_t>(k), 0);
    for (int l : label) ++count[l];
    for (int c = 0; c < k; ++c) {
      if (count[c] > 0) continue;
      int far = -1;
      double far_d = -1.0;
      for (int i = 0; i < n; ++i) {
        if (count[label[i]] > 1 && dist_to(i, label[i]) > far_d)
          far_d = dist_to(i, label[i]), far = i;
      }
      if (far < 0) continue;
      --count[label[far]];
      label[far] = c;
      count[c] = 1;
      changed = true;
    }
    if (!changed && it > 0) break;
    for (int c = 0; c < k; ++c) {
      if (planar) {
        Point2 sum{};
        int cnt = 0;
        for (int i = 0; i < n; ++i) {
          if (label[i] == c) sum += p.task_positions[i], ++cnt;
        }
        if (cnt > 0) centroid[c] = sum / cnt;
      } else {
        // Medoid: the member with the least summed distance to the other members.
        double best = std::numeric_limits<double>::infinity();
        for (int i = 0; i < n; ++i) {
          if (label[i] != c) continue;
          double s = 0.0;
          for (int j = 0; j < n; ++j) {
            if (label[j] == c) s += std::sqrt(d2(i, j));
          }
          if (s < best) best = s, medoid[c] = i;
        }
      }
    }
  }
  return label;
}

class Amtsp final : public Dispatcher {
 public:
  explicit Amtsp(AmtspOptions o)
      : o_(std::move(o)), sequencer_(sequencer_registry().create(o_.sequencer)) {}

  std::string_view name() const override { return "amtsp"; }

 protected:
  DispatchResult solve(const MultiRoutingProblem& p) const override {
    DispatchResult result;
    const int robots = static_cast<int>(p.robot_count());
    const int n = static_cast<int>(p.tasks.size());
    result.routes.resize(static_cast<std::size_t>(robots));
    for (int r = 0; r < robots; ++r) result.routes[r] = {p.robot_starts[r]};
    if (n == 0) {
      measure_routes(p, result);
      result.summary = SolveSummary::success("amtsp", 0, "no tasks");
      return result;
    }
    const int k = std::min(robots, n);
    Rng rng = Rng(o_.seed).split("amtsp");
    double best_cost = std::numeric_limits<double>::infinity();
    int total_iterations = 0;
    for (int restart = 0; restart < o_.restarts; ++restart) {
      int iters = 0;
      const std::vector<int> label = cluster(p, k, o_.kmeans_iterations, rng, iters);
      total_iterations += iters;
      std::vector<std::vector<int>> members(static_cast<std::size_t>(k));
      for (int i = 0; i < n; ++i) members[label[i]].push_back(p.tasks[i]);
      // Price every (cluster, robot) pair by an open path from the robot through the cluster.
      std::vector<double> cost(static_cast<std::size_t>(k) * robots);
      std::vector<std::vector<int>> path(static_cast<std::size_t>(k) * robots);
      for (int c = 0; c < k; ++c) {
        for (int r = 0; r < robots; ++r) {
          RoutingProblem rp;
          rp.start = p.robot_starts[r];
          rp.tasks = members[c];
          rp.distances = p.distances;
          RoutingResult rr = sequencer_->sequence(rp);
          if (!rr.summary.usable()) {
            result.summary = SolveSummary::failure(
                "amtsp", SolveStatus::kFailed, "cluster sequencer failed: " + rr.summary.brief());
            return result;
          }
          cost[static_cast<std::size_t>(c) * robots + r] = rr.length;
          path[static_cast<std::size_t>(c) * robots + r] = std::move(rr.order);
        }
      }
      const std::vector<int> robot_of = p.objective == MultiObjective::kMinMax
                                            ? routing_detail::bottleneck_assignment(k, robots, cost)
                                            : routing_detail::min_cost_assignment(k, robots, cost);
      std::vector<std::vector<int>> routes(static_cast<std::size_t>(robots));
      for (int r = 0; r < robots; ++r) routes[r] = {p.robot_starts[r]};
      for (int c = 0; c < k; ++c)
        routes[robot_of[c]] = path[static_cast<std::size_t>(c) * robots + robot_of[c]];
      const double value = p.cost(routes);
      if (value < best_cost) {
        best_cost = value;
        result.routes = std::move(routes);
      }
    }
    measure_routes(p, result);
    result.summary = SolveSummary::success(
        "amtsp", total_iterations,
        fmt::format("K = {}, {} restarts, {} k-means iterations, clusters by {}", k, o_.restarts,
                    total_iterations, o_.sequencer));
    return result;
  }

 private:
  AmtspOptions o_;
  std::unique_ptr<Sequencer> sequencer_;
};

}  // namespace

BackendInfo amtsp_backend_info() {
  const AmtspOptions d;
  return {
      "amtsp",
      "AmTSP (Faigl et al. 2012): k-means with K = R, cluster path costs, Hungarian assignment",
      {ParamSpec::integer("restarts", d.restarts, 1, 1000, "clusterings tried; the best is kept"),
       ParamSpec::integer("kmeans_iterations", d.kmeans_iterations, 1, 100000,
                          "cap per clustering"),
       ParamSpec::text("sequencer", d.sequencer, {"christofides", "nearest"},
                       "sequencer that prices and orders each cluster"),
       ParamSpec::text("objective", "min_sum", multi_objective_names().names(),
                       "what the planner asks of the joint routes: min_sum = total length, "
                       "min_max = the longest route"),
       ParamSpec::integer("seed", static_cast<std::int64_t>(d.seed), 0, std::nullopt,
                          "random seed")}};
}

std::unique_ptr<Dispatcher> make_amtsp_dispatcher(const AmtspOptions& options) {
  return std::make_unique<Amtsp>(options);
}

std::unique_ptr<Dispatcher> make_amtsp_dispatcher(const ParamSet& params) {
  AmtspOptions o;
  o.restarts = static_cast<int>(params.get_int("restarts"));
  o.kmeans_iterations = static_cast<int>(params.get_int("kmeans_iterations"));
  o.sequencer = params.get_string("sequencer");
  o.seed = static_cast<std::uint64_t>(params.get_int("seed"));
  return make_amtsp_dispatcher(o);
}

}  // namespace omtscan
