#include "systems/learn/policy_publish.h"

#include "components/learner.h"
#include "engine/core/system_context.h"

namespace ohprl {

void PolicyPublish::declare(Declaration& d) const {
  d.in_phase(Phase::publish).read<LearnerNetworks>().write<PolicySnapshot>();
}

void PolicyPublish::run(SystemContext& context) const {
  const LearnerNetworks& net = context.read<LearnerNetworks>();
  PolicySnapshot& snapshot = context.write<PolicySnapshot>();
  snapshot.actor_values = net.actor_params.values();  // same size after the first: no allocation
  snapshot.version = net.iterations;
}

}  // namespace ohprl
