// Against ground truth: brute force on small instances (Christofides closed <= 1.5 OPT, Hoogeveen
// paths <= 5/3 OPT with a fixed end and <= 1.5 OPT with a free one), the blossom matching and the
// Hungarian assignment against enumeration, polish never worsening and reaching 2-opt optimality,
// and the dispatchers against an exhaustive mTSP on tiny instances.
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <numeric>

#include "solvers/registries.hpp"
#include "solvers/routing/hungarian.hpp"
#include "solvers/routing/min_weight_matching.hpp"
#include "solvers/routing/route_polish.hpp"
#include "tests/support/routing_checks.hpp"

namespace omtscan {
namespace {

constexpr double kTol = 1e-9;

std::unique_ptr<Sequencer> christofides(const std::string& variant,
                                        std::vector<std::string> polish = {}) {
  ParamSet p{{"variant", variant}};
  if (!polish.empty()) p.set("polish", polish);
  return sequencer_registry().create("christofides", p);
}

// Random metric instances with up to 9 nodes: uniform in a square, clustered, and on a line.
std::vector<DistanceMatrix> small_instances(int count, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<DistanceMatrix> out;
  for (int i = 0; i < count; ++i) {
    const int nodes = 4 + static_cast<int>(rng.integer(0, 5));  // 4..9
    std::vector<Point2> pts;
    for (int k = 0; k < nodes; ++k) {
      switch (i % 3) {
        case 0:
          pts.push_back({rng.uniform(0, 10), rng.uniform(0, 10)});
          break;
        case 1:
          pts.push_back({(k % 2) * 8.0 + rng.uniform(0, 1), rng.uniform(0, 1)});
          break;
        default:
          pts.push_back({rng.uniform(0, 10), 0.0});
          break;
      }
    }
    out.push_back(DistanceMatrix::euclidean(pts));
  }
  return out;
}

TEST(ChristofidesBruteForce, ClosedToursWithinThreeHalves) {
  const auto seq = christofides("paper");
  double worst = 0.0;
  for (const DistanceMatrix& d : small_instances(60, 101)) {
    const RoutingProblem p = test::make_problem(d, EndRule::kClosed);
    const RoutingResult r = seq->sequence(p);
    test::ExpectValidRoute(p, r);
    const double opt = test::brute_force_optimum(p);
    EXPECT_GE(r.length, opt - kTol);
    EXPECT_LE(r.length, 1.5 * opt + kTol) << "n = " << d.size();
    worst = std::max(worst, r.length / std::max(opt, 1e-12));
  }
  RecordProperty("worst_ratio_closed", std::to_string(worst));
}

TEST(ChristofidesBruteForce, HoogeveenFixedEndWithinFiveThirds) {
  const auto seq = christofides("hoogeveen");
  for (const DistanceMatrix& d : small_instances(60, 202)) {
    for (int end = 1; end < static_cast<int>(d.size()); end += 2) {
      const RoutingProblem p = test::make_problem(d, EndRule::kFixed, end);
      const RoutingResult r = seq->sequence(p);
      test::ExpectValidRoute(p, r);
      const double opt = test::brute_force_optimum(p);
      EXPECT_GE(r.length, opt - kTol);
      EXPECT_LE(r.length, 5.0 / 3.0 * opt + kTol) << "n = " << d.size() << ", end " << end;
    }
  }
}

TEST(ChristofidesBruteForce, HoogeveenFreeEndWithinThreeHalves) {
  const auto seq = christofides("hoogeveen");
  for (const DistanceMatrix& d : small_instances(60, 303)) {
    const RoutingProblem p = test::make_problem(d, EndRule::kFree);
    const RoutingResult r = seq->sequence(p);
    test::ExpectValidRoute(p, r);
    const double opt = test::brute_force_optimum(p);
    EXPECT_GE(r.length, opt - kTol);
    EXPECT_LE(r.length, 1.5 * opt + kTol) << "n = " << d.size();
  }
}

TEST(ChristofidesBruteForce, PaperRuleEndsAtTheFarthestTask) {
  const auto seq = christofides("paper");
  for (const DistanceMatrix& d : small_instances(30, 404)) {
    const RoutingProblem p = test::make_problem(d, EndRule::kFree);
    const RoutingResult r = seq->sequence(p);
    test::ExpectValidRoute(p, r);
    double farthest = 0.0;
    for (int t : p.tasks) farthest = std::max(farthest, d(0, t));
    EXPECT_DOUBLE_EQ(d(0, r.order.back()), farthest);
    EXPECT_GE(r.length, test::brute_force_optimum(p) - kTol);
  }
}

TEST(ChristofidesBruteForce, HoogeveenFreeEndNoWorseThanTheTreeBound) {
  // The path is at most MST + matching <= 1.5 OPT; on a line it must be optimal (the MST is the
  // path).
  const auto seq = christofides("hoogeveen");
  const std::vector<Point2> line = {{0, 0}, {3, 0}, {1, 0}, {7, 0}, {2, 0}, {5, 0}};
  const RoutingProblem p = test::make_problem(DistanceMatrix::euclidean(line), EndRule::kFree);
  EXPECT_NEAR(seq->sequence(p).length, 7.0, kTol);
}

TEST(PolishBruteForce, NeverWorsensAndStaysValid) {
  Rng rng(55);
  const std::vector<std::vector<PolishMove>> lists = {{PolishMove::kTwoOpt},
                                                      {PolishMove::kOrOpt},
                                                      {PolishMove::kTwoOpt, PolishMove::kOrOpt},
                                                      {PolishMove::kOrOpt, PolishMove::kTwoOpt}};
  for (const DistanceMatrix& d : small_instances(40, 505)) {
    for (EndRule rule : {EndRule::kFree, EndRule::kFixed, EndRule::kClosed}) {
      const RoutingProblem p = test::make_problem(d, rule, rule == EndRule::kFixed ? 1 : -1);
      const double opt = test::brute_force_optimum(p);
      for (const auto& moves : lists) {
        // A random valid starting order.
        std::vector<int> order = p.tasks;
        if (rule == EndRule::kFixed) order.erase(std::find(order.begin(), order.end(), p.end));
        std::shuffle(order.begin(), order.end(), rng.engine());
        order.insert(order.begin(), p.start);
        if (rule == EndRule::kFixed) order.push_back(p.end);
        const double before = p.route_length(order);
        PolishOptions o;
        o.moves = moves;
        const PolishStats s = polish_route(p, order, o);
        EXPECT_EQ(p.check_route(order), "");
        const double after = p.route_length(order);
        EXPECT_LE(after, before + kTol);
        EXPECT_GE(after, opt - kTol);
        EXPECT_NEAR(s.after, after, kTol * std::max(1.0, after));
        EXPECT_NEAR(s.before, before, kTol * std::max(1.0, before));
      }
    }
  }
}

TEST(PolishBruteForce, PolishedChristofidesNeverWorseThanPlain) {
  for (const char* variant : {"paper", "hoogeveen"}) {
    const auto plain = christofides(variant);
    const auto polished = christofides(variant, {"two_opt", "or_opt"});
    for (const DistanceMatrix& d : small_instances(40, 606)) {
      for (EndRule rule : {EndRule::kFree, EndRule::kFixed, EndRule::kClosed}) {
        const RoutingProblem p = test::make_problem(d, rule, rule == EndRule::kFixed ? 2 : -1);
        const RoutingResult a = plain->sequence(p), b = polished->sequence(p);
        test::ExpectValidRoute(p, b);
        EXPECT_LE(b.length, a.length + kTol);
        EXPECT_GE(b.length, test::brute_force_optimum(p) - kTol);
      }
    }
  }
}

// Every 2-opt move checked exhaustively: after polishing with complete neighbour lists none
// improves.
TEST(Polish, TwoOptLocalOptimumOnClosedTours) {
  Rng rng(77);
  for (int trial = 0; trial < 5; ++trial) {
    const int n = 80;
    const DistanceMatrix d = DistanceMatrix::euclidean(test::random_points(rng, n));
    RoutingProblem p = test::make_problem(d, EndRule::kClosed);
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin() + 1, order.end(), rng.engine());
    PolishOptions o;
    o.moves = {PolishMove::kTwoOpt};
    o.neighbors = n - 1;
    polish_route(p, order, o);
    const double len = p.route_length(order);
    for (int i = 0; i < n; ++i) {
      for (int j = i + 2; j < n; ++j) {
        const int a = order[i], b = order[i + 1], c = order[j], e = order[(j + 1) % n];
        if (e == a) continue;
        const double delta = d(a, c) + d(b, e) - d(a, b) - d(c, e);
        EXPECT_GE(delta, -1e-9 * len) << "improving 2-opt move left at " << i << ", " << j;
      }
    }
  }
}

TEST(Polish, UntanglesACrossingAndMovesAStrayTask) {
  // Unit square visited crosswise: 2-opt must find the perimeter.
  const std::vector<Point2> sq = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  RoutingProblem p = test::make_problem(DistanceMatrix::euclidean(sq), EndRule::kClosed);
  std::vector<int> order = {0, 1, 2, 3};
  PolishOptions o;
  o.moves = {PolishMove::kTwoOpt};
  polish_route(p, order, o);
  EXPECT_NEAR(p.route_length(order), 4.0, kTol);
  // Points on a line, one visited out of place at the end: Or-opt moves it back (free end).
  const std::vector<Point2> line = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}};
  RoutingProblem q = test::make_problem(DistanceMatrix::euclidean(line), EndRule::kFree);
  std::vector<int> stray = {0, 1, 3, 4, 5, 2};
  o.moves = {PolishMove::kOrOpt};
  polish_route(q, stray, o);
  EXPECT_EQ(stray, (std::vector<int>{0, 1, 2, 3, 4, 5}));
}

TEST(Polish, KeepsTheFixedEndAndTheStart) {
  Rng rng(88);
  const DistanceMatrix d = DistanceMatrix::euclidean(test::random_points(rng, 60));
  RoutingProblem p = test::make_problem(d, EndRule::kFixed, 17);
  std::vector<int> order = {0};
  for (int i = 1; i < 60; ++i) {
    if (i != 17) order.push_back(i);
  }
  order.push_back(17);
  PolishOptions o;
  o.moves = {PolishMove::kTwoOpt, PolishMove::kOrOpt};
  const double before = p.route_length(order);
  const PolishStats s = polish_route(p, order, o);
  EXPECT_GT(s.improvements, 0);
  EXPECT_LT(p.route_length(order), before);
  EXPECT_EQ(order.front(), 0);
  EXPECT_EQ(order.back(), 17);
  EXPECT_EQ(p.check_route(order), "");
}

TEST(Polish, RejectsAnInvalidRoute) {
  const RoutingProblem p = test::make_problem(
      DistanceMatrix::euclidean(std::vector<Point2>{{0, 0}, {1, 0}, {2, 0}}), EndRule::kFree);
  std::vector<int> bad = {1, 0, 2};
  EXPECT_THROW(polish_route(p, bad, PolishOptions{{PolishMove::kTwoOpt}}), InvalidArgument);
}

double brute_force_matching(int k, const std::vector<double>& w, std::vector<char>& used,
                            int matched = 0) {
  int i = 0;
  while (i < k && used[i]) ++i;
  if (i == k) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  used[i] = 1;
  for (int j = i + 1; j < k; ++j) {
    if (used[j] || !std::isfinite(w[i * k + j])) continue;
    used[j] = 1;
    best = std::min(best, w[i * k + j] + brute_force_matching(k, w, used, matched + 2));
    used[j] = 0;
  }
  used[i] = 0;
  return best;
}

TEST(BlossomMatching, EqualsEnumeration) {
  Rng rng(99);
  for (int trial = 0; trial < 40; ++trial) {
    const int k = 2 * static_cast<int>(rng.integer(1, 5));  // 2..10
    std::vector<double> w(static_cast<std::size_t>(k * k), 0.0);
    for (int i = 0; i < k; ++i) {
      for (int j = i + 1; j < k; ++j) {
        // Integer weights with many ties, some forbidden pairs.
        const double v = trial % 4 == 0 && rng.bernoulli(0.2)
                             ? std::numeric_limits<double>::infinity()
                             : static_cast<double>(rng.integer(0, 9));
        w[i * k + j] = w[j * k + i] = v;
      }
    }
    std::vector<char> used(static_cast<std::size_t>(k), 0);
    const double expected = brute_force_matching(k, w, used);
    const std::vector<int> mate = routing_detail::min_weight_perfect_matching(k, w);
    if (!std::isfinite(expected)) {
      EXPECT_TRUE(mate.empty());
      continue;
    }
    ASSERT_EQ(static_cast<int>(mate.size()), k);
    double total = 0.0;
    for (int i = 0; i < k; ++i) {
      ASSERT_GE(mate[i], 0);
      EXPECT_EQ(mate[mate[i]], i);
      EXPECT_NE(mate[i], i);
      if (mate[i] > i) total += w[i * k + mate[i]];
    }
    EXPECT_DOUBLE_EQ(total, expected) << "k = " << k;
  }
}

TEST(HungarianAssignment, EqualsEnumeration) {
  Rng rng(123);
  for (int trial = 0; trial < 40; ++trial) {
    const int rows = static_cast<int>(rng.integer(1, 5));
    const int cols = rows + static_cast<int>(rng.integer(0, 2));
    std::vector<double> c(static_cast<std::size_t>(rows * cols));
    for (double& x : c) x = static_cast<double>(rng.integer(0, 20));
    // Enumerate injective maps rows -> cols via permutations of the columns.
    std::vector<int> perm(cols);
    std::iota(perm.begin(), perm.end(), 0);
    double best_sum = std::numeric_limits<double>::infinity();
    double best_max = std::numeric_limits<double>::infinity(), best_max_sum = 0.0;
    do {
      double s = 0.0, m = 0.0;
      for (int i = 0; i < rows; ++i)
        s += c[i * cols + perm[i]], m = std::max(m, c[i * cols + perm[i]]);
      best_sum = std::min(best_sum, s);
      if (m < best_max || (m == best_max && s < best_max_sum)) best_max = m, best_max_sum = s;
    } while (std::next_permutation(perm.begin(), perm.end()));
    auto check = [&](const std::vector<int>& a, double& sum, double& mx) {
      ASSERT_EQ(static_cast<int>(a.size()), rows);
      std::vector<int> sorted(a);
      std::sort(sorted.begin(), sorted.end());
      EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end())
          << "columns must be distinct";
      sum = mx = 0.0;
      for (int i = 0; i < rows; ++i)
        sum += c[i * cols + a[i]], mx = std::max(mx, c[i * cols + a[i]]);
    };
    double s1, m1, s2, m2;
    check(routing_detail::min_cost_assignment(rows, cols, c), s1, m1);
    EXPECT_DOUBLE_EQ(s1, best_sum);
    check(routing_detail::bottleneck_assignment(rows, cols, c), s2, m2);
    EXPECT_DOUBLE_EQ(m2, best_max);
    EXPECT_DOUBLE_EQ(s2, best_max_sum);
  }
}

// Exhaustive min-sum / min-max over all splits of all task orders (tiny instances only).
double brute_force_mtsp(const MultiRoutingProblem& p) {
  const int robots = static_cast<int>(p.robot_count());
  std::vector<int> tasks = p.tasks;
  std::sort(tasks.begin(), tasks.end());
  double best = std::numeric_limits<double>::infinity();
  std::function<void(int, int, std::vector<std::vector<int>>&)> split =
      [&](int robot, int from, std::vector<std::vector<int>>& routes) {
        if (robot == robots - 1) {
          routes[robot].assign(1, p.robot_starts[robot]);
          routes[robot].insert(routes[robot].end(), tasks.begin() + from, tasks.end());
          best = std::min(best, p.cost(routes));
          return;
        }
        for (int to = from; to <= static_cast<int>(tasks.size()); ++to) {
          routes[robot].assign(1, p.robot_starts[robot]);
          routes[robot].insert(routes[robot].end(), tasks.begin() + from, tasks.begin() + to);
          split(robot + 1, to, routes);
        }
      };
  do {
    std::vector<std::vector<int>> routes(static_cast<std::size_t>(robots));
    split(0, 0, routes);
  } while (std::next_permutation(tasks.begin(), tasks.end()));
  return best;
}

TEST(GeneticMtspBruteForce, FindsTheOptimumOfTinyInstances) {
  const auto ga = dispatcher_registry().create("genetic_mtsp");
  Rng rng(31);
  for (int trial = 0; trial < 6; ++trial) {
    const auto pts = test::random_points(rng, 2 + 6);
    MultiRoutingProblem p;
    p.robot_starts = {0, 1};
    p.tasks = {2, 3, 4, 5, 6, 7};
    p.distances = DistanceMatrix::euclidean(pts);
    p.objective = trial % 2 ? MultiObjective::kMinMax : MultiObjective::kMinSum;
    const DispatchResult r = ga->dispatch(p);
    test::ExpectValidDispatch(p, r);
    EXPECT_NEAR(p.cost(r.routes), brute_force_mtsp(p), 1e-9)
        << multi_objective_names().name(p.objective);
  }
}

TEST(AmtspGroundTruth, OneRobotIsItsSequencersPath) {
  const auto amtsp = dispatcher_registry().create("amtsp");
  const auto seq = sequencer_registry().create("christofides");
  Rng rng(41);
  const auto pts = test::random_points(rng, 1 + 20);
  MultiRoutingProblem mp;
  mp.robot_starts = {0};
  for (int t = 1; t <= 20; ++t) mp.tasks.push_back(t);
  mp.distances = DistanceMatrix::euclidean(pts);
  const DispatchResult r = amtsp->dispatch(mp);
  const RoutingResult s = seq->sequence(test::make_problem(mp.distances, EndRule::kFree));
  test::ExpectValidDispatch(mp, r);
  EXPECT_EQ(r.routes[0], s.order);
}

TEST(AmtspGroundTruth, SeparatedClustersGoToTheirNearestRobots) {
  // Three tight clusters far apart, each with a robot nearby (robots listed in another order).
  const auto amtsp = dispatcher_registry().create("amtsp");
  std::vector<Point2> pts = {{100, 1}, {0, 1}, {50, 101}};  // robots 0, 1, 2
  const Point2 centres[3] = {{0, 0}, {100, 0}, {50, 100}};
  Rng rng(7);
  MultiRoutingProblem p;
  p.robot_starts = {0, 1, 2};
  for (int c = 0; c < 3; ++c) {
    for (int k = 0; k < 5; ++k) {
      p.tasks.push_back(static_cast<int>(pts.size()));
      pts.push_back(centres[c] + Point2{rng.uniform(-1, 1), rng.uniform(-1, 1)});
      p.task_positions.push_back(pts.back());
    }
  }
  p.distances = DistanceMatrix::euclidean(pts);
  const DispatchResult r = amtsp->dispatch(p);
  test::ExpectValidDispatch(p, r);
  const int expected_cluster[3] = {1, 0, 2};  // robot 0 sits by cluster 1, robot 1 by cluster 0
  for (int robot = 0; robot < 3; ++robot) {
    ASSERT_EQ(r.routes[robot].size(), 6u) << "robot " << robot;
    for (std::size_t k = 1; k < r.routes[robot].size(); ++k) {
      EXPECT_LT(distance(pts[r.routes[robot][k]], centres[expected_cluster[robot]]), 2.0);
    }
  }
}

}  // namespace
}  // namespace omtscan
