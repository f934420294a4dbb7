#include "systems/learn/lagrangian_actor_update.h"

#include <cmath>

#include "systems/learn/actor_terms.h"
#include "systems/learn/silri_terms.h"

namespace ohprl {

void LagrangianActorUpdate::run(SystemContext& context, const View& data) const {
  const LearnerBatch& batch = data.get<LearnerBatch>();
  if (batch.batches.empty()) return;
  const ActorNetwork& actor = data.get<ActorNetwork>();
  Multiplier& m = data.get<Multiplier>();  // its scratch: pi_E's mean, lambda
  ActorGradient& gradient = data.get<ActorGradient>();
  learn::open_actor_terms(gradient, context.tick(), "lagrangian_actor_update");
  if (gradient.state == ActorGradient::State::refused) return;
  gradient.saved = gradient.values;
  const nn::Matrix<float>& obs = batch.batches.back().obs;
  learn::constraint_slack(data.get<ImitationPolicy>(), actor, obs, 0.0f, m);
  learn::multiplier_values(m, obs);
  const float loss = learn::lagrangian_actor_loss(
      actor.view(), data.get<CriticNetworks>().view(), obs, m.expert_mean, m.lambda,
      gradient.values, 1e-6f, {&gradient.term_workspace, context.parallel(), gradient.blocks});
  if (std::isfinite(loss) && nn::all_finite(gradient.values)) {
    gradient.actor_loss = loss;
    gradient.state = ActorGradient::State::ready;
  } else {
    gradient.values = gradient.saved;
    ++gradient.skipped;
  }
}

}  // namespace ohprl
