// @system gamepad_operator
// A person with a gamepad, behind the same OperatorAction as the other operators: they take over
// while the `takeover` control is held (by default the right trigger pulled past
// trigger_threshold) and hand back when they let go. While taking over, each stick axis past
// the dead zone drives the world motion axis_map gives it (left_x, left_y, right_x, right_y: one
// of +x -x +y -y +z -z +yaw -yaw or none), full deflection moving position_scale metres or
// turning rotation_scale radians per step; the default suits a person facing the arm from the
// front camera's side (left stick: move in the table's plane, right stick up / down: raise /
// lower, right stick sideways: turn). close / open buttons close or open the gripper while held
// (and take over); success, when set, is the "this is a success" button for reward labels.
// The pad is read through Linux evdev (evdev_gamepad.h): `device: auto` takes the first one,
// opened at the first step (unless a test put a fake in GamepadDevice).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "components/arm.h"
#include "components/operator.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"
#include "systems/human/gamepad.h"

namespace ohprl {

class GamepadOperator final
    : public TypedSystem<Phase::decide, GamepadDevice, const PolicyAction, OperatorAction> {
 public:
  struct Params {
    std::string device = "auto";
    std::vector<std::string> axis_map = {"+y", "+x", "-yaw", "-z"};
    double deadzone = 0.1;
    double position_scale = 0.03;
    double rotation_scale = 0.15;
    std::string takeover = "right_trigger";
    double trigger_threshold = 0.5;
    std::string close = "south";
    std::string open = "east";
    std::string success;
    template <class V>
    void visit(V& v) {
      v("device", device, Spec("evdev device file, or auto: the first gamepad found"));
      v("axis_map", axis_map,
        Spec("motion (+x -x +y -y +z -z +yaw -yaw none) of left_x, left_y, right_x, right_y; "
             "stick y reads positive toward the user")
            .length(4));
      v("deadzone", deadzone, Spec("stick deflection that reads as rest").range(0, 0.9));
      v("position_scale", position_scale, Spec("TCP move per step at full deflection, m").above(0));
      v("rotation_scale", rotation_scale,
        Spec("TCP turn per step at full deflection, rad").above(0));
      v("takeover", takeover,
        Spec("control held to take over: a trigger (left_trigger, right_trigger) or a button"));
      v("trigger_threshold", trigger_threshold,
        Spec("how far a trigger is pulled to count as held").range(0.05, 1));
      v("close", close, Spec("button that closes the gripper while held"));
      v("open", open, Spec("button that opens the gripper while held"));
      v("success", success,
        Spec("button held while the state is a success (reward labels); empty: none"));
    }
  };
  explicit GamepadOperator(Params params);
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  void declare_extra(Declaration& d) const override;
  [[nodiscard]] bool held(const GamepadReading& r, int control) const;
  Params params_;
  std::array<int, 4> target_{};  // per stick axis: 0..2 move x..z, 3 yaw, -1 none
  std::array<double, 4> sign_{};
  int takeover_ = 0;  // >= 0: a button; -1 - axis: a trigger
  int close_ = 0;
  int open_ = 0;
  int success_ = -1;
};

}  // namespace ohprl
