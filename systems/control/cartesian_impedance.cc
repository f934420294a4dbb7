#include "systems/control/cartesian_impedance.h"

#include <algorithm>
#include <stdexcept>

#include "engine/core/system_context.h"
#include "engine/math/rotation.h"

namespace ohprl {

CartesianImpedance::CartesianImpedance(Params params) : params_(std::move(params)) {
  for (int k = 0; k < 3; ++k) {
    if (params_.workspace_low[k] >= params_.workspace_high[k]) {
      throw std::invalid_argument("workspace_low must be below workspace_high on every axis");
    }
  }
}

void CartesianImpedance::prepare(SystemContext& context) const {
  ImpedanceGains& gains = context.emplace<ImpedanceGains>();
  gains.kp_position = params_.kp_position;
  gains.kp_rotation = params_.kp_rotation;
  gains.damping_ratio = params_.damping_ratio;
  gains.null_kp = params_.null_kp;
  gains.null_damping_ratio = params_.damping_ratio;
  std::copy(params_.posture.begin(), params_.posture.end(), gains.posture.begin());
  gains.torque_scale = params_.torque_scale;
}

void CartesianImpedance::run(SystemContext& context, const View& data) const {
  const auto actions = data.get<ExecutedAction>();
  const auto tcps = data.get<TcpState>();
  const auto targets = data.get<ImpedanceTarget>();
  context.for_each_entity([&](Entity e) {
    const ArmAction& a = actions[e].action;
    const TcpState& tcp = tcps[e];
    ImpedanceTarget& target = targets[e];
    const math::Vec3 step = math::clamp_norm(a.delta_position, params_.max_position_step);
    for (int k = 0; k < 3; ++k) {
      target.position[k] = std::clamp(tcp.position[k] + step[k], params_.workspace_low[k],
                                      params_.workspace_high[k]);
    }
    const math::Vec3 turn = math::clamp_norm(a.delta_rotation, params_.max_rotation_step);
    target.orientation =
        math::normalized(math::multiply(math::from_axis_angle(turn), tcp.orientation));
    target.gripper_ctrl = 255.0 * std::clamp(a.gripper, 0.0, 1.0);
    target.active = true;
  });
}

}  // namespace ohprl
