// @system preference_gate_update
// One gate step on mean (beta(s) - sigma(Q(s, a_p) - Q(s, a~_w)))^2 over the last batch's
// preference states, a~_w ~ pi(.|s) freshly sampled: the gate learns where the operator's action
// is worth more than the policy's own. It reads the critics after base_rl_update's steps.
#pragma once

#include "components/learner.h"
#include "components/replay.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class PreferenceGateUpdate final
    : public TypedSystem<Phase::update, const LearnerBatch, const ActorNetwork,
                         const CriticNetworks, GateNetwork> {
 public:
  using Params = NoParams;
  explicit PreferenceGateUpdate(Params) {}
  void run(SystemContext& context, const View& data) const override;
};

}  // namespace ohprl
