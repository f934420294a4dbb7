// @system preference_gate_update
// One gate step on mean (beta(s) - sigma(Q(s, a_p) - Q(s, a~_w)))^2 over the last batch's
// preference states, a~_w ~ pi(.|s) sampled this iteration: the gate learns where the operator's
// action is worth more than the policy's own. It reads the critics after base_rl_update's steps.
// When base_rl_update kept its actor sample on this batch (ActorGradient::kept) and the critics
// have not stepped since, a~_w is that sample and Q(s, a~_w) the value base computed for it:
// neither network runs again on a~_w. `target: constant` regresses the gate to constant_target
// instead (the Off-target ablation: 0.5, whatever the critics say).
#pragma once

#include <string>

#include "components/learner.h"
#include "components/replay.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class PreferenceGateUpdate final
    : public TypedSystem<Phase::update, const LearnerBatch, const ActorNetwork,
                         const CriticNetworks, const ActorGradient, GateNetwork> {
 public:
  struct Params {
    std::string target = "advantage";
    double constant_target = 0.5;
    template <class V>
    void visit(V& v) {
      v("target", target,
        Spec("the gate's target on preference states: sigma of the advantage (the paper's), or "
             "constant_target (Off-target ablation)")
            .one_of({"advantage", "constant"}));
      v("constant_target", constant_target, Spec("the constant target").range(0, 1));
    }
  };
  explicit PreferenceGateUpdate(Params params) : params_(std::move(params)) {}
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
