#include "solvers/routing/christofides.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include "solvers/routing/min_weight_matching.hpp"
#include "solvers/routing/sequencer_base.hpp"

namespace omtscan {

const EnumNames<ChristofidesVariant>& christofides_variant_names() {
  static const EnumNames<ChristofidesVariant> names(
      "christofides variant",
      {{ChristofidesVariant::kPaper, "paper"}, {ChristofidesVariant::kHoogeveen, "hoogeveen"}});
  return names;
}

namespace {

using routing_detail::LocalRoute;
using Edge = std::pair<int, int>;

// Prim's algorithm on the dense local matrix, O(m^2). With forced_end >= 0 the tree must contain
// the edge 0-forced_end (it is taken first), which is how the paper's rule keeps end and start
// adjacent.
std::vector<Edge> minimum_spanning_tree(const LocalRoute& r, int forced_end) {
  const int m = r.size();
  std::vector<double> key(static_cast<std::size_t>(m), std::numeric_limits<double>::infinity());
  std::vector<int> parent(static_cast<std::size_t>(m), -1);
  std::vector<char> in_tree(static_cast<std::size_t>(m), 0);
  std::vector<Edge> edges;
  edges.reserve(static_cast<std::size_t>(m));
  in_tree[0] = 1;
  for (int v = 1; v < m; ++v) {
    key[v] = r(0, v);
    parent[v] = 0;
  }
  if (forced_end > 0) key[forced_end] = -1.0;
  for (int step = 1; step < m; ++step) {
    int u = -1;
    for (int v = 1; v < m; ++v) {
      if (!in_tree[v] && (u < 0 || key[v] < key[u])) u = v;
    }
    in_tree[u] = 1;
    edges.emplace_back(parent[u], u);
    for (int v = 1; v < m; ++v) {
      if (!in_tree[v] && r(u, v) < key[v]) {
        key[v] = r(u, v);
        parent[v] = u;
      }
    }
  }
  return edges;
}

std::vector<int> degrees(int m, const std::vector<Edge>& edges) {
  std::vector<int> deg(static_cast<std::size_t>(m), 0);
  for (auto [a, b] : edges) ++deg[a], ++deg[b];
  return deg;
}

// Minimum-weight perfect matching among `vertices` (local ids). With with_dummy, one extra vertex
// at distance 0 from all of them except `no_dummy` joins the matching; the vertex it takes is
// returned through dummy_mate and its edge is left out. Throws nothing: an impossible matching
// (never for a complete graph) yields an empty list.
std::vector<Edge> min_matching(const LocalRoute& r, const std::vector<int>& vertices,
                               bool with_dummy, int no_dummy, int* dummy_mate) {
  const int k0 = static_cast<int>(vertices.size());
  const int k = k0 + (with_dummy ? 1 : 0);
  std::vector<double> w(static_cast<std::size_t>(k) * static_cast<std::size_t>(k), 0.0);
  for (int i = 0; i < k0; ++i) {
    for (int j = 0; j < k0; ++j)
      w[static_cast<std::size_t>(i) * k + j] = r(vertices[i], vertices[j]);
  }
  if (with_dummy) {
    for (int i = 0; i < k0; ++i) {
      const double d = vertices[i] == no_dummy ? std::numeric_limits<double>::infinity() : 0.0;
      w[static_cast<std::size_t>(i) * k + k0] = w[static_cast<std::size_t>(k0) * k + i] = d;
    }
  }
  const std::vector<int> mate = routing_detail::min_weight_perfect_matching(k, w);
  std::vector<Edge> out;
  if (static_cast<int>(mate.size()) != k) return out;
  for (int i = 0; i < k; ++i) {
    const int j = mate[i];
    if (j < i) continue;
    if (j == k0) {
      if (dummy_mate) *dummy_mate = vertices[i];
      continue;
    }
    out.emplace_back(vertices[i], vertices[j]);
  }
  return out;
}

// Hierholzer's algorithm on a connected multigraph. Starting at a vertex of odd degree (if any) it
// returns an Euler path to the other odd vertex, else an Euler circuit (first == last).
std::vector<int> euler_walk(int m, const std::vector<Edge>& edges, int start) {
  std::vector<std::vector<std::pair<int, int>>> adj(static_cast<std::size_t>(m));
  for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
    adj[edges[e].first].emplace_back(edges[e].second, e);
    adj[edges[e].second].emplace_back(edges[e].first, e);
  }
  std::vector<char> used(edges.size(), 0);
  std::vector<std::size_t> next(static_cast<std::size_t>(m), 0);
  std::vector<int> stack{start}, walk;
  walk.reserve(edges.size() + 1);
  while (!stack.empty()) {
    const int v = stack.back();
    auto& it = next[v];
    while (it < adj[v].size() && used[adj[v][it].second]) ++it;
    if (it == adj[v].size()) {
      walk.push_back(v);
      stack.pop_back();
    } else {
      used[adj[v][it].second] = 1;
      stack.push_back(adj[v][it].first);
    }
  }
  std::reverse(walk.begin(), walk.end());
  return walk;
}

// Shortcutting: first occurrences of `walk` in order, except `last`, which is appended at the end.
std::vector<int> shortcut(int m, const std::vector<int>& walk, int last) {
  std::vector<char> seen(static_cast<std::size_t>(m), 0);
  std::vector<int> order;
  order.reserve(static_cast<std::size_t>(m));
  for (int v : walk) {
    if (v == last || seen[v]) continue;
    seen[v] = 1;
    order.push_back(v);
  }
  if (last >= 0) order.push_back(last);
  return order;
}

std::vector<int> odd_vertices(const std::vector<int>& deg) {
  std::vector<int> odd;
  for (int v = 0; v < static_cast<int>(deg.size()); ++v) {
    if (deg[v] % 2 == 1) odd.push_back(v);
  }
  return odd;
}

// Classic Christofides tour from 0, as an order starting at 0.
std::vector<int> closed_tour(const LocalRoute& r) {
  std::vector<Edge> edges = minimum_spanning_tree(r, -1);
  const std::vector<Edge> match =
      min_matching(r, odd_vertices(degrees(r.size(), edges)), false, -1, nullptr);
  edges.insert(edges.end(), match.begin(), match.end());
  std::vector<int> walk = euler_walk(r.size(), edges, 0);
  return shortcut(r.size(), walk, -1);
}

// The paper's rule: tour whose tree contains end-start, read end -> start -> ..., end-start
// dropped.
std::vector<int> paper_path(const LocalRoute& r, int end) {
  const int m = r.size();
  std::vector<Edge> edges = minimum_spanning_tree(r, end);
  const std::vector<Edge> match =
      min_matching(r, odd_vertices(degrees(m, edges)), false, -1, nullptr);
  edges.insert(edges.end(), match.begin(), match.end());
  std::vector<int> circuit = euler_walk(m, edges, end);
  circuit.pop_back();  // cyclic now
  const int len = static_cast<int>(circuit.size());
  // The circuit uses every edge, so end and start are consecutive somewhere; read it from there so
  // that it begins end, start.
  std::vector<int> walk;
  walk.reserve(static_cast<std::size_t>(len));
  for (int i = 0; i < len && walk.empty(); ++i) {
    const int a = circuit[i], b = circuit[(i + 1) % len];
    if (a == end && b == 0) {
      for (int k = 0; k < len; ++k) walk.push_back(circuit[(i + k) % len]);
    } else if (a == 0 && b == end) {
      for (int k = 0; k < len; ++k) walk.push_back(circuit[((i + 1 - k) % len + len) % len]);
    }
  }
  return shortcut(m, walk, end);  // walk[0] = end is deferred to the end, so 0 comes first
}

// Hoogeveen's path variant; end < 0 means a free end chosen by the matching.
std::vector<int> hoogeveen_path(const LocalRoute& r, int end) {
  const int m = r.size();
  std::vector<Edge> edges = minimum_spanning_tree(r, -1);
  std::vector<int> deg = degrees(m, edges);
  deg[0] += 1;                 // odd(T) xor {s}
  if (end > 0) deg[end] += 1;  // ... xor {t}
  int dummy_mate = -1;
  const std::vector<Edge> match = min_matching(r, odd_vertices(deg), end < 0, 0, &dummy_mate);
  if (end < 0) end = dummy_mate;
  edges.insert(edges.end(), match.begin(), match.end());
  // Now 0 and end are the only odd vertices (or none if end == 0, impossible here), so the walk
  // from 0 is an Euler path ending at end.
  return shortcut(m, euler_walk(m, edges, 0), end);
}

int farthest_task(const LocalRoute& r) {
  int best = 1;
  for (int v = 2; v < r.size(); ++v) {
    if (r(0, v) > r(0, best)) best = v;
  }
  return best;
}

class ChristofidesSequencer final : public routing_detail::SequencerBase {
 public:
  ChristofidesSequencer(ChristofidesVariant variant, PolishOptions polish)
      : SequencerBase("christofides", std::move(polish)), variant_(variant) {}

 protected:
  std::vector<int> construct(const LocalRoute& r, std::string& note) const override {
    if (r.end_rule == EndRule::kClosed) {
      note = "closed tour";
      return closed_tour(r);
    }
    if (variant_ == ChristofidesVariant::kHoogeveen) {
      note =
          r.end_rule == EndRule::kFixed ? "hoogeveen path, fixed end" : "hoogeveen path, free end";
      return hoogeveen_path(r, r.end_rule == EndRule::kFixed ? r.end : -1);
    }
    note = r.end_rule == EndRule::kFixed ? "paper rule, fixed end"
                                         : "paper rule, farthest task as end";
    return paper_path(r, r.end_rule == EndRule::kFixed ? r.end : farthest_task(r));
  }

 private:
  ChristofidesVariant variant_;
};

}  // namespace

// The variant when none is given (the declared default too).
constexpr ChristofidesVariant kDefaultVariant = ChristofidesVariant::kPaper;

BackendInfo christofides_backend_info() {
  BackendInfo info{"christofides",
                   "MST + blossom matching + Euler walk + shortcut (paper rule or Hoogeveen path)",
                   {}};
  info.params.push_back(
      ParamSpec::text("variant", christofides_variant_names().name(kDefaultVariant),
                      christofides_variant_names().names(),
                      "open paths: paper = farthest task as end, tour, drop end-start; "
                      "hoogeveen = match odd(T) xor {s, t}, Euler path s -> t"));
  for (auto& p : polish_param_specs()) info.params.push_back(std::move(p));
  return info;
}

std::unique_ptr<Sequencer> make_christofides_sequencer(const ParamSet& params) {
  const auto variant = params.has("variant")
                           ? christofides_variant_names().parse(params.get_string("variant"))
                           : kDefaultVariant;
  return std::make_unique<ChristofidesSequencer>(variant, polish_options_from(params));
}

}  // namespace omtscan
