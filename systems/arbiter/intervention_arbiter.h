// @system intervention_arbiter
// phase:  arbitrate
// reads:  PolicyAction
// writes: ExecutedAction
// params: max_position_step, max_rotation_step
// Picks the executed action and enforces the hard limits whoever commands: steps no longer than
// max_position_step / max_rotation_step, gripper opening within [0, 1]. (The operator's takeover
// and the preference record join here with the simulated operator; the workspace box is the
// controller's.)
#pragma once

#include "engine/core/system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class InterventionArbiter final : public System {
 public:
  struct Params {
    double max_position_step = 0.05;
    double max_rotation_step = 0.3;
    template <class V>
    void visit(V& v) {
      v("max_position_step", max_position_step, Spec("largest TCP move per step, m").above(0));
      v("max_rotation_step", max_rotation_step, Spec("largest TCP turn per step, rad").above(0));
    }
  };
  explicit InterventionArbiter(Params params) : params_(params) {}
  void declare(Declaration& d) const override;
  void run(SystemContext& context) const override;

 private:
  Params params_;
};

}  // namespace ohprl
