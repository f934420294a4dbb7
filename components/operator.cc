#include "components/operator.h"

#include <algorithm>

namespace ohprl {

const char* takeover_kind_name(TakeoverKind kind) {
  switch (kind) {
    case TakeoverKind::clean:
      return "clean";
    case TakeoverKind::wrong:
      return "wrong";
    case TakeoverKind::unneeded:
      return "unneeded";
    case TakeoverKind::novice:
      return "novice";
    case TakeoverKind::late:
      return "late";
  }
  return "clean";
}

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

void to_learned(const ArmAction& action, const ActionScale& scale, double* out) {
  std::array<double, kActionSize> full{};
  to_normalized(action, scale, full);
  for (std::size_t k = 0; k < full.size(); ++k) {
    if (scale.learned[k]) *out++ = full[k];
  }
}

ArmAction from_learned(const double* learned, const ActionScale& scale) {
  double full[kActionSize] = {0, 0, 0, 0, 0, 0, 0};
  for (std::size_t k = 0; k < static_cast<std::size_t>(kActionSize); ++k) {
    if (scale.learned[k]) full[k] = *learned++;
  }
  return from_normalized(full, scale);
}

}  // namespace ohprl
