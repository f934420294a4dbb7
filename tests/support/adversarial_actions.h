// Commands no sane policy sends, for the hard-limit tests: each number ordinary, huge (1e300,
// the largest double), the smallest denormal, NaN or an infinity, drawn per component.
#pragma once

#include <cmath>
#include <limits>
#include <random>

#include "components/arm.h"

namespace ohprl::testing {

inline double adversarial_value(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> kind(0, 9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  switch (kind(rng)) {
    case 0:
      return std::numeric_limits<double>::quiet_NaN();
    case 1:
      return u(rng) < 0 ? -std::numeric_limits<double>::infinity()
                        : std::numeric_limits<double>::infinity();
    case 2:
      return u(rng) < 0 ? -std::numeric_limits<double>::max() : std::numeric_limits<double>::max();
    case 3:
      return 1e300 * u(rng);
    case 4:
      return std::numeric_limits<double>::denorm_min();
    default:
      return 10.0 * u(rng);
  }
}

inline ArmAction adversarial_action(std::mt19937_64& rng) {
  ArmAction a;
  for (double& x : a.delta_position) x = adversarial_value(rng);
  for (double& x : a.delta_rotation) x = adversarial_value(rng);
  a.gripper = adversarial_value(rng);
  return a;
}

/// Every number of the command is finite (the tests' own check, not the arbiter's).
inline bool all_finite(const ArmAction& a) {
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(a.delta_position[k]) || !std::isfinite(a.delta_rotation[k])) return false;
  }
  return std::isfinite(a.gripper);
}

}  // namespace ohprl::testing
