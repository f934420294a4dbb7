// @system cost_actor_update
// HACO's cost term of the actor's loss: the gradient of mean min_j Qc_j(s, a~) over the last
// batch (a~ ~ pi(.|s) reparameterised), added to ActorGradient beside base_rl_update's term, so
// the policy moves away from what a person took over for.
#pragma once

#include "components/baselines.h"
#include "components/replay.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class CostActorUpdate final
    : public TypedSystem<Phase::update, const LearnerBatch, const ActorNetwork, const CostCritic,
                         ActorGradient> {
 public:
  using Params = NoParams;
  explicit CostActorUpdate(Params) {}
  void run(SystemContext& context, const View& data) const override;
};

}  // namespace ohprl
