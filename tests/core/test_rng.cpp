#include <gtest/gtest.h>

#include "core/rng.hpp"

namespace omtscan {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    differs = differs || x != c.uniform();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, SplitStreamsAreReproducibleAndIndependent) {
  const Rng root(7);
  Rng n1 = root.split("noise"), n2 = root.split("noise"), s = root.split("starts");
  EXPECT_EQ(n1.seed(), n2.seed());
  EXPECT_NE(n1.seed(), s.seed());
  EXPECT_EQ(n1.integer(0, 1000000), n2.integer(0, 1000000));
  EXPECT_NE(Rng(1).split("x").seed(), Rng(2).split("x").seed());
}

TEST(Fnv1a, KnownVectors) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

}  // namespace
}  // namespace omtscan
