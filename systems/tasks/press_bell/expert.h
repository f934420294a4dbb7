// @system press_bell_expert
// The scripted expert, from privileged simulator state: with the gripper closed into a flat
// pusher, go above the button at hover_height, and only once aligned within align_tolerance,
// descend to press_depth below the button's top. Its action is the source of demonstrations and
// of the simulated operator's corrections.
#pragma once

#include <string>

#include "components/arm.h"
#include "components/sim.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"
#include "systems/tasks/press_bell/scene.h"

namespace ohprl {

class PressBellExpert final
    : public TypedSystem<Phase::decide, const MujocoScene, const SimState, const TcpState> {
 public:
  struct Params {
    double hover_height = 0.16;
    double press_depth = 0.012;
    double align_tolerance = 0.006;
    double gain = 0.6;
    double action_noise = 0.0;
    std::string output = "policy";
    template <class V>
    void visit(V& v) {
      v("hover_height", hover_height, Spec("TCP height while moving over, m").above(0.1));
      v("press_depth", press_depth, Spec("how far below the button's top to aim, m").above(0));
      v("align_tolerance", align_tolerance,
        Spec("horizontal error allowed before descending, m").above(0));
      v("gain", gain, Spec("fraction of the remaining error moved per step").range(0.05, 1));
      v("action_noise", action_noise,
        Spec("std of Gaussian noise added to each step's move, m: an imperfect demonstrator, "
             "whose near misses are the negatives a reward classifier must learn")
            .min(0));
      v("output", output,
        Spec("policy: the pipeline's PolicyAction; reference: ReferenceAction, "
             "the simulated operator's corrections")
            .one_of({"policy", "reference"}));
    }
  };
  explicit PressBellExpert(Params params) : params_(params) {}
  void run(SystemContext& context, const View& data) const override;

  /// The expert's action for one entity (shared with the simulated operator).
  [[nodiscard]] static ArmAction act(const Params& params, const mjData* data,
                                     const task::BellIndex& bell, const TcpState& tcp);

 private:
  void declare_extra(Declaration& d) const override;
  Params params_;
};

}  // namespace ohprl
