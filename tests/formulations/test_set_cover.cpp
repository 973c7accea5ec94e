// Weighted set cover (formulations/coverage/set_cover.hpp): greedy against exhaustive search on
// random tiny instances (fixed, logged seeds), and the textbook case where greedy is not optimal.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "formulations/coverage/set_cover.hpp"

namespace omtscan {
namespace {

double union_weight(const SetCoverProblem& p, const std::vector<int>& chosen) {
  std::vector<char> in(p.weights.size(), 0);
  for (int s : chosen)
    for (std::uint32_t e : p.sets[static_cast<std::size_t>(s)]) in[e] = 1;
  double w = 0.0;
  for (std::size_t e = 0; e < in.size(); ++e)
    if (in[e]) w += p.weights[e];
  return w;
}

SetCoverProblem random_problem(std::uint64_t seed, int elements, int sets, double share) {
  Rng rng(seed);
  SetCoverProblem p;
  for (int e = 0; e < elements; ++e) p.weights.push_back(rng.uniform(0.5, 2.0));
  for (int s = 0; s < sets; ++s) {
    std::vector<std::uint32_t> set;
    for (int e = 0; e < elements; ++e)
      if (rng.uniform(0.0, 1.0) < 0.25) set.push_back(static_cast<std::uint32_t>(e));
    p.sets.push_back(set);
  }
  p.target = share * std::accumulate(p.weights.begin(), p.weights.end(), 0.0);
  return p;
}

TEST(SetCover, GreedyIsWithinTheHarmonicBoundOfTheFewestSets) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    const SetCoverProblem p = random_problem(seed, 18, 12, seed % 2 ? 0.8 : 1.0);
    const SetCoverResult g = greedy_set_cover(p);
    const SetCoverResult x = exact_set_cover(p);
    const double goal = std::min(p.target, g.coverable);
    EXPECT_TRUE(g.summary.usable());
    EXPECT_TRUE(x.summary.usable());
    EXPECT_GE(g.covered + 1e-9, goal);
    EXPECT_GE(x.covered + 1e-9, goal);
    EXPECT_NEAR(g.covered, union_weight(p, g.chosen), 1e-9);
    EXPECT_NEAR(x.covered, union_weight(p, x.chosen), 1e-9);
    EXPECT_LE(x.chosen.size(), g.chosen.size());
    std::size_t largest = 0;
    for (const auto& s : p.sets) largest = std::max(largest, s.size());
    double h = 0.0;
    for (std::size_t k = 1; k <= largest; ++k) h += 1.0 / static_cast<double>(k);
    EXPECT_LE(static_cast<double>(g.chosen.size()), h * static_cast<double>(x.chosen.size()));
    // No smaller choice reaches the goal: every subset of one set fewer falls short.
    if (!x.chosen.empty()) {
      const SetCoverProblem q = p;
      std::vector<int> idx(q.sets.size());
      std::iota(idx.begin(), idx.end(), 0);
      const std::size_t k = x.chosen.size() - 1;
      std::vector<char> mask(q.sets.size(), 0);
      std::fill(mask.begin(), mask.begin() + static_cast<long>(k), 1);
      do {
        std::vector<int> pick;
        for (std::size_t i = 0; i < mask.size(); ++i)
          if (mask[i]) pick.push_back(static_cast<int>(i));
        EXPECT_LT(union_weight(q, pick) + 1e-9, goal);
      } while (std::prev_permutation(mask.begin(), mask.end()));
    }
  }
}

TEST(SetCover, GreedyTakesTheBigSetThatTwoSmallerOnesBeat) {
  // Elements 0-5; {0,1,2,3} is largest, but {0,1,4} and {2,3,5} cover everything.
  SetCoverProblem p;
  p.weights.assign(6, 1.0);
  p.sets = {{0, 1, 2, 3}, {0, 1, 4}, {2, 3, 5}};
  p.target = 6.0;
  const SetCoverResult g = greedy_set_cover(p);
  const SetCoverResult x = exact_set_cover(p);
  EXPECT_EQ(g.chosen.size(), 3u);
  EXPECT_EQ(g.chosen.front(), 0);
  EXPECT_EQ(x.chosen, (std::vector<int>{1, 2}));
}

TEST(SetCover, AnUnreachableTargetStopsAtWhatIsCoverable) {
  SetCoverProblem p;
  p.weights = {1.0, 1.0, 5.0};  // element 2 is in no set
  p.sets = {{0}, {1}, {0, 1}};
  p.target = 7.0;
  const SetCoverResult g = greedy_set_cover(p);
  EXPECT_NEAR(g.coverable, 2.0, 1e-12);
  EXPECT_NEAR(g.covered, 2.0, 1e-12);
  EXPECT_EQ(g.chosen, (std::vector<int>{2}));
  EXPECT_TRUE(g.summary.usable());
  // min_gain stops it early: no set adds more than 3.
  p.target = 2.0;
  EXPECT_TRUE(greedy_set_cover(p, 3.0).chosen.empty());
  EXPECT_FALSE(greedy_set_cover(p, 3.0).summary.usable());
}

TEST(SetCover, BadInputNamesTheField) {
  SetCoverProblem p;
  p.weights = {1.0};
  p.sets = {{3}};
  EXPECT_NE(p.validate().find("sets[0]"), std::string::npos);
  EXPECT_THROW(greedy_set_cover(p), InvalidArgument);
  p.sets = {{0}};
  p.weights = {-1.0};
  EXPECT_NE(p.validate().find("weights[0]"), std::string::npos);
  p.weights = {1.0};
  p.sets.assign(25, {0});
  EXPECT_THROW(exact_set_cover(p), InvalidArgument);
}

}  // namespace
}  // namespace omtscan
