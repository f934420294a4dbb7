// @system spacemouse_operator
// A person at a SpaceMouse, behind the same OperatorAction as the simulated operator. As in
// HIL-SERL, they take over while the puck is deflected past the deadzone or a button is held.
// Each puck axis (spacenavd's x right, y up, z toward the user; rx, ry, rz about them) drives
// the world axis axis_map names: the default suits a person at the table's far end facing the
// arm (where the front camera stands), puck right = world +y, up = +z, toward them = +x. Full
// deflection (full_scale raw units) moves position_scale metres or turns rotation_scale radians
// per step. close_button closes the gripper while held and open_button opens it; otherwise the
// gripper keeps the policy's command. success_button, when set, is the operator's "this is a
// success" key for `ohprl record-rewards --label operator` (HIL-SERL's labelling): held, it
// marks the state as a success and is not a takeover.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "components/arm.h"
#include "components/operator.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"
#include "systems/human/spacemouse_source.h"

namespace ohprl {

// SpaceMouseDevice is written and Created: opened in prepare() (spacenavd through libspnav,
// unless a test put a fake there), read from every tick
class SpaceMouseOperator final
    : public TypedSystem<Phase::decide, SpaceMouseDevice, Created<SpaceMouseDevice>,
                         const PolicyAction, OperatorAction> {
 public:
  struct Params {
    std::vector<std::string> axis_map = {"+y", "+z", "+x", "+y", "+z", "+x"};
    double full_scale = 350.0;
    double deadzone = 0.05;
    double position_scale = 0.05;
    double rotation_scale = 0.3;
    int close_button = 0;
    int open_button = 1;
    int success_button = -1;
    template <class V>
    void visit(V& v) {
      v("axis_map", axis_map,
        Spec("world axis (+x, -y, ...) each puck axis x, y, z, rx, ry, rz drives").length(6));
      v("full_scale", full_scale, Spec("raw reading at full deflection").above(0));
      v("deadzone", deadzone, Spec("fraction of full deflection that reads as rest").range(0, 0.9));
      v("position_scale", position_scale, Spec("TCP move per step at full deflection, m").above(0));
      v("rotation_scale", rotation_scale,
        Spec("TCP turn per step at full deflection, rad").above(0));
      v("close_button", close_button,
        Spec("button that closes the gripper while held").range(0, 31));
      v("open_button", open_button, Spec("button that opens the gripper while held").range(0, 31));
      v("success_button", success_button,
        Spec("button held while the state is a success (reward labels); -1: none").range(-1, 31));
    }
  };
  explicit SpaceMouseOperator(Params params);
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  void declare_extra(Declaration& d) const override;
  Params params_;
  std::array<int, 6> world_axis_{};  // per puck axis: 0..2 (x, y, z)
  std::array<double, 6> sign_{};
};

}  // namespace ohprl
