#include "systems/human/keyboard_operator.h"

#include <stdexcept>

#include "engine/core/errors.h"
#include "engine/core/system_context.h"

namespace ohprl {

KeyboardOperator::KeyboardOperator(Params params) : params_(std::move(params)) {
  const std::array<std::pair<const char*, const std::string*>, kBindings> bindings = {{
      {"plus_x", &params_.plus_x},
      {"minus_x", &params_.minus_x},
      {"plus_y", &params_.plus_y},
      {"minus_y", &params_.minus_y},
      {"plus_z", &params_.plus_z},
      {"minus_z", &params_.minus_z},
      {"plus_yaw", &params_.plus_yaw},
      {"minus_yaw", &params_.minus_yaw},
      {"close", &params_.close},
      {"open", &params_.open},
      {"hold", &params_.hold},
  }};
  const auto code_of = [](const char* field, const std::string& name) {
    const int code = key_code(name);
    if (code < 0) {
      throw std::invalid_argument(std::string(field) + " is '" + name +
                                  "', which names no key (a-z, 0-9, kp_0-kp_9, space, enter, up, "
                                  "down, left, right, page_up, left_shift, ...)");
    }
    return code;
  };
  for (std::size_t i = 0; i < bindings.size(); ++i) {
    code_[i] = code_of(bindings[i].first, *bindings[i].second);
    for (std::size_t j = 0; j < i; ++j) {
      if (code_[j] == code_[i]) {
        throw std::invalid_argument(std::string(bindings[j].first) + " and " + bindings[i].first +
                                    " are both '" + *bindings[i].second +
                                    "': give each its own key");
      }
    }
  }
  if (!params_.success.empty()) {
    success_code_ = code_of("success", params_.success);
    for (std::size_t i = 0; i < bindings.size(); ++i) {
      if (code_[i] == success_code_) {
        throw std::invalid_argument("success and " + std::string(bindings[i].first) +
                                    " are both '" + params_.success + "'");
      }
    }
  }
}

void KeyboardOperator::declare_extra(Declaration& d) const {
  if (success_code_ >= 0) d.write<OperatorLabel>();
}

void KeyboardOperator::prepare(SystemContext& context) const {
  if (context.entities() != 1) {
    throw std::invalid_argument("one person drives one arm: the pipeline needs run.entities: 1");
  }
}

void KeyboardOperator::run(SystemContext& context, const View& data) const {
  const KeyboardDevice& device = data.get<KeyboardDevice>();
  if (device.source == nullptr) {
    throw RuntimeError(
        "keyboard_operator reads the keys pressed in the viewer window: run with "
        "--view");
  }
  const KeyboardReading keys = device.source->read();
  const ArmAction& proposal = data.get<PolicyAction>()[0].action;
  OperatorAction& out = data.get<OperatorAction>()[0];
  ArmAction a;
  bool any = false;
  const auto axis = [&](Binding plus, Binding minus, double step, double& value) {
    const bool p = keys.down(code_[plus]);
    const bool m = keys.down(code_[minus]);
    any = any || p || m;
    value = (p ? step : 0.0) - (m ? step : 0.0);  // both held: they cancel
  };
  axis(kPlusX, kMinusX, params_.position_step, a.delta_position[0]);
  axis(kPlusY, kMinusY, params_.position_step, a.delta_position[1]);
  axis(kPlusZ, kMinusZ, params_.position_step, a.delta_position[2]);
  axis(kPlusYaw, kMinusYaw, params_.rotation_step, a.delta_rotation[2]);
  const bool close = keys.down(code_[kClose]);
  const bool open = keys.down(code_[kOpen]);
  a.gripper = close ? 0.0 : (open ? 1.0 : proposal.gripper);
  if (success_code_ >= 0) context.write<OperatorLabel>()[0].success_held = keys.down(success_code_);
  out.takeover = any || close || open || keys.down(code_[kHold]);
  out.action = a;
}

}  // namespace ohprl
