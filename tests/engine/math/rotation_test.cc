#include "engine/math/rotation.h"

#include <gtest/gtest.h>

#include "engine/core/random.h"

namespace ohprl::math {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Rotation, AxisAngleRoundTrip) {
  RandomStream rng(4);
  for (int i = 0; i < 1000; ++i) {
    Vec3 v{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    v = clamp_norm(v, 3.0);
    const Vec3 back = to_axis_angle(from_axis_angle(v));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], v[k], 1e-9);
  }
}

TEST(Rotation, QuarterTurnAboutZ) {
  const Quat q = from_axis_angle({0, 0, kPi / 2});
  EXPECT_NEAR(q[0], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(q[3], std::sqrt(0.5), 1e-12);
  // x axis rotated: q * (0, 1, 0, 0) * q^-1 = (0, 0, 1, 0)
  const Quat x = multiply(multiply(q, {0, 1, 0, 0}), conjugate(q));
  EXPECT_NEAR(x[1], 0.0, 1e-12);
  EXPECT_NEAR(x[2], 1.0, 1e-12);
}

TEST(Rotation, OrientationErrorIsInTheWorldFrame) {
  // current = world-frame turn r applied to desired: the error is exactly r
  RandomStream rng(5);
  for (int i = 0; i < 200; ++i) {
    const Quat desired = normalized({rng.normal(), rng.normal(), rng.normal(), rng.normal()});
    const Vec3 r{rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)};
    const Quat current = multiply(from_axis_angle(r), desired);
    const Vec3 e = orientation_error(current, desired);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(e[k], r[k], 1e-9);
    EXPECT_NEAR(angle_between(current, desired), norm(r), 1e-9);
  }
}

TEST(Rotation, ErrorTakesTheShortWayRound) {
  const Quat a = from_axis_angle({0, 0, 3.0});
  const Quat b = from_axis_angle({0, 0, -3.0});
  EXPECT_NEAR(angle_between(a, b), 2 * kPi - 6.0, 1e-9);
  EXPECT_NEAR(angle_between(a, {-a[0], -a[1], -a[2], -a[3]}), 0.0, 1e-9);  // same rotation
}

TEST(Rotation, ClampNorm) {
  const Vec3 v = clamp_norm({3, 4, 0}, 1.0);
  EXPECT_NEAR(norm(v), 1.0, 1e-12);
  EXPECT_NEAR(v[0] / v[1], 0.75, 1e-12);
  EXPECT_EQ(clamp_norm({0.1, 0, 0}, 1.0)[0], 0.1);
}

}  // namespace
}  // namespace ohprl::math
