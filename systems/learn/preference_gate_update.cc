#include "systems/learn/preference_gate_update.h"

#include <cmath>

#include "components/learner.h"
#include "components/replay.h"
#include "engine/core/system_context.h"
#include "systems/learn/learn_support.h"

namespace ohprl {

void PreferenceGateUpdate::declare(Declaration& d) const {
  d.in_phase(Phase::update).read<LearnerBatch>().write<LearnerNetworks>();
}

void PreferenceGateUpdate::run(SystemContext& context) const {
  using T = LearnerNetworks::T;
  const LearnerBatch& batch = context.read<LearnerBatch>();
  if (batch.preference == 0) return;
  LearnerNetworks& net = context.write<LearnerNetworks>();
  const learn::Transitions<T> prefs = batch.preference_part();
  net.gate_params.zero_grad();
  nn::Matrix<T> target;
  T mean_beta = 0;
  const T loss = learn::preference_gate_loss(
      net.networks(context.parallel()), prefs,
      learn::normal_noise(context.rng_global(), net.config.action_size, prefs.size()), &target,
      &mean_beta);
  if (std::isfinite(loss) && net.gate_optimizer.step(net.gate_params, context.parallel())) {
    net.stats.preference_gate_loss = loss;
    net.stats.beta_preference = mean_beta;
    net.stats.beta_target = target.mean();
  } else {
    ++net.skipped_updates;
  }
}

}  // namespace ohprl
