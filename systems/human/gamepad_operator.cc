#include "systems/human/gamepad_operator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/core/system_context.h"
#include "systems/human/evdev_gamepad.h"

namespace ohprl {
namespace {

int button_of(const char* field, const std::string& name) {
  const int b = gamepad_button(name);
  if (b < 0) {
    throw std::invalid_argument(std::string(field) + " is '" + name +
                                "', which names no gamepad button (south, east, north, west, "
                                "left_bumper, right_bumper, select, start, mode, left_stick, "
                                "right_stick)");
  }
  return b;
}

}  // namespace

GamepadOperator::GamepadOperator(Params params) : params_(std::move(params)) {
  const std::vector<std::string> motions = {"+x", "-x", "+y", "-y", "+z", "-z", "+yaw", "-yaw"};
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string& m = params_.axis_map[i];
    if (m == "none") {
      target_[i] = -1;
      continue;
    }
    const auto it = std::find(motions.begin(), motions.end(), m);
    if (it == motions.end()) {
      throw std::invalid_argument("axis_map[" + std::to_string(i) + "] (" +
                                  gamepad_axis_names()[i] + ") is '" + m +
                                  "': write +x -x +y -y +z -z +yaw -yaw or none");
    }
    const auto k = static_cast<int>(it - motions.begin());
    target_[i] = k / 2;  // x, y, z, yaw
    sign_[i] = k % 2 == 0 ? 1.0 : -1.0;
  }
  if (params_.takeover == "left_trigger" || params_.takeover == "right_trigger") {
    takeover_ = -1 - gamepad_axis(params_.takeover);
  } else {
    takeover_ = button_of("takeover", params_.takeover);
  }
  close_ = button_of("close", params_.close);
  open_ = button_of("open", params_.open);
  if (close_ == open_) throw std::invalid_argument("close and open must be different buttons");
  if (!params_.success.empty()) {
    success_ = button_of("success", params_.success);
    if (success_ == close_ || success_ == open_ || success_ == takeover_) {
      throw std::invalid_argument("success must differ from takeover, close and open");
    }
  }
  if (takeover_ == close_ || takeover_ == open_) {
    throw std::invalid_argument("takeover must differ from close and open");
  }
}

void GamepadOperator::declare_extra(Declaration& d) const {
  if (success_ >= 0) d.write<OperatorLabel>();
}

void GamepadOperator::prepare(SystemContext& context) const {
  if (context.entities() != 1) {
    throw std::invalid_argument("one person drives one arm: the pipeline needs run.entities: 1");
  }
}

bool GamepadOperator::held(const GamepadReading& r, int control) const {
  if (control >= 0) return r.pressed(control);
  return r.axes[static_cast<std::size_t>(-1 - control)] >= params_.trigger_threshold;
}

void GamepadOperator::run(SystemContext& context, const View& data) const {
  GamepadDevice& device = data.get<GamepadDevice>();
  if (device.source == nullptr) device.source = open_evdev_gamepad(params_.device);
  const GamepadReading r = device.source->read();
  const ArmAction& proposal = data.get<PolicyAction>()[0].action;
  OperatorAction& out = data.get<OperatorAction>()[0];
  if (success_ >= 0) context.write<OperatorLabel>()[0].success_held = r.pressed(success_);
  const bool close = r.pressed(close_);
  const bool open = r.pressed(open_);
  out.takeover = held(r, takeover_) || close || open;
  ArmAction a;
  for (std::size_t i = 0; i < 4 && out.takeover; ++i) {
    if (target_[i] < 0) continue;
    const double v = std::clamp(r.axes[i], -1.0, 1.0);
    if (std::abs(v) <= params_.deadzone) continue;
    // rescaled so that motion starts from zero at the dead zone's edge
    const double s =
        sign_[i] * std::copysign((std::abs(v) - params_.deadzone) / (1.0 - params_.deadzone), v);
    if (target_[i] < 3) {
      a.delta_position[static_cast<std::size_t>(target_[i])] += s * params_.position_scale;
    } else {
      a.delta_rotation[2] += s * params_.rotation_scale;
    }
  }
  a.gripper = close ? 0.0 : (open ? 1.0 : proposal.gripper);
  out.action = a;
}

}  // namespace ohprl
