#include "systems/learn/preference_gate_update.h"

#include <cmath>

#include "engine/learn/noise.h"

namespace ohprl {

void PreferenceGateUpdate::run(SystemContext& context, const View& data) const {
  const LearnerBatch& batch = data.get<LearnerBatch>();
  if (batch.preference == 0) return;
  const ActorNetwork& actor = data.get<ActorNetwork>();
  const CriticNetworks& critic = data.get<CriticNetworks>();
  GateNetwork& gate = data.get<GateNetwork>();
  const learn::Transitions<float>& prefs = batch.preference_part;
  gate.params.zero_grad();
  learn::fill_normal(context.rng_global(), actor.policy.actions(), prefs.size(), gate.noise);
  float mean_beta = 0;
  const float loss = learn::preference_gate_loss(
      gate.view(), actor.view(), critic.view(), prefs, gate.noise, gate.params.grads(),
      &gate.target, &mean_beta, {&gate.preference_workspace, context.parallel(), gate.blocks});
  if (std::isfinite(loss) && gate.optimizer.step(gate.params, context.parallel())) {
    gate.preference_loss = loss;
    gate.beta_preference = mean_beta;
    gate.beta_target = gate.target.mean();
  } else {
    ++gate.skipped;
  }
}

}  // namespace ohprl
