#include "components/operator.h"

#include <algorithm>

namespace ohprl {

void to_normalized(const ArmAction& a, const ActionScale& scale,
                   std::array<double, kActionSize>& out) {
  for (std::size_t k = 0; k < 3; ++k) {
    out[k] = std::clamp(a.delta_position[k] / scale.position, -1.0, 1.0);
    out[3 + k] = std::clamp(a.delta_rotation[k] / scale.rotation, -1.0, 1.0);
  }
  out[6] = std::clamp(2.0 * a.gripper - 1.0, -1.0, 1.0);
}

ArmAction from_normalized(const double* n, const ActionScale& scale) {
  ArmAction a;
  for (std::size_t k = 0; k < 3; ++k) {
    a.delta_position[k] = std::clamp(n[k], -1.0, 1.0) * scale.position;
    a.delta_rotation[k] = std::clamp(n[3 + k], -1.0, 1.0) * scale.rotation;
  }
  a.gripper = 0.5 * (std::clamp(n[6], -1.0, 1.0) + 1.0);
  return a;
}

}  // namespace ohprl
