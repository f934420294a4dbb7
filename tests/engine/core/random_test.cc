#include "engine/core/random.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ohprl {
namespace {

TEST(Random, StableHashIsFnv1a) {
  EXPECT_EQ(stable_hash(""), 14695981039346656037ull);
  EXPECT_EQ(stable_hash("a"), 0xaf63dc4c8601ec8cull);
}

TEST(Random, UniformIsInRangeWithTheRightMean) {
  RandomStream rng(1);
  double sum = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);  // 5 sigma is 0.0046
}

TEST(Random, NormalHasZeroMeanAndUnitVariance) {
  RandomStream rng(2);
  double sum = 0, squares = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    squares += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.016);
  EXPECT_NEAR(squares / n, 1.0, 0.025);
}

TEST(Random, BelowCoversItsRange) {
  RandomStream rng(3);
  int counts[7] = {};
  for (int i = 0; i < 70000; ++i) {
    const auto k = rng.below(7);
    ASSERT_LT(k, 7u);
    ++counts[k];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
}

TEST(Random, DerivedStreamsAreReproducibleAndDistinct) {
  EXPECT_EQ(RandomStream::derive(1, 2, 3, 4).next_u64(),
            RandomStream::derive(1, 2, 3, 4).next_u64());
  EXPECT_NE(RandomStream::derive(1, 2, 3, 4).next_u64(),
            RandomStream::derive(1, 2, 3, 5).next_u64());
  EXPECT_NE(RandomStream::derive(1, 2, 3, 4, 0).next_u64(),
            RandomStream::derive(1, 2, 3, 4, 1).next_u64());
}

}  // namespace
}  // namespace ohprl
