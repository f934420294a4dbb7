#include "systems/learn/gate_guided_actor_update.h"

#include <cmath>

#include "components/learner.h"
#include "components/replay.h"
#include "engine/core/errors.h"
#include "engine/core/system_context.h"
#include "systems/learn/learn_support.h"

namespace ohprl {

void GateGuidedActorUpdate::declare(Declaration& d) const {
  d.in_phase(Phase::update).read<LearnerBatch>().write<LearnerNetworks>();
}

void GateGuidedActorUpdate::run(SystemContext& context) const {
  using T = LearnerNetworks::T;
  using Hand = LearnerNetworks::ActorGradient;
  const LearnerBatch& batch = context.read<LearnerBatch>();
  LearnerNetworks& net = context.write<LearnerNetworks>();
  const Hand hand = net.actor_gradient;
  net.actor_gradient = Hand::none;
  if (hand == Hand::stepped) {
    throw RuntimeError("gate_guided_actor_update adds to base_rl_update's actor gradient, but "
                       "base_rl_update already took the step: set its step_actor to false");
  }
  if (hand != Hand::pending) return;  // the base loss was skipped: no actor step this iteration
  if (batch.preference > 0 && params_.lambda_pref > 0) {
    net.actor_gradient_copy = net.actor_params.grads();  // in case the preference term fails
    const learn::Transitions<T> prefs = batch.preference_part();
    const T loss = learn::preference_actor_loss(
        net.networks(context.parallel()), prefs, T(params_.lambda_pref),
        learn::normal_noise(context.rng_global(), net.config.action_size, prefs.size()), T(1e-6),
        T(params_.weak_weight));
    if (std::isfinite(loss) && net.actor_params.grads_finite()) {
      net.stats.preference_actor_loss = loss;
    } else {
      net.actor_params.grads() = net.actor_gradient_copy;  // step on the base loss alone
      ++net.skipped_updates;
    }
  }
  net.actor_optimizer.step(net.actor_params, context.parallel());
}

}  // namespace ohprl
