#include "solvers/routing/genetic_mtsp.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

#include "core/rng.hpp"

namespace omtscan {

namespace {

struct Fitness {
  double primary = 0.0;    // the objective
  double secondary = 0.0;  // total length, to break ties of min-max
  bool operator<(const Fitness& o) const {
    return primary < o.primary || (primary == o.primary && secondary < o.secondary);
  }
};

struct Individual {
  std::vector<int> perm;    // task positions 0..n-1
  std::vector<int> breaks;  // R-1 sorted cut points in [0, n]
};

class GeneticMtsp final : public Dispatcher {
 public:
  explicit GeneticMtsp(GeneticMtspOptions o) : o_(o) {
    o_.population = std::max(8, (o_.population + 7) / 8 * 8);
  }

  std::string_view name() const override { return "genetic_mtsp"; }

 protected:
  DispatchResult solve(const MultiRoutingProblem& p) const override {
    DispatchResult result;
    const int robots = static_cast<int>(p.robot_count());
    const int n = static_cast<int>(p.tasks.size());
    // Local matrix: robots 0..R-1, then tasks R..R+n-1.
    const int m = robots + n;
    std::vector<double> d(static_cast<std::size_t>(m) * m);
    auto node = [&](int i) {
      return static_cast<std::size_t>(i < robots ? p.robot_starts[i] : p.tasks[i - robots]);
    };
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m; ++j)
        d[static_cast<std::size_t>(i) * m + j] = p.distances(node(i), node(j));
    }
    auto dist = [&](int i, int j) { return d[static_cast<std::size_t>(i) * m + j]; };
    const bool min_max = p.objective == MultiObjective::kMinMax;
    auto evaluate = [&](const Individual& ind) {
      Fitness f;
      for (int r = 0; r < robots; ++r) {
        const int lo = r == 0 ? 0 : ind.breaks[r - 1];
        const int hi = r == robots - 1 ? n : ind.breaks[r];
        if (lo >= hi) continue;
        double len = dist(r, robots + ind.perm[lo]);
        for (int k = lo + 1; k < hi; ++k)
          len += dist(robots + ind.perm[k - 1], robots + ind.perm[k]);
        f.secondary += len;
        f.primary = std::max(f.primary, len);
      }
      if (!min_max) f.primary = f.secondary;
      return f;
    };

    Rng rng = Rng(o_.seed).split("genetic_mtsp");
    auto random_breaks = [&](std::vector<int>& b) {
      b.resize(static_cast<std::size_t>(robots - 1));
      for (int& x : b) x = static_cast<int>(rng.integer(0, n));
      std::sort(b.begin(), b.end());
    };
    const int pop = o_.population;
    std::vector<Individual> population(static_cast<std::size_t>(pop));
    for (auto& ind : population) {
      ind.perm.resize(static_cast<std::size_t>(n));
      std::iota(ind.perm.begin(), ind.perm.end(), 0);
      std::shuffle(ind.perm.begin(), ind.perm.end(), rng.engine());
      random_breaks(ind.breaks);
    }
    std::vector<Fitness> fit(static_cast<std::size_t>(pop));
    Individual best = population[0];
    Fitness best_fit = evaluate(best);
    int stall = 0, generation = 0, best_generation = 0;
    bool stalled = false;
    std::vector<int> order(static_cast<std::size_t>(pop));
    std::iota(order.begin(), order.end(), 0);
    std::vector<Individual> next(static_cast<std::size_t>(pop));
    for (; generation < o_.generations; ++generation) {
      int gen_best = 0;
      for (int i = 0; i < pop; ++i) {
        fit[i] = evaluate(population[i]);
        if (fit[i] < fit[gen_best]) gen_best = i;
      }
      if (fit[gen_best] < best_fit) {
        best_fit = fit[gen_best];
        best = population[gen_best];
        best_generation = generation;
        stall = 0;
      } else if (++stall >= o_.stall_generations) {
        stalled = true;
        break;
      }
      std::shuffle(order.begin(), order.end(), rng.engine());
      for (int g = 0; g < pop; g += 8) {
        int champ = order[g];
        for (int k = 1; k < 8; ++k) {
          if (fit[order[g + k]] < fit[champ]) champ = order[g + k];
        }
        const Individual& c = population[champ];
        int i = n > 0 ? static_cast<int>(rng.integer(0, n - 1)) : 0;
        int j = n > 0 ? static_cast<int>(rng.integer(0, n - 1)) : 0;
        if (i > j) std::swap(i, j);
        for (int k = 0; k < 8; ++k) {
          Individual& child = next[g + k];
          child = c;
          const int move = k % 4;  // 0 keep, 1 flip, 2 swap, 3 slide; k >= 4 also new breaks
          if (n > 1 && move == 1) std::reverse(child.perm.begin() + i, child.perm.begin() + j + 1);
          if (n > 1 && move == 2) std::swap(child.perm[i], child.perm[j]);
          if (n > 1 && move == 3)
            std::rotate(child.perm.begin() + i, child.perm.begin() + i + 1,
                        child.perm.begin() + j + 1);
          if (k >= 4) random_breaks(child.breaks);
        }
      }
      population.swap(next);
    }

    result.routes.resize(static_cast<std::size_t>(robots));
    for (int r = 0; r < robots; ++r) {
      auto& route = result.routes[r];
      route.push_back(p.robot_starts[r]);
      const int lo = r == 0 ? 0 : best.breaks[r - 1];
      const int hi = r == robots - 1 ? n : best.breaks[r];
      for (int k = lo; k < hi; ++k) route.push_back(p.tasks[best.perm[k]]);
      if (!o_.polish.moves.empty() && route.size() >= 3) {
        // Shorter routes lower both objectives; the split between robots stays the GA's.
        RoutingProblem one;
        one.start = route.front();
        one.tasks.assign(route.begin() + 1, route.end());
        one.distances = p.distances;
        polish_route(one, route, o_.polish);
      }
    }
    measure_routes(p, result);
    const std::string msg =
        fmt::format("{} generations of {}, best found in generation {}{}", generation, pop,
                    best_generation, stalled ? " (stalled)" : " (generation cap)");
    result.summary = stalled
                         ? SolveSummary::success("genetic_mtsp", generation, msg)
                         : SolveSummary::failure("genetic_mtsp", SolveStatus::kApproximate, msg);
    result.summary.iterations = generation;
    return result;
  }

 private:
  GeneticMtspOptions o_;
};

}  // namespace

BackendInfo genetic_mtsp_backend_info() {
  const GeneticMtspOptions d;
  BackendInfo info{
      "genetic_mtsp",
      "genetic mTSP (permutation + breaks; groups of 8 with flip/swap/slide), open paths from "
      "each robot",
      {ParamSpec::integer("population", d.population, 8, 100000,
                          "population size (rounded up to a multiple of 8)"),
       ParamSpec::integer("generations", d.generations, 1, 1e8, "cap on generations"),
       ParamSpec::integer("stall_generations", d.stall_generations, 1, 1e8,
                          "stop after this many generations without improvement"),
       ParamSpec::text("objective", "min_sum", multi_objective_names().names(),
                       "what the planner asks of the joint routes: min_sum = total length, "
                       "min_max = the longest route"),
       ParamSpec::integer("seed", static_cast<std::int64_t>(d.seed), 0, std::nullopt,
                          "random seed")}};
  for (ParamSpec& spec : polish_param_specs()) info.params.push_back(std::move(spec));
  return info;
}

std::unique_ptr<Dispatcher> make_genetic_mtsp_dispatcher(const GeneticMtspOptions& options) {
  return std::make_unique<GeneticMtsp>(options);
}

std::unique_ptr<Dispatcher> make_genetic_mtsp_dispatcher(const ParamSet& params) {
  GeneticMtspOptions o;
  o.population = static_cast<int>(params.get_int("population"));
  o.generations = static_cast<int>(params.get_int("generations"));
  o.stall_generations = static_cast<int>(params.get_int("stall_generations"));
  o.seed = static_cast<std::uint64_t>(params.get_int("seed"));
  o.polish = polish_options_from(params);
  return make_genetic_mtsp_dispatcher(o);
}

}  // namespace omtscan
