// @system unsafe_check
// Predicts where the proposed action takes the gripper, repeating it for `horizon` control steps
// (the motion the arm would make if nobody intervened, limited as the arbiter limits it: a step
// no longer than its largest, a TCP inside its workspace box), and tests the swept volume
// against the unsafe region: the gripper is a chain of spheres, `gripper_radii` at
// `gripper_points` (distances from the TCP back along the hand's approach axis: the fingertips,
// then the wider hand), swept along each step's segment by sphere tracing. unsafe: the gripper
// is in the region now or the next step enters it; imminent: a later step within the horizon
// does; clearance: from the spheres to the region.
#pragma once

#include <vector>

#include "components/arm.h"
#include "components/operator.h"
#include "components/safety.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class UnsafeCheck final
    : public TypedSystem<Phase::decide, const PolicyAction, const TcpState, const WorkspaceMaps,
                         const ActionScale, const WorkspaceBox, SafetyStatus> {
 public:
  struct Params {
    std::vector<double> gripper_points = {0.0, 0.04, 0.08};
    std::vector<double> gripper_radii = {0.015, 0.03, 0.04};
    int horizon = 3;
    double max_clearance = 0.2;
    template <class V>
    void visit(V& v) {
      v("gripper_points", gripper_points,
        Spec("sphere centres behind the TCP along the hand axis, m").required());
      v("gripper_radii", gripper_radii, Spec("sphere radii, one per point, m").required());
      v("horizon", horizon, Spec("control steps the proposed motion is followed").range(1, 100));
      v("max_clearance", max_clearance, Spec("clearances beyond this read as this, m").above(0));
    }
  };
  explicit UnsafeCheck(Params params);
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
