// @system keyboard_operator
// A person at the keyboard of the viewer window (`--view`), behind the same OperatorAction as the
// simulated and SpaceMouse operators: they take over while any mapped key is held and hand back
// when they let go (HIL-SERL's takeover semantics). Each motion key moves the TCP position_step
// metres or turns it rotation_step radians per step along its world axis; the default keys suit
// a person facing the arm from the front camera's side (up arrow = away from them = world -x,
// right arrow = world +y, w / s = up / down, q / e = turn left / right about z). `hold` takes
// over without moving (the arm stops where it is); close / open close or open the gripper while
// held, otherwise the gripper keeps the policy's command. `success`, when set, is the "this is
// a success" key for `ohprl record-rewards --label operator`: held, it marks the state and is
// not a takeover. Key names: a-z, 0-9, kp_0-kp_9, space, enter, tab, up, down, left, right,
// page_up, page_down, home, end, insert, delete, left_shift, right_shift, left_control, ...
#pragma once

#include <array>
#include <string>

#include "components/arm.h"
#include "components/operator.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"
#include "systems/human/keyboard.h"

namespace ohprl {

class KeyboardOperator final
    : public TypedSystem<Phase::decide, const KeyboardDevice, const PolicyAction, OperatorAction> {
 public:
  struct Params {
    std::string plus_x = "down";
    std::string minus_x = "up";
    std::string plus_y = "right";
    std::string minus_y = "left";
    std::string plus_z = "w";
    std::string minus_z = "s";
    std::string plus_yaw = "q";
    std::string minus_yaw = "e";
    std::string close = "c";
    std::string open = "o";
    std::string hold = "space";
    std::string success;  // empty: none
    double position_step = 0.02;
    double rotation_step = 0.1;
    template <class V>
    void visit(V& v) {
      v("plus_x", plus_x, Spec("key that moves the TCP toward world +x"));
      v("minus_x", minus_x, Spec("key that moves the TCP toward world -x"));
      v("plus_y", plus_y, Spec("key that moves the TCP toward world +y"));
      v("minus_y", minus_y, Spec("key that moves the TCP toward world -y"));
      v("plus_z", plus_z, Spec("key that raises the TCP"));
      v("minus_z", minus_z, Spec("key that lowers the TCP"));
      v("plus_yaw", plus_yaw, Spec("key that turns the TCP counter-clockwise about world z"));
      v("minus_yaw", minus_yaw, Spec("key that turns the TCP clockwise about world z"));
      v("close", close, Spec("key that closes the gripper while held"));
      v("open", open, Spec("key that opens the gripper while held"));
      v("hold", hold, Spec("key that takes over without moving (the arm stops)"));
      v("success", success,
        Spec("key held while the state is a success (reward labels); empty: none"));
      v("position_step", position_step, Spec("TCP move per step while a key is held, m").above(0));
      v("rotation_step", rotation_step,
        Spec("TCP turn per step while a key is held, rad").above(0));
    }
  };
  explicit KeyboardOperator(Params params);
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  void declare_extra(Declaration& d) const override;
  enum Binding {
    kPlusX,
    kMinusX,
    kPlusY,
    kMinusY,
    kPlusZ,
    kMinusZ,
    kPlusYaw,
    kMinusYaw,
    kClose,
    kOpen,
    kHold,
    kBindings
  };
  Params params_;
  std::array<int, kBindings> code_{};  // GLFW key number of each binding
  int success_code_ = -1;
};

}  // namespace ohprl
