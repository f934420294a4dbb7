#include "systems/learn/policy_publish.h"

namespace ohprl {

void PolicyPublish::run(SystemContext& /*context*/, const View& data) const {
  const ActorNetwork& actor = data.get<ActorNetwork>();
  PolicySnapshot& snapshot = data.get<PolicySnapshot>();
  snapshot.actor_values = actor.params.values();  // same size after the first: no allocation
  snapshot.version = actor.iterations;
}

}  // namespace ohprl
