// @system policy_publish
// phase:  publish
// reads:  LearnerNetworks
// writes: PolicySnapshot
// params: none (how often: the entry's period)
// Copies the actor's parameters into the snapshot the acting pipeline reads: one copy of one
// flat buffer. Give the entry a period to publish every N learner iterations.
#pragma once

#include "engine/core/system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class PolicyPublish final : public System {
 public:
  using Params = NoParams;
  explicit PolicyPublish(Params) {}
  void declare(Declaration& d) const override;
  void run(SystemContext& context) const override;
};

}  // namespace ohprl
