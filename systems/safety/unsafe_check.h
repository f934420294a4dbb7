// @system unsafe_check
// phase:  decide (after the policy)
// reads:  PolicyAction, TcpState, WorkspaceMaps
// writes: SafetyStatus
// params: gripper_points, gripper_radii, horizon, max_clearance, max_position_step,
//         workspace_low, workspace_high
// Predicts where the proposed action takes the gripper, repeating it for `horizon` control steps
// (the motion the arm would make if nobody intervened; a step longer than the arbiter's
// max_position_step is shortened to it, as the arbiter will, and the TCP stays in the
// controller's workspace box), and tests the swept volume against the
// unsafe region: the gripper is a chain of spheres, `gripper_radii` at `gripper_points`
// (distances from the TCP back along the hand's approach axis: the fingertips, then the
// wider hand), swept along each step's segment
// by sphere tracing. unsafe: the gripper is in the region now or the next step enters it;
// imminent: a later step within the horizon does; clearance: from the spheres to the region.
#pragma once

#include <vector>

#include "engine/core/system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class UnsafeCheck final : public System {
 public:
  struct Params {
    std::vector<double> gripper_points = {0.0, 0.04, 0.08};
    std::vector<double> gripper_radii = {0.015, 0.03, 0.04};
    int horizon = 3;
    double max_clearance = 0.2;
    double max_position_step = 0.05;
    std::vector<double> workspace_low = {0.25, -0.35, 0.005};
    std::vector<double> workspace_high = {0.8, 0.35, 0.5};
    template <class V>
    void visit(V& v) {
      v("gripper_points", gripper_points,
        Spec("sphere centres behind the TCP along the hand axis, m").required());
      v("gripper_radii", gripper_radii, Spec("sphere radii, one per point, m").required());
      v("horizon", horizon, Spec("control steps the proposed motion is followed").range(1, 100));
      v("max_clearance", max_clearance, Spec("clearances beyond this read as this, m").above(0));
      v("max_position_step", max_position_step,
        Spec("the arbiter's largest TCP move per step, m").above(0));
      v("workspace_low", workspace_low, Spec("the controller's TCP box, lower corner, m").length(3));
      v("workspace_high", workspace_high, Spec("the controller's TCP box, upper corner, m").length(3));
    }
  };
  explicit UnsafeCheck(Params params);
  void declare(Declaration& d) const override;
  void run(SystemContext& context) const override;

 private:
  Params params_;
};

}  // namespace ohprl
