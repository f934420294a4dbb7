#include "systems/learn/gate_guided_actor_update.h"

#include <cmath>

#include "components/learner.h"
#include "components/replay.h"
#include "engine/core/system_context.h"
#include "systems/learn/learn_support.h"

namespace ohprl {

void GateGuidedActorUpdate::declare(Declaration& d) const {
  d.in_phase(Phase::update).read<LearnerBatch>().write<LearnerNetworks>();
}

void GateGuidedActorUpdate::run(SystemContext& context) const {
  using T = LearnerNetworks::T;
  const LearnerBatch& batch = context.read<LearnerBatch>();
  LearnerNetworks& net = context.write<LearnerNetworks>();
  if (!net.actor_gradient_pending) net.actor_params.zero_grad();  // no base gradient to add to
  net.actor_gradient_pending = false;
  if (batch.preference > 0 && params_.lambda_pref > 0) {
    const learn::Transitions<T> prefs = batch.preference_part();
    const T loss = learn::preference_actor_loss(
        net.networks(), prefs, T(params_.lambda_pref),
        learn::normal_noise(context.rng_global(), net.config.action_size, prefs.size()));
    if (std::isfinite(loss)) {
      net.stats.preference_actor_loss = loss;
    } else {
      net.actor_params.zero_grad();
      ++net.skipped_updates;
      return;
    }
  }
  if (!net.actor_optimizer.step(net.actor_params)) ++net.skipped_updates;
}

}  // namespace ohprl
