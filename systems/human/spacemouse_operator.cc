#include "systems/human/spacemouse_operator.h"

#include <cmath>
#include <stdexcept>

#include "components/arm.h"
#include "components/operator.h"
#include "engine/core/system_context.h"
#include "systems/human/spacemouse_source.h"

namespace ohprl {

SpaceMouseOperator::SpaceMouseOperator(Params params) : params_(std::move(params)) {
  for (std::size_t i = 0; i < 6; ++i) {
    const std::string& m = params_.axis_map[i];
    if (m.size() != 2 || (m[0] != '+' && m[0] != '-') || m[1] < 'x' || m[1] > 'z') {
      throw std::invalid_argument("axis_map[" + std::to_string(i) + "] is '" + m +
                                  "': write a sign and a world axis, such as +x or -z");
    }
    sign_[i] = m[0] == '+' ? 1.0 : -1.0;
    world_axis_[i] = m[1] - 'x';
  }
  if (params_.close_button == params_.open_button) {
    throw std::invalid_argument("close_button and open_button must differ");
  }
  if (params_.success_button == params_.close_button ||
      params_.success_button == params_.open_button) {
    throw std::invalid_argument("success_button must differ from close_button and open_button");
  }
}

void SpaceMouseOperator::declare_extra(Declaration& d) const {
  if (params_.success_button >= 0) d.write<OperatorLabel>();
}

void SpaceMouseOperator::prepare(SystemContext& context) const {
  if (context.entities() != 1) {
    throw std::invalid_argument("one person drives one arm: the pipeline needs run.entities: 1");
  }
  SpaceMouseDevice& device = context.write<SpaceMouseDevice>();
  if (device.source == nullptr) device.source = open_spacenav();
}

void SpaceMouseOperator::run(SystemContext& context, const View& data) const {
  const SpaceMouseReading r = data.get<SpaceMouseDevice>().source->read();
  const ArmAction& proposal = data.get<PolicyAction>()[0].action;
  OperatorAction& out = data.get<OperatorAction>()[0];
  ArmAction a;
  bool deflected = false;
  for (std::size_t i = 0; i < 6; ++i) {
    double v = static_cast<double>(r.axes[i]) / params_.full_scale;
    v = std::max(-1.0, std::min(1.0, v));
    if (std::abs(v) <= params_.deadzone) continue;
    deflected = true;
    // rescale so motion starts from zero at the deadzone's edge
    v = std::copysign((std::abs(v) - params_.deadzone) / (1.0 - params_.deadzone), v);
    const auto axis = static_cast<std::size_t>(world_axis_[i]);
    if (i < 3) {
      a.delta_position[axis] += sign_[i] * v * params_.position_scale;
    } else {
      a.delta_rotation[axis] += sign_[i] * v * params_.rotation_scale;
    }
  }
  const bool close = (r.buttons >> params_.close_button) & 1u;
  const bool open = (r.buttons >> params_.open_button) & 1u;
  a.gripper = close ? 0.0 : (open ? 1.0 : proposal.gripper);
  unsigned gripper_buttons = r.buttons;
  if (params_.success_button >= 0) {
    const unsigned bit = 1u << params_.success_button;
    context.write<OperatorLabel>()[0].success_held = (r.buttons & bit) != 0;
    gripper_buttons &= ~bit;  // labelling is not taking over
  }
  out.takeover = deflected || gripper_buttons != 0;
  out.action = a;
}

}  // namespace ohprl
