// @system simulated_operator
// A model of an imperfect person watching the arm. It notices trouble when the unsafe check says
// unsafe or imminent, or when progress stalls for stall_steps steps: in trajectory mode, when
// the expert's remaining move (the reference action's size) has not shrunk by stall_fraction
// (the arm is not getting where the expert would take it) and, with stall_travel, the TCP has
// not travelled that far along the expert's direction either (a target that moves with the arm,
// as behind a pushed ball, keeps the remaining move the same while the arm follows it well)
// and, with stall_progress, the task's object has not come that much closer to where it must go
// (a push off the expert's line that still brings the ball toward the goal is progress, and so
// is a carry that brings the bag toward the bin);
// in safe_region mode, when the TCP has moved less than stall_distance;
// after reaction_delay steps it takes over, for at least min_segment and at most max_segment
// steps, and lets go once min_segment is done, nothing is wrong any more and (trajectory mode)
// the policy's own proposal heads where the expert's does (cosine >= agreement) with a gripper
// command within gripper_agreement of the expert's. Its corrections:
//   trajectory   the task expert's action (ReferenceAction) as a person would give it: moves
//                rounded to `quantum`, with a constant `bias` and Gaussian `noise` (m per step);
//   safe_region  only away from the unsafe region (the paper's SR variant): safe_step straight
//                away from its nearest point, or the simple move that gains most clearance
//                where that one would not; no noise, the policy's gripper command.
#pragma once

#include <string>
#include <vector>

#include "components/arm.h"
#include "components/episode.h"
#include "components/operator.h"
#include "components/safety.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class SimulatedOperator final
    : public TypedSystem<Phase::decide, const SafetyStatus, const PolicyAction, const TcpState,
                         const EpisodeClock, OperatorAction, OperatorState> {
 public:
  struct Params {
    bool on_unsafe = true;
    bool on_imminent = true;
    int stall_steps = 15;
    double stall_distance = 0.01;
    double stall_fraction = 0.1;
    double stall_travel = 0.0;
    double stall_progress = 0.0;
    int reaction_delay = 2;
    int min_segment = 3;
    int max_segment = 15;
    double agreement = 0.7;
    double gripper_agreement = 1.0;
    std::string mode = "trajectory";
    double noise = 0.003;
    std::vector<double> bias = {0.002, -0.002, 0.0};
    double quantum = 0.005;
    double safe_step = 0.02;
    template <class V>
    void visit(V& v) {
      v("on_unsafe", on_unsafe, Spec("take over when the check says unsafe"));
      v("on_imminent", on_imminent, Spec("take over when the check says imminent"));
      v("stall_steps", stall_steps,
        Spec("steps without progress that make it take over; 0: never").min(0));
      v("stall_distance", stall_distance,
        Spec("safe_region: TCP travel that counts as progress, m").above(0));
      v("stall_fraction", stall_fraction,
        Spec("trajectory: shrink of the expert's remaining move that counts as progress")
            .range(0, 1));
      v("stall_travel", stall_travel,
        Spec("trajectory: travel along the expert's direction that also counts as progress, m; "
             "0: only the shrink counts")
            .min(0));
      v("stall_progress", stall_progress,
        Spec("trajectory: shrink of the task's distance to go (the ball to the goal, the bag to "
             "the bin) that also counts as progress, m; 0: not read")
            .min(0));
      v("reaction_delay", reaction_delay, Spec("steps from noticing to taking over").min(0));
      v("min_segment", min_segment, Spec("shortest takeover, steps").min(1));
      v("max_segment", max_segment, Spec("longest takeover, steps").min(1));
      v("agreement", agreement,
        Spec("trajectory: hand back when the policy's move and the expert's have this cosine")
            .range(-1, 1));
      v("gripper_agreement", gripper_agreement,
        Spec("trajectory: hand back only when the policy's gripper command is within this of "
             "the expert's; 1: not compared (where the arbiter holds the gripper)")
            .range(0, 1));
      v("mode", mode, Spec("intervention target").one_of({"trajectory", "safe_region"}));
      v("noise", noise, Spec("trajectory: standard deviation of each move, m").min(0));
      v("bias", bias, Spec("trajectory: constant offset of each move, m").length(3));
      v("quantum", quantum,
        Spec("trajectory: moves rounded to multiples of this, m; 0: none").min(0));
      v("safe_step", safe_step, Spec("safe_region: move away from the unsafe region, m").above(0));
    }
  };
  explicit SimulatedOperator(Params params);
  void run(SystemContext& context, const View& data) const override;

 private:
  void declare_extra(Declaration& d) const override;
  Params params_;
};

}  // namespace ohprl
