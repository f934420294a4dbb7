// Adam and the Polyak update: the textbook step, the refusal of non-finite gradients, and
// chunks on workers giving the serial result bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/core/random.h"
#include "engine/nn/adam.h"
#include "tests/engine/nn/gradient_check.h"

namespace ohprl::nn::testing {
namespace {

Parameters<float> random_parameters(std::size_t size, std::uint64_t seed) {
  Parameters<float> p;
  p.add("w", static_cast<Eigen::Index>(size), 1);
  RandomStream rng(seed);
  for (float& v : p.values()) v = float(rng.uniform(-1, 1));
  for (float& g : p.grads()) g = float(rng.uniform(-1, 1));
  return p;
}

TEST(Adam, TwoStepsFollowTheTextbookFormula) {
  Parameters<float> p = random_parameters(40000, 1);  // three chunks
  Adam<float> adam(p.size(), {1e-2, 0.9, 0.999, 1e-8});
  std::vector<double> value(p.values().begin(), p.values().end()), m(40000, 0), v(40000, 0);
  for (int t = 1; t <= 2; ++t) {
    ASSERT_TRUE(adam.step(p));
    for (std::size_t i = 0; i < value.size(); ++i) {
      const double g = p.grads()[i];
      m[i] = 0.9 * m[i] + 0.1 * g;
      v[i] = 0.999 * v[i] + 0.001 * g * g;
      const double m_hat = m[i] / (1 - std::pow(0.9, t)), v_hat = v[i] / (1 - std::pow(0.999, t));
      value[i] -= 1e-2 * m_hat / (std::sqrt(v_hat) + 1e-8);
      EXPECT_NEAR(p.values()[i], value[i], 1e-6) << "step " << t << ", element " << i;
    }
  }
  EXPECT_EQ(adam.steps(), 2);
}

TEST(Adam, ClippingScalesAGradientAboveTheNormToItAndLeavesOneBelowItExact) {
  Parameters<float> p = random_parameters(40000, 3), scaled = p;
  double squares = 0;
  for (float g : p.grads()) squares += double(g) * g;
  const double norm = std::sqrt(squares);  // about 115 for 40000 draws of U(-1, 1)
  Adam<float>::Settings clipped{1e-2};
  clipped.clip_norm = norm / 4;
  Adam<float> adam(p.size(), clipped), reference(p.size(), {1e-2});
  for (float& g : scaled.grads()) g = float(double(g) / 4);
  ASSERT_TRUE(adam.step(p));
  ASSERT_TRUE(reference.step(scaled));
  for (std::size_t i = 0; i < p.size(); i += 997) {
    EXPECT_NEAR(adam.first_moment()[i], reference.first_moment()[i], 1e-7) << i;
    EXPECT_NEAR(adam.second_moment()[i], reference.second_moment()[i], 1e-9) << i;
  }
  // a norm at the limit or below it: the bits of no clipping at all
  Parameters<float> q = random_parameters(40000, 4), r = q;
  clipped.clip_norm = 2 * norm;
  Adam<float> loose(q.size(), clipped), plain(q.size(), {1e-2});
  ASSERT_TRUE(loose.step(q));
  ASSERT_TRUE(plain.step(r));
  EXPECT_EQ(q.values(), r.values());
  EXPECT_EQ(loose.second_moment(), plain.second_moment());
}

TEST(Adam, ANonFiniteGradientChangesNothingAndIsCounted) {
  for (float bad :
       {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    Parameters<float> p = random_parameters(40000, 2);
    Adam<float> adam(p.size(), {});
    ASSERT_TRUE(adam.step(p));
    const Buffer<float> values = p.values(), m = adam.first_moment(), v = adam.second_moment();
    p.grads()[33333] = bad;
    EXPECT_FALSE(adam.step(p));
    EXPECT_EQ(p.values(), values);
    EXPECT_EQ(adam.first_moment(), m);
    EXPECT_EQ(adam.second_moment(), v);
    EXPECT_EQ(adam.steps(), 1);
    EXPECT_EQ(adam.skipped(), 1);
  }
}

TEST(AllFinite, FindsOneNanOrInfAnywhereAndPassesEveryFiniteValue) {
  constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
  constexpr float kInf = std::numeric_limits<float>::infinity();
  // finite extremes: the largest (x * 0 must not overflow), the smallest denormal, -0
  const float extremes[] = {std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(),
                            std::numeric_limits<float>::denorm_min(), -0.0f, 1e-30f};
  for (std::size_t size : {1u, 7u, 16u, 17u, 1000u}) {
    Buffer<float> values(size + 1, 0.5f);
    for (std::size_t i = 0; i < size; ++i) values[i + 1] = extremes[i % 5];
    // from an offset of one float too, so the vector loads start unaligned
    EXPECT_TRUE(all_finite(values));
    EXPECT_TRUE(all_finite(values.data() + 1, size));
    for (float bad : {kNan, kInf, -kInf}) {
      for (std::size_t at : {std::size_t{0}, size / 2, size - 1}) {
        Buffer<float> spoiled = values;
        spoiled[at + 1] = bad;
        EXPECT_FALSE(all_finite(spoiled)) << bad << " at " << at << " of " << size;
        EXPECT_FALSE(all_finite(spoiled.data() + 1, size)) << bad << " at " << at;
      }
    }
  }
  EXPECT_TRUE(all_finite(Buffer<float>{}));
  EXPECT_FALSE(all_finite(Buffer<double>{1.0, std::numeric_limits<double>::infinity()}));
}

TEST(Adam, ChunksOnWorkersInAnyOrderGiveTheSerialBits) {
  const ReversedParallelFor reversed;
  Parameters<float> serial = random_parameters(40000, 3), chunked = random_parameters(40000, 3);
  Adam<float> a(serial.size(), {}), b(chunked.size(), {});
  for (int t = 0; t < 3; ++t) {
    ASSERT_TRUE(a.step(serial));
    ASSERT_TRUE(b.step(chunked, &reversed));
  }
  EXPECT_EQ(serial.values(), chunked.values());
  EXPECT_EQ(a.second_moment(), b.second_moment());
}

TEST(Adam, ThenRunsOnEachUpdatedChunkOnceAndAFusedPolyakGivesTheSeparateBits) {
  const ReversedParallelFor reversed;
  // 40000 parameters: three chunks of the fixed chunk size, the last one short
  Parameters<float> apart = random_parameters(40000, 6), fused = random_parameters(40000, 6);
  Parameters<float> target_apart = random_parameters(40000, 7),
                    target_fused = random_parameters(40000, 7);
  Adam<float> a(apart.size(), {}), b(fused.size(), {});
  for (int t = 0; t < 3; ++t) {
    ASSERT_TRUE(a.step(apart, &reversed));
    target_apart.polyak_from(apart, 0.05f, &reversed);
    std::vector<int> seen(fused.size(), 0);
    const Buffer<float> before = fused.values();
    ASSERT_TRUE(b.step_then(fused, &reversed, [&](std::size_t begin, std::size_t size) {
      // the chunk is already updated when then() sees it
      EXPECT_NE(fused.values()[begin], before[begin]) << begin;
      for (std::size_t i = begin; i < begin + size; ++i) ++seen[i];
      target_fused.polyak_chunk(fused, 0.05f, begin, size);
    }));
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), static_cast<long>(seen.size()));
  }
  EXPECT_EQ(apart.values(), fused.values());
  EXPECT_EQ(target_apart.values(), target_fused.values());
  // a gradient that is not finite: no chunk is updated, so then() never runs
  fused.grads()[123] = std::numeric_limits<float>::quiet_NaN();
  int calls = 0;
  EXPECT_FALSE(b.step_then(fused, &reversed, [&](std::size_t, std::size_t) { ++calls; }));
  EXPECT_EQ(calls, 0);
}

TEST(Polyak, MovesTauOfTheWayInAnyChunkOrder) {
  const ReversedParallelFor reversed;
  Parameters<float> source = random_parameters(40000, 4), target = random_parameters(40000, 5);
  Parameters<float> other = random_parameters(40000, 5);
  const Buffer<float> before = target.values();
  target.polyak_from(source, 0.25f);
  other.polyak_from(source, 0.25f, &reversed);
  EXPECT_EQ(target.values(), other.values());
  for (std::size_t i = 0; i < before.size(); i += 997) {
    EXPECT_NEAR(target.values()[i], 0.75 * before[i] + 0.25 * source.values()[i], 1e-6);
  }
}

}  // namespace
}  // namespace ohprl::nn::testing
