// @system target_actor_update
// The Polyak-averaged copy of the actor that SiLRI's critic backs up from
// (base_rl_update's backup: target_actor): made equal to the actor, then after every actor step
// target <- (1 - tau) target + tau actor. Schedule it after actor_step.
#pragma once

#include "components/baselines.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

// TargetActor is written and Created: made in prepare() with the actor's layout
class TargetActorUpdate final
    : public TypedSystem<Phase::update, const ActorNetwork, TargetActor, Created<TargetActor>> {
 public:
  struct Params {
    double tau = 0.005;
    template <class V>
    void visit(V& v) {
      v("tau", tau, Spec("Polyak rate (SiLRI: 0.005)").range(0, 1));
    }
  };
  explicit TargetActorUpdate(Params params) : params_(params) {}
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
