// @system online_gate_update
// Conservative gate regularisation: one gate step on mean beta(s)^2 over the last batch's
// online states, so the gate stays near 0 where no human supervised. It touches neither the
// critics nor the actor, so it may run beside base_rl_update.
#pragma once

#include "components/learner.h"
#include "components/replay.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class OnlineGateUpdate final : public TypedSystem<Phase::update, const LearnerBatch, GateNetwork> {
 public:
  using Params = NoParams;
  explicit OnlineGateUpdate(Params) {}
  void run(SystemContext& context, const View& data) const override;
};

}  // namespace ohprl
