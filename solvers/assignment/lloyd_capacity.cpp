#include "solvers/assignment/lloyd_capacity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <tuple>

#include "core/error.hpp"
#include "solvers/assignment/hungarian.hpp"
#include "solvers/assignment/quotas.hpp"

namespace omtscan {

const EnumNames<LloydStrategy>& lloyd_strategy_names() {
  static const EnumNames<LloydStrategy> names(
      "lloyd strategy", {{LloydStrategy::kEnergy, "energy"}, {LloydStrategy::kTime, "time"}});
  return names;
}

LloydCapacityAssigner::LloydCapacityAssigner(LloydCapacityOptions options) : options_(options) {
  if (!(options_.delta >= 0.0) || !std::isfinite(options_.delta)) {
    throw InvalidArgument("lloyd_capacity: delta must be finite and >= 0");
  }
  if (options_.max_iterations < 1)
    throw InvalidArgument("lloyd_capacity: max_iterations must be >= 1");
}

namespace {

constexpr double kGainEps = 1e-12;

struct Cluster {
  int robot = -1;                         // seeding robot; -1 for a refinement seed
  const Grid2D<double>* reach = nullptr;  // where its centre may go (seed's connected space)
  std::optional<Cell> centre;
  int capacity = 0;
};

class LloydRun {
 public:
  LloydRun(const AssignmentGeodesics& geo, const LloydCapacityOptions& opt) : geo_(geo), opt_(opt) {
    const std::size_t R = geo.robots();
    for (std::size_t t = 0; t < geo.tasks(); ++t) {
      for (std::size_t r = 0; r < R; ++r) {
        if (geo.reachable(r, t)) {
          participants_.push_back(static_cast<int>(t));
          break;
        }
      }
    }
    std::vector<int> caps(R);
    if (opt.strategy == LloydStrategy::kTime) {
      caps = proportional_quotas(geo.capacities(), static_cast<int>(participants_.size()));
    } else {
      for (std::size_t r = 0; r < R; ++r) caps[r] = capacity_limit(geo.capacities()[r]);
    }
    seed_capacity_ = 1;
    for (std::size_t r = 0; r < R; ++r) {
      clusters_.push_back({static_cast<int>(r), &geo.robot_field(r), geo.robot_cell(r), caps[r]});
      seed_capacity_ = std::max(seed_capacity_, caps[r]);
    }
    owner_.assign(geo.tasks(), -1);
    keep_radius_ = opt.refine ? opt.delta : kUnreachable;
  }

  AssignmentResult run() {
    const bool refine = opt_.refine && opt_.strategy == LloydStrategy::kEnergy;
    bool converged = false;
    bool done = false;
    while (iterations_ < opt_.max_iterations) {
      converged = lloyd();
      if (!converged) break;
      if (!refine) {
        done = true;
        break;
      }
      const std::vector<int> seeds = refinement_seeds();
      if (seeds.empty()) {
        done = true;
        break;
      }
      if (clusters_.size() + seeds.size() > geo_.robots() + participants_.size())
        break;  // no room left
      for (int t : seeds) {
        clusters_.push_back({-1, &geo_.task_field(static_cast<std::size_t>(t)),
                             geo_.task_cell(static_cast<std::size_t>(t)), seed_capacity_});
      }
    }
    AssignmentResult result;
    result.assignment = matched_assignment();
    result.objective_history = std::move(history_);
    result.respects_capacities = opt_.strategy == LloydStrategy::kEnergy && within_capacity();
    const std::string msg = std::to_string(clusters_.size()) + " clusters (" +
                            std::to_string(clusters_.size() - geo_.robots()) + " from refinement)";
    if (done) {
      result.summary = SolveSummary::success("", iterations_, msg);
    } else {
      result.summary = SolveSummary::failure("", SolveStatus::kApproximate,
                                             "stopped at the iteration cap; " + msg);
      result.summary.iterations = iterations_;
    }
    return result;
  }

 private:
  bool has_leftovers() const { return clusters_.size() > geo_.robots(); }

  double dist(int t, std::size_t c) const {
    const auto& w = clusters_[c].centre;
    return w ? geo_.task_to_cell(static_cast<std::size_t>(t), *w) : kUnreachable;
  }

  // Lloyd iterations with the current seeds until stable; false when the cap stopped them.
  bool lloyd() {
    while (iterations_ < opt_.max_iterations) {
      ++iterations_;
      const std::vector<int> before = owner_;
      assign_step();
      const bool moved = update_centres();
      history_.push_back(evaluate_objective(geo_, robot_cluster_assignment()).total());
      if (!moved && owner_ == before) return true;
    }
    return false;
  }

  void fill_distances() {
    const std::size_t C = clusters_.size();
    d_.assign(geo_.tasks() * C, kUnreachable);
    for (int t : participants_) {
      for (std::size_t c = 0; c < C; ++c) d_[static_cast<std::size_t>(t) * C + c] = dist(t, c);
    }
  }
  double D(int t, std::size_t c) const {
    return d_[static_cast<std::size_t>(t) * clusters_.size() + c];
  }

  void assign_step() {
    fill_distances();
    const std::size_t C = clusters_.size();
    // (distance, task, cluster) in increasing order, sorted as two integers: a non-negative
    // double orders as its bits, and (task, cluster) as task << 32 | cluster.
    struct Pair {
      std::uint64_t d, tc;
      bool operator<(const Pair& o) const { return d < o.d || (d == o.d && tc < o.tc); }
    };
    thread_local std::vector<Pair> pairs;
    pairs.clear();
    pairs.reserve(participants_.size() * C);
    for (int t : participants_) {
      for (std::size_t c = 0; c < C; ++c) {
        const double d = D(t, c) + 0.0;  // -0 as +0
        if (!std::isfinite(d)) continue;
        std::uint64_t bits;
        std::memcpy(&bits, &d, sizeof bits);
        pairs.push_back({bits, (static_cast<std::uint64_t>(t) << 32) | c});
      }
    }
    // Only a prefix of the order is ever walked (a pass ends once every task is owned, or past
    // delta): it is sorted a chunk at a time, each chunk the next smallest (nth_element).
    std::size_t sorted = 0;  // pairs[0, sorted) are the smallest, in order
    const std::size_t chunk = 4 * participants_.size() + 64;
    auto sorted_through = [&](std::size_t i) {
      while (sorted <= i) {
        const std::size_t k = std::min(pairs.size() - sorted, std::max(sorted, chunk));
        const auto first = pairs.begin() + static_cast<std::ptrdiff_t>(sorted);
        const auto mid = first + static_cast<std::ptrdiff_t>(k);
        if (mid != pairs.end()) std::nth_element(first, mid, pairs.end());
        std::sort(first, mid);
        sorted += k;
      }
    };
    load_.assign(C, 0);
    std::fill(owner_.begin(), owner_.end(), -1);
    std::size_t owned = 0;
    auto take = [&](bool robots_first) {
      for (std::size_t i = 0; i < pairs.size() && owned < participants_.size(); ++i) {
        sorted_through(i);
        const Pair& p = pairs[i];
        double d;
        std::memcpy(&d, &p.d, sizeof d);
        const int t = static_cast<int>(p.tc >> 32), c = static_cast<int>(p.tc & 0xffffffffu);
        if (robots_first && d > keep_radius_) break;  // every later pair is farther
        if (robots_first && c >= static_cast<int>(geo_.robots())) continue;
        if (owner_[static_cast<std::size_t>(t)] != -1 ||
            load_[static_cast<std::size_t>(c)] >= clusters_[static_cast<std::size_t>(c)].capacity)
          continue;
        owner_[static_cast<std::size_t>(t)] = c;
        ++load_[static_cast<std::size_t>(c)];
        ++owned;
      }
    };
    // Robot clusters fill first with the tasks within delta: a leftover cluster only takes what
    // they cannot hold or what lies too far (in the objective, a robot under its capacity gains
    // 2 (C_r - n) - 1 from each task, more than the metres that task adds).
    if (has_leftovers()) take(true);
    take(false);
    for (int t : participants_) {
      if (owner_[static_cast<std::size_t>(t)] != -1) continue;
      int best = -1;
      for (std::size_t c = 0; c < C; ++c) {
        if (std::isfinite(D(t, c)) && (best < 0 || D(t, c) < D(t, static_cast<std::size_t>(best))))
          best = static_cast<int>(c);
      }
      owner_[static_cast<std::size_t>(t)] = best;  // over capacity: refinement will split it
      ++load_[static_cast<std::size_t>(best)];
    }
    relax();
  }

  // Balzer-style capacity relaxation with the centres fixed.
  void relax() {
    const std::size_t C = clusters_.size();
    for (int sweep = 0; sweep < 100; ++sweep) {
      bool changed = false;
      // Moves into clusters with room.
      for (int t : participants_) {
        const std::size_t i = static_cast<std::size_t>(owner_[static_cast<std::size_t>(t)]);
        std::size_t best = i;
        // A task within delta of its robot cluster stays there (see assign_step).
        const bool pinned = i < geo_.robots() && D(t, i) <= keep_radius_;
        for (std::size_t j = 0; j < C; ++j) {
          if (pinned && j >= geo_.robots()) continue;
          if (j != i && load_[j] < clusters_[j].capacity && D(t, j) < D(t, best) - kGainEps)
            best = j;
        }
        if (best != i) {
          owner_[static_cast<std::size_t>(t)] = static_cast<int>(best);
          --load_[i];
          ++load_[best];
          changed = true;
        }
      }
      // Pairwise swaps: pair the tasks of i that most want j with those of j that most want i.
      std::vector<std::vector<int>> members(C);
      for (int t : participants_)
        members[static_cast<std::size_t>(owner_[static_cast<std::size_t>(t)])].push_back(t);
      std::vector<std::pair<double, int>> a, b;
      for (std::size_t i = 0; i < C; ++i) {
        for (std::size_t j = i + 1; j < C; ++j) {
          if (members[i].empty() || members[j].empty()) continue;
          // The first pair (the two largest gains) decides whether any swap pays: most cluster
          // pairs are settled by these maxima alone, without the sorts.
          double best_a = -kUnreachable, best_b = -kUnreachable;
          bool any_a = false, any_b = false;
          for (int t : members[i]) {
            if (std::isfinite(D(t, j))) best_a = std::max(best_a, D(t, i) - D(t, j)), any_a = true;
          }
          if (!any_a) continue;
          for (int t : members[j]) {
            if (std::isfinite(D(t, i))) best_b = std::max(best_b, D(t, j) - D(t, i)), any_b = true;
          }
          if (!any_b || best_a + best_b <= kGainEps) continue;
          a.clear();
          b.clear();
          for (int t : members[i]) {
            if (std::isfinite(D(t, j))) a.emplace_back(D(t, i) - D(t, j), t);
          }
          for (int t : members[j]) {
            if (std::isfinite(D(t, i))) b.emplace_back(D(t, j) - D(t, i), t);
          }
          if (a.empty() || b.empty()) continue;
          std::sort(a.begin(), a.end(), std::greater<>());
          std::sort(b.begin(), b.end(), std::greater<>());
          bool swapped = false;
          for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
            if (a[k].first + b[k].first <= kGainEps) break;
            owner_[static_cast<std::size_t>(a[k].second)] = static_cast<int>(j);
            owner_[static_cast<std::size_t>(b[k].second)] = static_cast<int>(i);
            swapped = true;
          }
          if (swapped) {
            changed = true;
            members[i].clear();
            members[j].clear();
            for (int t : participants_) {
              const int o = owner_[static_cast<std::size_t>(t)];
              if (o == static_cast<int>(i)) members[i].push_back(t);
              if (o == static_cast<int>(j)) members[j].push_back(t);
            }
          }
        }
      }
      if (!changed) break;
    }
  }

  std::vector<std::vector<int>> members() const {
    std::vector<std::vector<int>> m(clusters_.size());
    for (int t : participants_) {
      const int o = owner_[static_cast<std::size_t>(t)];
      if (o >= 0) m[static_cast<std::size_t>(o)].push_back(t);
    }
    return m;
  }

  bool update_centres() {
    bool moved = false;
    const auto m = members();
    for (std::size_t c = 0; c < clusters_.size(); ++c) {
      if (m[c].empty()) continue;  // an empty cluster keeps its centre
      const std::optional<Cell> w = geo_.snapped_mean(m[c], *clusters_[c].reach);
      if (w && !(clusters_[c].centre && *clusters_[c].centre == *w)) {
        clusters_[c].centre = w;
        moved = true;
      }
    }
    return moved;
  }

  std::vector<int> refinement_seeds() const {
    std::vector<int> seeds;
    const auto m = members();
    for (std::size_t c = 0; c < clusters_.size(); ++c) {
      if (m[c].empty()) continue;
      int far = m[c].front();
      for (int t : m[c]) {
        if (dist(t, c) > dist(far, c)) far = t;
      }
      const bool over = static_cast<int>(m[c].size()) > clusters_[c].capacity;
      if (over || dist(far, c) > opt_.delta + 1e-9) seeds.push_back(far);
    }
    return seeds;
  }

  // Energy caps are ceil(C_r); only a leftover task (too little capacity, no refinement) breaks
  // one.
  bool within_capacity() const {
    const auto m = members();
    for (std::size_t c = 0; c < geo_.robots(); ++c) {
      if (static_cast<int>(m[c].size()) > clusters_[c].capacity) return false;
    }
    return true;
  }

  // Robot r gets the cluster it seeded (before matching).
  Assignment robot_cluster_assignment() const {
    std::vector<int> labels(geo_.tasks(), -1);
    for (int t : participants_) {
      const int o = owner_[static_cast<std::size_t>(t)];
      if (o >= 0 && o < static_cast<int>(geo_.robots())) labels[static_cast<std::size_t>(t)] = o;
    }
    return Assignment::from_labels(labels, geo_.robots());
  }

  // Robot-seeded clusters matched to robots on approach + balance, where that beats the identity.
  Assignment matched_assignment() const {
    const int R = static_cast<int>(geo_.robots());
    const auto m = members();
    const auto& C = geo_.capacities();
    auto pair_cost = [&](int r, int c) {
      const double dev = static_cast<double>(m[static_cast<std::size_t>(c)].size()) -
                         C[static_cast<std::size_t>(r)];
      if (m[static_cast<std::size_t>(c)].empty()) return dev * dev;
      const auto& w = clusters_[static_cast<std::size_t>(c)].centre;
      if (!w) return kUnreachable;
      const double approach = geo_.robot_to_cell(static_cast<std::size_t>(r), *w);
      // A cluster never moves to a robot it would overload (energy caps are hard).
      if (r != c && static_cast<int>(m[static_cast<std::size_t>(c)].size()) >
                        clusters_[static_cast<std::size_t>(r)].capacity) {
        return kUnreachable;
      }
      return approach + dev * dev;
    };
    std::vector<double> cost(static_cast<std::size_t>(R) * R);
    double identity = 0.0, big = 1.0;
    for (int r = 0; r < R; ++r) {
      for (int c = 0; c < R; ++c) {
        const double v = pair_cost(r, c);
        cost[static_cast<std::size_t>(r) * R + c] = v;
        if (std::isfinite(v)) big += v;
      }
    }
    for (int r = 0; r < R; ++r) identity += cost[static_cast<std::size_t>(r) * R + r];
    std::vector<int> match(static_cast<std::size_t>(R));
    for (int r = 0; r < R; ++r) match[static_cast<std::size_t>(r)] = r;
    if (R > 1 && std::isfinite(identity)) {
      big *= 10.0;
      for (double& v : cost)
        if (!std::isfinite(v)) v = big;
      const std::vector<int> h = hungarian(cost, R, R);
      double matched = 0.0;
      for (int r = 0; r < R; ++r)
        matched += cost[static_cast<std::size_t>(r) * R + h[static_cast<std::size_t>(r)]];
      if (matched < identity - 1e-9) match = h;
    }
    std::vector<int> labels(geo_.tasks(), -1);
    for (int r = 0; r < R; ++r) {
      for (int t : m[static_cast<std::size_t>(match[static_cast<std::size_t>(r)])])
        labels[static_cast<std::size_t>(t)] = r;
    }
    return Assignment::from_labels(labels, geo_.robots());
  }

  const AssignmentGeodesics& geo_;
  const LloydCapacityOptions& opt_;
  std::vector<int> participants_;
  std::vector<Cluster> clusters_;
  std::vector<int> owner_;
  std::vector<int> load_;
  std::vector<double> d_;
  std::vector<double> history_;
  int seed_capacity_ = 1;
  double keep_radius_ = kUnreachable;  // robot clusters keep their tasks within this radius
  int iterations_ = 0;
};

}  // namespace

AssignmentResult LloydCapacityAssigner::solve(const AssignmentGeodesics& geo) const {
  return LloydRun(geo, options_).run();
}

}  // namespace omtscan
