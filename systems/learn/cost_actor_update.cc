#include "systems/learn/cost_actor_update.h"

#include <cmath>

#include "engine/learn/noise.h"
#include "systems/learn/actor_terms.h"

namespace ohprl {

void CostActorUpdate::run(SystemContext& context, const View& data) const {
  const LearnerBatch& batch = data.get<LearnerBatch>();
  if (batch.batches.empty()) return;
  const ActorNetwork& actor = data.get<ActorNetwork>();
  const CostCritic& cost = data.get<CostCritic>();
  ActorGradient& gradient = data.get<ActorGradient>();
  learn::open_actor_terms(gradient, context.tick(), "cost_actor_update");
  if (gradient.state == ActorGradient::State::refused) return;
  gradient.saved = gradient.values;
  const learn::Transitions<float>& last = batch.batches.back();
  learn::fill_normal(context.rng_global(), actor.policy.actions(), last.size(),
                     gradient.guided_noise);
  const float loss = learn::cost_actor_loss(
      actor.view(), cost.view(), last.obs, gradient.guided_noise, gradient.values,
      {&gradient.term_workspace, context.parallel(), gradient.blocks});
  if (std::isfinite(loss) && nn::all_finite(gradient.values)) {
    gradient.preference_actor_loss = loss;
    gradient.state = ActorGradient::State::ready;
  } else {
    gradient.values = gradient.saved;
    ++gradient.skipped;
  }
}

}  // namespace ohprl
