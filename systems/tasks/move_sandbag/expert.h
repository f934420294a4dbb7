// @system move_sandbag_expert
// The scripted expert, from privileged simulator state: above the bag with the fingers across
// it, down to grasp_height, close, lift, carry over the bin, lower to place_height, open, rise.
// Each step's stage is read from the scene (is the bag held, where are the arm, the bag and the
// bin), so it is right whoever drove the arm before, as the simulated operator's reference must
// be: a held bag is never told to open outside the bin. ExpertMemory keeps only what the scene
// cannot show: how long the fingers have been closing or opening, and a grip that missed.
// As the operator's reference it also gives the task's plausible wrong correction
// (ReferenceAction::wrong), each on its own memory: a loose bag is grasped wrong_grasp_offset
// beside it (across the fingers, where they close on the table), a held one is released
// wrong_release_short short of the bin, toward where it came from (a person misjudging depth
// from the side).
// With strategies > 1 each episode follows one of up to three valid strategies, drawn at its
// start (a person grasps and places a little differently each time): the grasp at the bag's
// middle and the release over the bin's centre, or the grasp strategy_grasp_shift toward one
// end of the bag with the release strategy_place_shift toward one side of the bin, or the
// other end and side.
#pragma once

#include <string>

#include <cstdint>

#include "components/arm.h"
#include "components/episode.h"
#include "components/sim.h"
#include "components/task.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"
#include "systems/tasks/move_sandbag/scene.h"

namespace ohprl {

class MoveSandbagExpert final
    : public TypedSystem<Phase::decide, const MujocoScene, const SimState, const TcpState,
                         const EpisodeClock, ExpertMemory> {
 public:
  struct Params {
    double travel_height = 0.16;
    double grasp_height = 0.028;
    double place_height = 0.1;
    std::int64_t close_steps = 5;
    std::int64_t release_steps = 4;
    double tolerance = 0.008;
    double gain = 0.6;
    double wrong_grasp_offset = 0.045;
    double wrong_release_short = 0.12;
    std::int64_t strategies = 1;
    double strategy_grasp_shift = 0.025;
    double strategy_place_shift = 0.04;
    std::string output = "policy";
    template <class V>
    void visit(V& v) {
      v("travel_height", travel_height, Spec("TCP height while carrying, m").above(0.08));
      v("grasp_height", grasp_height, Spec("TCP height at the grasp, m").above(0));
      v("place_height", place_height, Spec("TCP height at the release, m").above(0.05));
      v("close_steps", close_steps, Spec("steps to wait while the fingers close").min(1));
      v("release_steps", release_steps, Spec("steps to wait while they open").min(1));
      v("tolerance", tolerance, Spec("position error that counts as arrived, m").above(0));
      v("gain", gain, Spec("fraction of the remaining error moved per step").range(0.05, 1));
      v("wrong_grasp_offset", wrong_grasp_offset,
        Spec("reference: the wrong correction grasps this far beside the bag, m").above(0));
      v("wrong_release_short", wrong_release_short,
        Spec("reference: the wrong correction releases this far short of the bin, m").above(0));
      v("strategies", strategies,
        Spec("valid strategies, one drawn per episode (1: the middle of the bag and the bin)")
            .range(1, 3));
      v("strategy_grasp_shift", strategy_grasp_shift,
        Spec("strategies 2 and 3 grasp this far toward one end of the bag, m").range(0, 0.04));
      v("strategy_place_shift", strategy_place_shift,
        Spec("and release this far toward one side of the bin, m").range(0, 0.06));
      v("output", output,
        Spec("policy: the pipeline's PolicyAction; reference: ReferenceAction, "
             "the simulated operator's corrections")
            .one_of({"policy", "reference"}));
    }
  };
  enum Stage : int { approach, descend, close, lift, carry, lower, release, rise, regrasp };

  explicit MoveSandbagExpert(Params params) : params_(params) {}
  void run(SystemContext& context, const View& data) const override;

  /// The stage for this step, from the scene and the stage of the step before.
  [[nodiscard]] static Stage stage_now(const Params& params, const mjtNum* bag_at,
                                       const mjtNum* bin, bool held, bool bag_over_bin,
                                       const TcpState& tcp, const ExpertMemory& memory);

  /// One step: the action, and `memory` advanced.
  [[nodiscard]] static ArmAction act(const Params& params, const mjModel* model, const mjData* data,
                                     const task::SandbagIndex& bag, const TcpState& tcp,
                                     ExpertMemory& memory);
  /// The wrong correction, on its own memory: a grasp beside the bag, a release short of the bin.
  [[nodiscard]] static ArmAction act_wrong(const Params& params, const mjModel* model,
                                           const mjData* data, const task::SandbagIndex& bag,
                                           const TcpState& tcp, ExpertMemory& memory);

 private:
  void declare_extra(Declaration& d) const override;
  Params params_;
};

}  // namespace ohprl
