// @system lagrangian_actor_update
// SiLRI's actor: the gradient of mean over the last batch (online and D_p states alike) of
// (-min_i Q_i(s, mu(s)) + lambda(s) ||mu_E(s) - mu(s)||) / (1 + lambda(s)) into ActorGradient,
// mu(s) the actor's deterministic mean tanh(mu), lambda and pi_E's mean held fixed: the policy
// climbs the critic where pi_E's constraint is loose and stays near pi_E where it binds.
#pragma once

#include "components/baselines.h"
#include "components/replay.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class LagrangianActorUpdate final
    : public TypedSystem<Phase::update, const LearnerBatch, const ActorNetwork,
                         const CriticNetworks, const ImitationPolicy, Multiplier, ActorGradient> {
 public:
  using Params = NoParams;
  explicit LagrangianActorUpdate(Params) {}
  void run(SystemContext& context, const View& data) const override;
};

}  // namespace ohprl
