#include "systems/arbiter/intervention_arbiter.h"

#include <algorithm>

#include "components/arm.h"
#include "engine/core/system_context.h"
#include "engine/math/rotation.h"

namespace ohprl {

void InterventionArbiter::declare(Declaration& d) const {
  d.in_phase(Phase::arbitrate).read<PolicyAction>().write<ExecutedAction>();
}

void InterventionArbiter::run(SystemContext& context) const {
  const auto proposals = context.read<PolicyAction>();
  const auto executed = context.write<ExecutedAction>();
  context.for_each_entity([&](Entity e) {
    const ArmAction& a = proposals[e].action;
    ArmAction& out = executed[e].action;
    out.delta_position = math::clamp_norm(a.delta_position, params_.max_position_step);
    out.delta_rotation = math::clamp_norm(a.delta_rotation, params_.max_rotation_step);
    out.gripper = std::clamp(a.gripper, 0.0, 1.0);
  });
}

}  // namespace ohprl
