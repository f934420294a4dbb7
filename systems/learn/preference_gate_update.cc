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
  float mean_beta = 0;
  const learn::Execution<float> run{&gate.preference_workspace, context.parallel(), gate.blocks};
  const ActorGradient& gradient = data.get<ActorGradient>();
  const bool constant = params_.target == "constant";
  const bool kept = gradient.kept_on(context.tick(), batch.online + batch.preference) &&
                    gradient.kept_critic_updates == critic.updates;
  float loss = 0;
  if (constant) {
    loss = learn::gate_regression_loss(gate.view(), prefs.obs, float(params_.constant_target),
                                       gate.params.grads(), &mean_beta, run);
  } else if (kept) {
    loss = learn::preference_gate_loss(gate.view(), critic.view(), gradient.kept, batch.online,
                                       prefs, gate.params.grads(), &gate.target, &mean_beta, run);
  } else {
    learn::fill_normal(context.rng_global(), actor.policy.actions(), prefs.size(), gate.noise);
    loss = learn::preference_gate_loss(gate.view(), actor.view(), critic.view(), prefs, gate.noise,
                                       gate.params.grads(), &gate.target, &mean_beta, run);
  }
  if (std::isfinite(loss) && gate.optimizer.step(gate.params, context.parallel())) {
    gate.preference_loss = loss;
    gate.beta_preference = mean_beta;
    gate.beta_target = constant ? params_.constant_target : gate.target.mean();
  } else {
    ++gate.skipped;
  }
}

}  // namespace ohprl
