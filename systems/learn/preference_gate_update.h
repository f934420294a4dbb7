// @system preference_gate_update
// phase:  update (after online_gate_update)
// reads:  LearnerBatch
// writes: LearnerNetworks
// params: none
// One gate step toward sigma(Q(s, a_p) - Q(s, a~_w)) on the last batch's preference states, with
// a~_w freshly sampled from the current policy and Q the critic ensemble's mean; the target
// carries no gradient into the critic or the actor.
#pragma once

#include "engine/core/system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class PreferenceGateUpdate final : public System {
 public:
  using Params = NoParams;
  explicit PreferenceGateUpdate(Params) {}
  void declare(Declaration& d) const override;
  void run(SystemContext& context) const override;
};

}  // namespace ohprl
