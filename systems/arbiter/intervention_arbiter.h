// @system intervention_arbiter
// Picks the executed action: the operator's while it takes over, else the policy's; then
// enforces the hard limits whoever commands: steps no longer than max_position_step and
// max_rotation_step, a TCP target inside the workspace box, a gripper opening in [0, 1]. On a
// takeover step it records a_p (the operator's action as executed) and a_w (the policy's
// proposal at that state, or a uniform sample of the action space while the policy is only a
// prior), and marks the first step of each takeover segment. A command holding a NaN or an
// infinity (a diverged network, a broken device) is never executed: the arm holds still with
// the gripper as it was, the replacement is what the step records, and
// ExecutedAction::non_finite_replaced counts it. A TCP pushed outside the box is brought back
// at most one step at a time: the step limit holds even then.
// A task that needs no turn or no grasp lets the arbiter hold them (HIL-SERL fixes the gripper
// and bounds the orientation per task the same way): orientation "fixed" keeps the tool pointing
// down at yaw 0 whatever is commanded, "yaw" keeps it pointing down but turns it about the
// vertical as commanded (a grasp that must line up with an object), gripper "closed"/"open"
// keeps the fingers so; the held dimensions are not the learner's (ActionScale::learned).
// Gripper "binary" executes the command as fully open or fully closed (above or below 0.5), as
// HIL-SERL's grasping tasks treat the gripper as discrete: a hesitant mean near the middle then
// grips hard instead of holding the object loosely. With a gripper_hold_band, a command inside
// 0.5 +- band/2 keeps the gripper as the last step left it (HIL-SERL's discrete gripper has
// close, stay and open): a sampled policy's noise near the middle no longer lets go of a held
// object; the first step of an episode has no last step and only thresholds.
#pragma once

#include <string>
#include <vector>

#include "components/arm.h"
#include "components/episode.h"
#include "components/operator.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class InterventionArbiter final
    : public TypedSystem<Phase::arbitrate, Created<ActionScale>, Created<WorkspaceBox>,
                         const PolicyAction, const TcpState, const EpisodeClock, ExecutedAction,
                         Intervention> {
 public:
  struct Params {
    double max_position_step = 0.05;
    double max_rotation_step = 0.3;
    std::vector<double> workspace_low = {0.25, -0.35, 0.005};
    std::vector<double> workspace_high = {0.8, 0.35, 0.5};
    bool with_operator = false;
    std::string orientation = "free";
    std::string gripper = "free";
    double gripper_hold_band = 0.0;
    template <class V>
    void visit(V& v) {
      v("max_position_step", max_position_step, Spec("largest TCP move per step, m").above(0));
      v("max_rotation_step", max_rotation_step, Spec("largest TCP turn per step, rad").above(0));
      v("workspace_low", workspace_low, Spec("lower corner of the TCP box, m").length(3));
      v("workspace_high", workspace_high, Spec("upper corner of the TCP box, m").length(3));
      v("operator", with_operator, Spec("an operator may take over (reads OperatorAction)"));
      v("orientation", orientation,
        Spec("free: the command turns the tool; fixed: held pointing down at yaw 0; yaw: held "
             "pointing down, the command turns it about the vertical only")
            .one_of({"free", "fixed", "yaw"}));
      v("gripper", gripper,
        Spec("free: the command opens and closes; binary: fully open above 0.5, else closed; "
             "closed or open: held so")
            .one_of({"free", "binary", "closed", "open"}));
      v("gripper_hold_band", gripper_hold_band,
        Spec("binary only: commands within 0.5 +- band/2 keep the gripper as it was (0: every "
             "command opens or closes; at most 0.99: a band of 1 would hold every command)")
            .range(0, 0.99));
    }
  };
  explicit InterventionArbiter(Params params);
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  void declare_extra(Declaration& d) const override;
  Params params_;
  bool hold_orientation_;  // "fixed" or "yaw": roll and pitch held pointing down
  bool learn_yaw_;         // "yaw": the command's turn about world z is kept
  double held_gripper_;    // the opening held, or -1: the command's
  bool binary_gripper_;    // "binary": the command's opening becomes 0 or 1
};

}  // namespace ohprl
