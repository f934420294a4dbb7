// @system cartesian_impedance
// Turns a 6-D delta pose into the impedance set-point, as HIL-SERL's Franka environment does:
// target = current TCP pose + delta, the delta clipped to a maximum step and the target to the
// workspace box. Gripper opening 0..1 becomes the gripper servo's 0..255 command.
#pragma once

#include <array>
#include <vector>

#include "components/arm.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class CartesianImpedance final
    : public TypedSystem<Phase::act, const ExecutedAction, const TcpState, ImpedanceTarget,
                         Created<ImpedanceGains>> {
 public:
  struct Params {
    double kp_position = 200.0;
    double kp_rotation = 200.0;
    double damping_ratio = 1.0;
    double null_kp = 0.5;
    std::vector<double> posture = {kHomePosture.begin(), kHomePosture.end()};
    double torque_scale = 1.0;
    std::vector<double> workspace_low = {0.25, -0.35, 0.005};
    std::vector<double> workspace_high = {0.8, 0.35, 0.5};
    double max_position_step = 0.05;
    double max_rotation_step = 0.3;
    template <class V>
    void visit(V& v) {
      v("kp_position", kp_position, Spec("translational stiffness, 1/s^2").above(0));
      v("kp_rotation", kp_rotation, Spec("rotational stiffness, 1/s^2").above(0));
      v("damping_ratio", damping_ratio, Spec("of both, 1 is critical").above(0));
      v("null_kp", null_kp,
        Spec("posture stiffness in the nullspace, N m/rad (joint torque, not mass-scaled)").min(0));
      v("posture", posture, Spec("nullspace posture, rad").length(7));
      v("torque_scale", torque_scale, Spec("fraction of the joint torque limits").above(0).max(1));
      v("workspace_low", workspace_low, Spec("lower corner of the TCP box, m").length(3));
      v("workspace_high", workspace_high, Spec("upper corner of the TCP box, m").length(3));
      v("max_position_step", max_position_step, Spec("largest TCP move per step, m").above(0));
      v("max_rotation_step", max_rotation_step, Spec("largest TCP turn per step, rad").above(0));
    }
  };
  explicit CartesianImpedance(Params params);
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
