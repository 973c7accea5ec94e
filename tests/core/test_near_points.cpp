#include <gtest/gtest.h>

#include <vector>

#include "core/near_points.hpp"
#include "core/rng.hpp"

namespace omtscan {
namespace {

std::vector<char> brute_force(const std::vector<Vec3>& queries, const std::vector<Vec3>& cloud,
                              double d) {
  std::vector<char> out(queries.size(), 0);
  for (std::size_t q = 0; q < queries.size(); ++q)
    for (const Vec3& p : cloud)
      if ((p - queries[q]).squared_norm() <= d * d) out[q] = 1;
  return out;
}

TEST(NearPoints, AgreesWithBruteForceOnRandomCloudsAcrossCellEdges) {
  Rng rng(11);
  for (double d : {0.05, 0.1, 0.37}) {
    std::vector<Vec3> cloud, queries;
    // A few metres around the origin, so that cells of both signs and the axis planes are hit;
    // queries reach beyond the cloud, so that both answers occur.
    for (int i = 0; i < 3000; ++i)
      cloud.push_back({rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0), rng.uniform(-0.5, 0.5)});
    for (int i = 0; i < 2000; ++i)
      queries.push_back({rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0), rng.uniform(-1.0, 1.0)});
    const std::vector<char> expected = brute_force(queries, cloud, d);
    EXPECT_EQ(has_point_within(queries, cloud, d), expected) << "distance " << d;
    int hits = 0;
    for (char c : expected) hits += c;
    EXPECT_GT(hits, 20) << d;  // both answers occur
    EXPECT_LT(hits, 1900) << d;
  }
}

TEST(NearPoints, APointJustInsideCountsAndJustOutsideDoesNot) {
  const double d = 0.1;
  // Across a cell boundary (cells are 2 d wide, boundary at x = 0.2) and at negative coordinates.
  const std::vector<Vec3> cloud{{0.2 + 0.099, 0.0, 0.0}, {-0.61, -0.61, 0.0}};
  const NearPointIndex index(cloud, d);
  EXPECT_TRUE(index.any_within({0.2, 0.0, 0.0}));
  EXPECT_FALSE(index.any_within({0.2 - 0.002, 0.0, 0.0}));
  EXPECT_TRUE(index.any_within({-0.61, -0.61 + 0.0999, 0.0}));
  EXPECT_FALSE(index.any_within({-0.61, -0.61 + 0.1001, 0.0}));
  EXPECT_FALSE(NearPointIndex({}, d).any_within({0.0, 0.0, 0.0}));
  EXPECT_EQ(has_point_within(std::vector<Vec3>{{0, 0, 0}}, {}, d), std::vector<char>{0});
}

}  // namespace
}  // namespace omtscan
