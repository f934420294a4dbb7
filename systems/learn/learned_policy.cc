#include "systems/learn/learned_policy.h"

#include "components/arm.h"
#include "components/learner.h"
#include "components/operator.h"

#include <stdexcept>
#include <string>

#include "engine/core/errors.h"
#include "engine/core/system_context.h"

namespace ohprl {

void LearnedPolicy::prepare(SystemContext& context) const {
  const PolicySnapshot& snapshot = context.read<PolicySnapshot>();
  const int learned = context.read<ActionScale>().learned_size();
  if (snapshot.config.action_size != learned) {
    throw std::invalid_argument("the learner's actor has " +
                                std::to_string(snapshot.config.action_size) +
                                " outputs, the arbiter leaves " + std::to_string(learned) +
                                " action dimensions to the policy (learner_setup.action_size 0 "
                                "takes the arbiter's)");
  }
  ActingPolicy& acting = context.emplace<ActingPolicy>(snapshot.config);
  acting.params.values() = snapshot.actor_values;  // the initial network, as HIL-SERL acts
}

void LearnedPolicy::run(SystemContext& context, const View& data) const {
  ActingPolicy& acting = data.get<ActingPolicy>();
  const PolicySnapshot& snapshot = data.get<PolicySnapshot>();
  if (snapshot.version != acting.version && snapshot.version > 0) {
    if (snapshot.actor_values.size() != acting.params.size()) {
      throw RuntimeError("the published policy has " +
                         std::to_string(snapshot.actor_values.size()) +
                         " parameters, the acting actor " + std::to_string(acting.params.size()));
    }
    acting.params.values() = snapshot.actor_values;
    acting.version = snapshot.version;
  }
  const ActionScale& scale = data.get<ActionScale>();
  const auto observations = data.get<Observation>();
  const auto actions = data.get<PolicyAction>();
  // one entity at a time: the acting copy's scratch is shared, and batch-1 inference is ~4 us
  for (Entity e = 0; e < context.entities(); ++e) {
    double learned[kActionSize];
    acting.act(observations[e].values, params_.mode, params_.sigma, context.rng(e), learned,
               kActionSize);
    PolicyAction& out = actions[e];
    out.action = from_learned(learned, scale);
    out.prior = snapshot.version == 0;
  }
}

}  // namespace ohprl
