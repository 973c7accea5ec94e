#include "solvers/routing/route_polish.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "solvers/routing/local_route.hpp"

namespace omtscan {

const EnumNames<PolishMove>& polish_move_names() {
  static const EnumNames<PolishMove> names(
      "polish move", {{PolishMove::kTwoOpt, "two_opt"}, {PolishMove::kOrOpt, "or_opt"}});
  return names;
}

std::vector<ParamSpec> polish_param_specs() {
  return {ParamSpec::text_list(
              "polish", {}, polish_move_names().names(),
              "local search after construction, in this order, repeated until no gain"),
          ParamSpec::integer("polish_neighbors", PolishOptions{}.neighbors, 1, 1000,
                             "candidate neighbours per node for the polish moves")};
}

PolishOptions polish_options_from(const ParamSet& params) {
  PolishOptions o;
  if (params.has("polish")) {
    for (const auto& name : params.get_list("polish"))
      o.moves.push_back(polish_move_names().parse(name));
  }
  if (params.has("polish_neighbors"))
    o.neighbors = static_cast<int>(params.get_int("polish_neighbors"));
  return o;
}

namespace routing_detail {

namespace {

// The route as a cycle over N = m (+1) nodes. Open paths become cycles by a fixed closing edge that
// no move may remove: for a fixed end the edge end-start, for a free end a dummy node D (distance 0
// to everyone) wired to the start. Moves adding an edge to D change the free end.
class Cycle {
 public:
  Cycle(const LocalRoute& r, const std::vector<int>& order, int neighbors) : r_(r), m_(r.size()) {
    tour_ = order;
    if (r.end_rule == EndRule::kFree) {
      dummy_ = m_;
      tour_.push_back(dummy_);
      fixed_a_ = dummy_;
      fixed_b_ = 0;
    } else if (r.end_rule == EndRule::kFixed) {
      fixed_a_ = r.end;
      fixed_b_ = 0;
    }
    n_ = static_cast<int>(tour_.size());
    pos_.assign(static_cast<std::size_t>(n_), 0);
    for (int i = 0; i < n_; ++i) pos_[tour_[i]] = i;
    build_neighbors(neighbors);
  }

  int size() const { return n_; }
  double cost(int a, int b) const { return (a == dummy_ || b == dummy_) ? 0.0 : r_(a, b); }
  int next(int v) const { return tour_[pos_[v] + 1 == n_ ? 0 : pos_[v] + 1]; }
  int prev(int v) const { return tour_[pos_[v] == 0 ? n_ - 1 : pos_[v] - 1]; }
  bool fixed(int a, int b) const {
    return (a == fixed_a_ && b == fixed_b_) || (a == fixed_b_ && b == fixed_a_);
  }
  const std::vector<int>& neighbors(int v) const { return neighbors_[v]; }

  // Replaces cycle edges {a,b}, {c,d} by {a,c}, {b,d}; b is a's successor or predecessor and d is
  // c's on the same side. Reverses whichever side of the cycle is shorter.
  void two_opt_move(int a, int b, int c, int d) {
    if (next(a) == b) {
      reverse(pos_[b], pos_[c]);
    } else {
      reverse(pos_[a], pos_[d]);
    }
  }

  // The route in local ids, start first, read away from the fixed closing edge.
  std::vector<int> order() const {
    std::vector<int> out;
    out.reserve(static_cast<std::size_t>(m_));
    const bool backwards = fixed_a_ >= 0 && next(0) == fixed_a_;
    int v = 0;
    for (int k = 0; k < n_; ++k) {
      if (v != dummy_) out.push_back(v);
      v = backwards ? prev(v) : next(v);
    }
    return out;
  }

 private:
  // Reverses tour positions i..j (cyclic, inclusive, going forward), or equivalently its
  // complement.
  void reverse(int i, int j) {
    int len = (j - i + n_) % n_ + 1;
    if (2 * len > n_) {
      const int ni = (j + 1) % n_, nj = (i - 1 + n_) % n_;
      i = ni;
      j = nj;
      len = n_ - len;
    }
    for (int k = 0; k < len / 2; ++k) {
      const int pi = (i + k) % n_, pj = (j - k + n_) % n_;
      std::swap(tour_[pi], tour_[pj]);
      pos_[tour_[pi]] = pi;
      pos_[tour_[pj]] = pj;
    }
  }

  void build_neighbors(int k) {
    neighbors_.assign(static_cast<std::size_t>(n_), {});
    const int kk = std::min(k, m_ - 1);
    std::vector<int> cand;
    for (int v = 0; v < m_; ++v) {
      cand.clear();
      for (int w = 0; w < m_; ++w) {
        if (w != v) cand.push_back(w);
      }
      auto closer = [&](int a, int b) {
        return r_(v, a) < r_(v, b) || (r_(v, a) == r_(v, b) && a < b);
      };
      if (kk < static_cast<int>(cand.size()))
        std::nth_element(cand.begin(), cand.begin() + kk, cand.end(), closer);
      cand.resize(static_cast<std::size_t>(std::max(kk, 0)));
      std::sort(cand.begin(), cand.end(), closer);
      auto& list = neighbors_[v];
      if (dummy_ >= 0) list.push_back(dummy_);  // distance 0: always the nearest
      list.insert(list.end(), cand.begin(), cand.end());
    }
  }

  const LocalRoute& r_;
  int m_;
  int n_ = 0;
  int dummy_ = -1;
  int fixed_a_ = -1, fixed_b_ = -1;
  std::vector<int> tour_, pos_;
  std::vector<std::vector<int>> neighbors_;
};

// A FIFO of nodes to look at, each at most once.
class WorkQueue {
 public:
  explicit WorkQueue(const std::vector<int>& initial, int n)
      : queued_(static_cast<std::size_t>(n), 0) {
    for (int v : initial) push(v);
  }
  void push(int v) {
    if (!queued_[v]) {
      queued_[v] = 1;
      q_.push_back(v);
    }
  }
  bool pop(int& v) {
    if (q_.empty()) return false;
    v = q_.front();
    q_.pop_front();
    queued_[v] = 0;
    return true;
  }

 private:
  std::vector<char> queued_;
  std::deque<int> q_;
};

std::vector<int> all_nodes(const Cycle& c) {
  std::vector<int> v;
  int x = 0;
  for (int k = 0; k < c.size(); ++k, x = c.next(x)) v.push_back(x);
  return v;
}

// 2-opt to a local optimum. Returns the number of moves applied.
int run_two_opt(Cycle& c, double eps, long long cap) {
  if (c.size() < 4) return 0;
  WorkQueue queue(all_nodes(c), c.size());
  int moves = 0;
  int a;
  while (moves < cap && queue.pop(a)) {
    bool improved = false;
    for (int dir = 0; dir < 2 && !improved; ++dir) {
      const int b = dir == 0 ? c.next(a) : c.prev(a);
      if (c.fixed(a, b)) continue;
      const double dab = c.cost(a, b);
      for (int x : c.neighbors(a)) {
        const double dax = c.cost(a, x);
        if (dab - dax <= eps) break;
        const int y = dir == 0 ? c.next(x) : c.prev(x);
        if (x == b || y == a || c.fixed(x, y)) continue;
        const double delta = dax + c.cost(b, y) - dab - c.cost(x, y);
        if (delta < -eps) {
          c.two_opt_move(a, b, x, y);
          for (int v : {a, b, x, y}) queue.push(v);
          ++moves;
          improved = true;
          break;
        }
      }
    }
  }
  return moves;
}

// Or-opt to a local optimum: a run of 1..3 consecutive nodes moves between two other neighbours,
// as a sequence of three 2-opt moves. Returns the number of moves applied.
int run_or_opt(Cycle& c, double eps, long long cap) {
  WorkQueue queue(all_nodes(c), c.size());
  int moves = 0;
  int b;
  while (moves < cap && queue.pop(b)) {
    bool improved = false;
    for (int len = 1; len <= 3 && !improved; ++len) {
      if (c.size() < len + 3) break;
      int seg[3];
      seg[0] = b;
      for (int k = 1; k < len; ++k) seg[k] = c.next(seg[k - 1]);
      const int e = seg[len - 1];  // segment end
      const int a = c.prev(b), d = c.next(e);
      if (c.fixed(a, b) || c.fixed(e, d)) continue;
      const double removed = c.cost(a, b) + c.cost(e, d) - c.cost(a, d);
      if (removed <= eps) continue;
      auto in_seg = [&](int v) { return std::find(seg, seg + len, v) != seg + len; };
      double best_gain = eps;
      int best_p = -1, best_q = -1;
      bool best_reversed = false;
      for (int end_node : {b, e}) {
        for (int x : c.neighbors(end_node)) {
          if (in_seg(x)) continue;
          for (int side = 0; side < 2; ++side) {
            const int p = side == 0 ? c.prev(x) : x;
            const int q = side == 0 ? x : c.next(x);
            if (in_seg(p) || in_seg(q) || q == a || c.fixed(p, q)) continue;
            const double pq = c.cost(p, q);
            const double same = c.cost(p, b) + c.cost(e, q) - pq;     // p b..e q
            const double flipped = c.cost(p, e) + c.cost(b, q) - pq;  // p e..b q
            if (removed - same > best_gain) {
              best_gain = removed - same;
              best_p = p, best_q = q, best_reversed = false;
            }
            if (len > 1 && removed - flipped > best_gain) {
              best_gain = removed - flipped;
              best_p = p, best_q = q, best_reversed = true;
            }
          }
        }
      }
      if (best_p < 0) continue;
      // a b..e d ... p q  ->  a p ... d e..b q  ->  a d ... p e..b q  (-> a d ... p b..e q)
      const int p = best_p, q = best_q;
      c.two_opt_move(a, b, p, q);
      c.two_opt_move(a, p, d, e);
      if (!best_reversed && len > 1) c.two_opt_move(p, e, b, q);
      for (int v : {a, b, e, d, p, q}) queue.push(v);
      ++moves;
      improved = true;
    }
  }
  return moves;
}

}  // namespace

PolishStats polish_local(const LocalRoute& route, std::vector<int>& order,
                         const PolishOptions& options) {
  PolishStats stats;
  stats.before = stats.after = route.length(order);
  if (options.moves.empty() || route.size() < 3) return stats;
  Cycle cycle(route, order, options.neighbors);
  // Improvements below eps are rounding noise; ignoring them guarantees termination.
  const double eps = 1e-12 * std::max(1.0, stats.before);
  const long long cap = 50LL * cycle.size() + 1000;  // per operator and round, far above typical
  for (int round = 0; round < options.max_rounds; ++round) {
    int moves = 0;
    for (PolishMove m : options.moves) {
      moves +=
          m == PolishMove::kTwoOpt ? run_two_opt(cycle, eps, cap) : run_or_opt(cycle, eps, cap);
    }
    stats.rounds = round + 1;
    stats.improvements += moves;
    if (moves == 0 || options.moves.size() == 1) break;
  }
  std::vector<int> polished = cycle.order();
  const double after = route.length(polished);
  // Each move shortens the cycle; guard against rounding in the sum all the same.
  if (after <= stats.before) {
    order = std::move(polished);
    stats.after = after;
  }
  return stats;
}

}  // namespace routing_detail

PolishStats polish_route(const RoutingProblem& problem, std::vector<int>& order,
                         const PolishOptions& options) {
  if (const std::string err = problem.validate(); !err.empty())
    throw InvalidArgument("polish_route: " + err);
  if (const std::string err = problem.check_route(order); !err.empty())
    throw InvalidArgument("polish_route: " + err);
  const routing_detail::LocalRoute local(problem);
  // Map the given order to local ids (tasks are distinct, so a lookup table suffices).
  std::vector<int> local_order;
  local_order.reserve(order.size());
  std::vector<int> node_to_local(problem.distances.size(), -1);
  for (int i = 0; i < local.size(); ++i)
    node_to_local[static_cast<std::size_t>(local.nodes[i])] = i;
  for (int v : order) local_order.push_back(node_to_local[static_cast<std::size_t>(v)]);
  PolishStats stats = routing_detail::polish_local(local, local_order, options);
  order = local.to_nodes(local_order);
  return stats;
}

}  // namespace omtscan
