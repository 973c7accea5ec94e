// The smoothing energy's analytic gradient and Hessian against finite differences on random
// paths over random eta fields.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/rng.hpp"
#include "formulations/smoothing/smoothing_energy.hpp"

namespace omtscan {
namespace {

// A random eta field (values in [0.05, 1.5]) and a random path of n samples inside it, with tasks.
SmoothingProblem random_problem(std::uint64_t seed, std::size_t n) {
  Rng rng(seed);
  Grid2D<double> v(GridGeometry{{-1.0, -0.5}, 0.1, 30, 25}, 0.0);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = rng.uniform(0.05, 1.5);
  SmoothingProblem p;
  p.eta = std::make_shared<DistanceField>(v);
  Point2 q{rng.uniform(-0.6, 1.4), rng.uniform(-0.2, 1.4)};
  for (std::size_t i = 0; i < n; ++i) {
    p.polyline.push_back(q);
    q += Point2{rng.uniform(-0.12, 0.12), rng.uniform(-0.12, 0.12)};
    q.x = std::clamp(q.x, -0.8, 1.8);
    q.y = std::clamp(q.y, -0.3, 1.8);
  }
  for (std::size_t i = 2; i < n; i += 3) {
    p.tasks.push_back({i,
                       p.polyline[i] + Point2{rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05)},
                       rng.uniform(-kPi, kPi)});
  }
  p.lambda = 10.0;
  p.require_valid();
  return p;
}

std::vector<Point2> perturbed(const std::vector<Point2>& path, std::size_t i, int c, double h) {
  std::vector<Point2> q = path;
  (c == 0 ? q[i].x : q[i].y) += h;
  return q;
}

TEST(SmoothingEnergy, GradientMatchesFiniteDifferences) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const SmoothingProblem p = random_problem(seed, 25);
    const SmoothingEnergy energy(p);
    std::vector<Point2> grad(p.size());
    const double e = energy.gradient(p.polyline, grad);
    EXPECT_DOUBLE_EQ(e, energy.value(p.polyline));
    const double h = 1e-7;
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (int c = 0; c < 2; ++c) {
        const double fd = (energy.value(perturbed(p.polyline, i, c, h)) -
                           energy.value(perturbed(p.polyline, i, c, -h))) /
                          (2 * h);
        const double an = c == 0 ? grad[i].x : grad[i].y;
        EXPECT_NEAR(an, fd, 1e-5 * (1.0 + std::abs(fd)))
            << "seed " << seed << " sample " << i << " coord " << c;
      }
    }
  }
}

TEST(SmoothingEnergy, HessianMatchesFiniteDifferencesOfTheGradient) {
  for (std::uint64_t seed = 11; seed <= 16; ++seed) {
    const SmoothingProblem p = random_problem(seed, 9);
    const SmoothingEnergy energy(p);
    PathHessian h;
    energy.hessian(p.polyline, h);
    ASSERT_EQ(h.diagonal.size(), p.size());
    ASSERT_EQ(h.upper.size(), p.size() - 1);
    const std::size_t n = p.size();
    // Dense analytic Hessian from the blocks.
    auto analytic = [&](std::size_t i, int a, std::size_t j, int b) -> double {
      if (i == j) return h.diagonal[i].m[a][b];
      if (j == i + 1) return h.upper[i].m[a][b];
      if (i == j + 1) return h.upper[j].m[b][a];
      return 0.0;
    };
    const double step = 1e-6;
    std::vector<Point2> gp(n), gm(n);
    for (std::size_t j = 0; j < n; ++j) {
      for (int b = 0; b < 2; ++b) {
        energy.gradient(perturbed(p.polyline, j, b, step), gp);
        energy.gradient(perturbed(p.polyline, j, b, -step), gm);
        for (std::size_t i = 0; i < n; ++i) {
          for (int a = 0; a < 2; ++a) {
            const double fd = ((a == 0 ? gp[i].x - gm[i].x : gp[i].y - gm[i].y)) / (2 * step);
            EXPECT_NEAR(analytic(i, a, j, b), fd, 1e-4 * (1.0 + std::abs(fd)))
                << "seed " << seed << " H[(" << i << "," << a << "),(" << j << "," << b << ")]";
          }
        }
      }
    }
    // Symmetric diagonal blocks.
    for (const Mat2& d : h.diagonal) EXPECT_NEAR(d.m[0][1], d.m[1][0], 1e-12);
  }
}

TEST(SmoothingEnergy, MatchesTheFormulaTermByTerm) {
  const SmoothingProblem p = random_problem(21, 12);
  const SmoothingEnergy energy(p);
  double e = 0.0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double a = std::max(p.eta->value(p.polyline[i]), p.eta_floor);
    const double b = std::max(p.eta->value(p.polyline[i + 1]), p.eta_floor);
    e += 2.0 / (a + b) * squared_distance(p.polyline[i], p.polyline[i + 1]);
  }
  for (const SmoothingTask& t : p.tasks)
    e += p.lambda * squared_distance(p.polyline[t.sample], t.anchor);
  EXPECT_NEAR(energy.value(p.polyline), e, 1e-12 * e);
  std::vector<double> w;
  energy.segment_weights(p.polyline, w);
  ASSERT_EQ(w.size(), p.size() - 1);
  EXPECT_NEAR(w[3], 2.0 / (p.eta->value(p.polyline[3]) + p.eta->value(p.polyline[4])), 1e-12);
}

TEST(SmoothingEnergy, FloorKeepsTheWeightFiniteOnObstacles) {
  SmoothingProblem p;
  p.eta = std::make_shared<DistanceField>(Grid2D<double>(GridGeometry{{0, 0}, 0.1, 10, 10}, 0.0));
  p.polyline = {{0.3, 0.3}, {0.5, 0.3}};
  p.eta_floor = 0.02;
  const SmoothingEnergy energy(p);
  EXPECT_NEAR(energy.value(p.polyline), 2.0 / 0.04 * 0.04, 1e-12);
  std::vector<Point2> g(2);
  energy.gradient(p.polyline, g);
  EXPECT_NEAR(g[0].x, -2.0 / 0.04 * 2 * 0.2,
              1e-9);  // only the length term: eta is flat at the floor
  EXPECT_NEAR(g[0].y, 0.0, 1e-12);
}

}  // namespace
}  // namespace omtscan
