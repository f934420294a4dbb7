// @system online_gate_update
// phase:  update (after base_rl_update)
// reads:  LearnerBatch
// writes: LearnerNetworks
// params: none
// Conservative gate regularisation: one gate step on mean beta(s)^2 over the last batch's
// online states, so the gate stays near 0 where no human supervised.
#pragma once

#include "engine/core/system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class OnlineGateUpdate final : public System {
 public:
  using Params = NoParams;
  explicit OnlineGateUpdate(Params) {}
  void declare(Declaration& d) const override;
  void run(SystemContext& context) const override;
};

}  // namespace ohprl
