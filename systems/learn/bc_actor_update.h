// @system bc_actor_update
// HG-DAgger's learner: behaviour cloning of the preferred action a_p on the last batch's D_p
// rows (demonstrations and interventions; the sampler draws D_p alone with online_fraction 0):
// the gradient of mean ||tanh(mu(s)) - a_p||^2 into ActorGradient, for actor_step. No critic,
// no gate; D_online is never read (HACO's HG-DAgger trains the mean by MSE the same way).
#pragma once

#include "components/learner.h"
#include "components/replay.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class BcActorUpdate final
    : public TypedSystem<Phase::update, const LearnerBatch, const ActorNetwork, ActorGradient> {
 public:
  using Params = NoParams;
  explicit BcActorUpdate(Params) {}
  void run(SystemContext& context, const View& data) const override;
};

}  // namespace ohprl
