#include "formulations/coverage/set_cover.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <queue>

#include "core/error.hpp"

namespace omtscan {

std::string SetCoverProblem::validate() const {
  for (std::size_t i = 0; i < weights.size(); ++i)
    if (!(std::isfinite(weights[i]) && weights[i] >= 0.0))
      return fmt::format("weights[{}] must be finite and >= 0", i);
  for (std::size_t s = 0; s < sets.size(); ++s)
    for (std::uint32_t e : sets[s])
      if (e >= weights.size())
        return fmt::format("sets[{}] holds element {}, not below {}", s, e, weights.size());
  if (!(std::isfinite(target) && target >= 0.0)) return "target must be finite and >= 0";
  return {};
}

namespace {

void require_valid(const SetCoverProblem& p) {
  if (const std::string err = p.validate(); !err.empty())
    throw InvalidArgument("set cover: " + err);
}

// The weight of the union of all sets (and of the elements marked in `already`, if any).
double coverable_weight(const SetCoverProblem& p, const std::vector<char>& already = {}) {
  std::vector<char> any = already.empty() ? std::vector<char>(p.weights.size(), 0) : already;
  for (const auto& s : p.sets)
    for (std::uint32_t e : s) any[e] = 1;
  double w = 0.0;
  for (std::size_t i = 0; i < any.size(); ++i)
    if (any[i]) w += p.weights[i];
  return w;
}

// Below the goal by less than this share of the total weight counts as reached (sums of many
// small weights are not exact).
constexpr double kSlack = 1e-9;

SolveSummary summarise(const char* name, double covered, double goal, double total,
                       std::size_t sets) {
  const std::string msg =
      fmt::format("{} sets cover {:.6g} of {:.6g} (goal {:.6g})", sets, covered, total, goal);
  return covered + kSlack * std::max(1.0, total) >= goal
             ? SolveSummary::success(name, static_cast<int>(sets), msg)
             : SolveSummary::failure(name, SolveStatus::kNoSolution, msg);
}

}  // namespace

SetCoverResult greedy_set_cover(const SetCoverProblem& problem, double min_gain,
                                const SetCoverStop& stop, const std::vector<char>& already) {
  require_valid(problem);
  if (!already.empty() && already.size() != problem.weights.size())
    throw InvalidArgument("set cover: one covered flag per element expected");
  SetCoverResult r;
  r.coverable = coverable_weight(problem, already);
  double total = 0.0;
  for (double w : problem.weights) total += w;
  std::vector<char> covered(problem.weights.size(), 0);
  for (std::size_t e = 0; e < already.size(); ++e) {
    if (!already[e]) continue;
    covered[e] = 1;
    r.covered += problem.weights[e];
  }
  const double goal = std::min(problem.target, r.coverable);
  const auto gain = [&](std::size_t s) {
    double g = 0.0;
    for (std::uint32_t e : problem.sets[s])
      if (!covered[e]) g += problem.weights[e];
    return g;
  };
  // Lazy greedy: a set's gain only falls as others are chosen, so a stale key is an upper bound;
  // the top is re-evaluated until its key is current.
  using Entry = std::pair<double, int>;  // (gain, -index): larger gain first, then lower index
  std::priority_queue<Entry> queue;
  for (std::size_t s = 0; s < problem.sets.size(); ++s) queue.push({gain(s), -static_cast<int>(s)});
  while (r.covered + kSlack * std::max(1.0, total) < goal && !queue.empty()) {
    auto [key, neg] = queue.top();
    queue.pop();
    const auto s = static_cast<std::size_t>(-neg);
    const double g = gain(s);
    if (g < key) {
      if (g > 0.0) queue.push({g, neg});
      continue;
    }
    if (!(g > min_gain)) break;
    r.chosen.push_back(static_cast<int>(s));
    for (std::uint32_t e : problem.sets[s]) covered[e] = 1;
    r.covered += g;
    if (stop && stop(static_cast<int>(s))) break;
  }
  r.summary = summarise("greedy set cover", r.covered, goal, total, r.chosen.size());
  return r;
}

SetCoverResult exact_set_cover(const SetCoverProblem& problem) {
  require_valid(problem);
  const std::size_t n = problem.sets.size();
  if (n > 24) throw InvalidArgument(fmt::format("exact set cover: {} sets (at most 24)", n));
  SetCoverResult best;
  best.coverable = coverable_weight(problem);
  const double goal = std::min(problem.target, best.coverable);
  double total = 0.0;
  for (double w : problem.weights) total += w;
  const double slack = kSlack * std::max(1.0, total);
  bool found = false;
  std::vector<char> covered(problem.weights.size());
  // By increasing size; within a size, masks in increasing order of their index lists.
  for (std::size_t k = 0; k <= n && !found; ++k) {
    std::vector<int> pick(k);
    for (std::size_t i = 0; i < k; ++i) pick[i] = static_cast<int>(i);
    while (true) {
      std::fill(covered.begin(), covered.end(), 0);
      for (int s : pick)
        for (std::uint32_t e : problem.sets[static_cast<std::size_t>(s)]) covered[e] = 1;
      double w = 0.0;
      for (std::size_t e = 0; e < covered.size(); ++e)
        if (covered[e]) w += problem.weights[e];
      if (w + slack >= goal && (!found || w > best.covered + slack)) {
        best.chosen = pick;
        best.covered = w;
        found = true;
      }
      // Next combination of k out of n.
      int i = static_cast<int>(k) - 1;
      while (i >= 0 && pick[static_cast<std::size_t>(i)] == static_cast<int>(n - k) + i) --i;
      if (i < 0) break;
      ++pick[static_cast<std::size_t>(i)];
      for (std::size_t j = static_cast<std::size_t>(i) + 1; j < k; ++j) pick[j] = pick[j - 1] + 1;
    }
  }
  best.summary = summarise("exact set cover", best.covered, goal, total, best.chosen.size());
  return best;
}

}  // namespace omtscan
