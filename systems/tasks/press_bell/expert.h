// @system press_bell_expert
// The scripted expert, from privileged simulator state: with the gripper closed into a flat
// pusher, go above the button at hover_height, and only once aligned within align_tolerance,
// descend to press_depth below the button's top. Its action is the source of demonstrations and
// of the simulated operator's corrections. As the operator's reference it also gives the task's
// plausible wrong correction (ReferenceAction::wrong): the same approach aimed at the bell's
// near rim, wrong_offset from the button toward where the hand comes from, and pressed
// wrong_depth below the button's top into the dome, as a person misjudging depth over a small
// target does: the bell does not ring, and a hard press tips or shifts it.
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
    double wrong_offset = 0.035;
    double wrong_depth = 0.044;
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
      v("wrong_offset", wrong_offset,
        Spec("reference: the wrong correction's aim, this far from the button toward the hand "
             "(the dome's rim at 0.042), m")
            .above(0));
      v("wrong_depth", wrong_depth,
        Spec("reference: how far below the button's top the wrong press aims (the dome's surface "
             "at the rim is 0.032 below it), m")
            .above(0));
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
  /// The wrong correction: the same approach and press aimed at the near rim.
  [[nodiscard]] static ArmAction act_wrong(const Params& params, const mjData* data,
                                           const task::BellIndex& bell, const TcpState& tcp);

 private:
  void declare_extra(Declaration& d) const override;
  Params params_;
};

}  // namespace ohprl
