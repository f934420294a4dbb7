// @system actor_step
// Applies the learner iteration's ActorGradient (every term the update modules added) to the
// actor in one Adam step, clears it, and counts the iteration. A kept sample (base_rl_update's
// term with the guided term's added) is differentiated here first, in one backward; Adam
// refuses a non-finite sum (counted in ActorGradient::skipped). The schedule orders it after
// every system that writes ActorGradient or reads the actor, so they all see the actor as it
// was at the start of the iteration.
#pragma once

#include "components/learner.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class ActorStep final : public TypedSystem<Phase::update, ActorNetwork, ActorGradient> {
 public:
  using Params = NoParams;
  explicit ActorStep(Params) {}
  void run(SystemContext& context, const View& data) const override;
};

}  // namespace ohprl
