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
// A person's imperfections beyond those (../shared/notes/operator-models.md; each idle at its
// default, so a pipeline without them runs as before, draw for draw):
//   reaction_median_s  the delay from noticing to taking over drawn per trouble from a
//                      log-normal (median, reaction_log_sd) instead of the fixed reaction_delay
//   miss_prob          a trouble event goes unnoticed (while it lasts; a stall is a new event
//                      every stall_steps), more often as the session goes on (fatigue_per_hour)
//   patience_steps     a stall tolerated this many more steps before it is noticed (danger,
//                      the unsafe check's verdicts, is not)
//   correction_gain    the correction's move scaled (under- and over-correction)
//   noise_cv           move noise proportional to the move's size, beside the fixed `noise`
//   perception_lag     the correction is the expert's of this many steps ago (where the arm was)
//   wrong_prob         a segment follows the task's plausible wrong strategy
//                      (ReferenceAction::wrong) instead of the expert's
//   unneeded_prob      an episode gets one takeover while nothing is wrong, within its first
//                      unneeded_within steps, for min_segment steps of the operator's own move
// Every segment says what kind of correction it gives (OperatorAction::kind): wrong, unneeded,
// late (begun more than late_after_s after its trouble began), else clean. With `drive` it
// takes over every step (segments of max_segment steps, each drawn as above): the operator
// alone, whose success is the operator's own quality. It sees nothing a person at the robot
// could not: the arm, the task's objects, what is in its own past.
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
    double reaction_median_s = 0.0;
    double reaction_log_sd = 0.35;
    double miss_prob = 0.0;
    double fatigue_per_hour = 0.0;
    int patience_steps = 0;
    double correction_gain = 1.0;
    double noise_cv = 0.0;
    int perception_lag = 0;
    double wrong_prob = 0.0;
    double unneeded_prob = 0.0;
    int unneeded_within = 50;
    double late_after_s = 0.0;
    bool drive = false;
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
      v("reaction_median_s", reaction_median_s,
        Spec("median of the log-normal reaction time drawn per trouble, s; 0: reaction_delay "
             "steps every time")
            .range(0, 10));
      v("reaction_log_sd", reaction_log_sd,
        Spec("log-sd of the reaction time (log-normal; 0.35 in the notes)").range(0, 2));
      v("miss_prob", miss_prob, Spec("probability a trouble event goes unnoticed").range(0, 1));
      v("fatigue_per_hour", fatigue_per_hour,
        Spec("rise of miss_prob per hour of the session (ticks x control_dt)").range(0, 10));
      v("patience_steps", patience_steps,
        Spec("steps a stall is tolerated after stall_steps before it is noticed (danger is "
             "not tolerated)")
            .range(0, 1000));
      v("correction_gain", correction_gain,
        Spec("trajectory: the correction's move scaled by this (1: as the expert's)").range(0, 5));
      v("noise_cv", noise_cv,
        Spec("trajectory: noise standard deviation per metre of move, beside `noise`").range(0, 5));
      v("perception_lag", perception_lag,
        Spec("trajectory: the correction is the expert's of this many steps ago")
            .range(0, OperatorState::kLagHistory - 1));
      v("wrong_prob", wrong_prob,
        Spec("trajectory: probability a segment follows the task's wrong strategy").range(0, 1));
      v("unneeded_prob", unneeded_prob,
        Spec("probability an episode gets one takeover while nothing is wrong").range(0, 1));
      v("unneeded_within", unneeded_within,
        Spec("the unneeded takeover's step is drawn from an episode's first this many")
            .range(1, 100000));
      v("late_after_s", late_after_s,
        Spec("a segment begun longer than this after its trouble began is `late`, s; 0: none is")
            .min(0));
      v("drive", drive, Spec("take over every step (the operator alone: its own success rate)"));
    }
  };
  explicit SimulatedOperator(Params params);
  void run(SystemContext& context, const View& data) const override;

 private:
  void declare_extra(Declaration& d) const override;
  // seconds are read from the scene's control period only where a knob is in seconds
  [[nodiscard]] bool needs_clock() const;
  Params params_;
};

}  // namespace ohprl
