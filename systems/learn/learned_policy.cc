#include "systems/learn/learned_policy.h"

#include "components/arm.h"
#include "components/learner.h"
#include "components/operator.h"

#include <algorithm>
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
  const auto actions_size = acting.policy.actions();
  // one entity at a time: the acting copy's scratch is shared, and batch-1 inference is ~4 us
  for (Entity e = 0; e < context.entities(); ++e) {
    const std::vector<double>& o = observations[e].values;
    acting.obs.resize(static_cast<Eigen::Index>(o.size()), 1);
    for (std::size_t k = 0; k < o.size(); ++k)
      acting.obs(static_cast<Eigen::Index>(k), 0) = static_cast<float>(o[k]);
    if (params_.mode == "mean") {
      acting.policy.mean_action(acting.params, acting.obs, acting.action, acting.tape);
    } else if (params_.mode == "fixed_sigma") {
      acting.policy.mean_action(acting.params, acting.obs, acting.action, acting.tape);
      RandomStream rng = context.rng(e);
      for (Eigen::Index k = 0; k < actions_size; ++k) {
        const double a = acting.action(k, 0) + params_.sigma * rng.normal();
        acting.action(k, 0) = static_cast<float>(std::clamp(a, -1.0 + 1e-6, 1.0 - 1e-6));
      }
    } else {
      RandomStream rng = context.rng(e);
      acting.noise.resize(actions_size, 1);
      for (Eigen::Index k = 0; k < actions_size; ++k)
        acting.noise(k, 0) = static_cast<float>(rng.normal());
      acting.policy.sample(acting.params, acting.obs, acting.noise, acting.sample);
      acting.action = acting.sample.action;
    }
    double learned[kActionSize] = {0, 0, 0, 0, 0, 0, 0};
    for (Eigen::Index k = 0; k < actions_size && k < kActionSize; ++k)
      learned[k] = acting.action(k, 0);
    PolicyAction& out = actions[e];
    out.action = from_learned(learned, scale);
    out.prior = snapshot.version == 0;
  }
}

}  // namespace ohprl
