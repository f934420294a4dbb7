// @system policy_publish
// Copies the actor's parameters into PolicySnapshot, versioned by the learner's iterations: the
// only learner data the acting side reads (give it a period to publish every N iterations).
#pragma once

#include "components/learner.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class PolicyPublish final : public TypedSystem<Phase::publish, const ActorNetwork, PolicySnapshot> {
 public:
  using Params = NoParams;
  explicit PolicyPublish(Params) {}
  void run(SystemContext& context, const View& data) const override;
};

}  // namespace ohprl
