#include "systems/learn/bc_actor_update.h"

#include <cmath>

#include "engine/learn/baseline_losses.h"
#include "systems/learn/actor_terms.h"

namespace ohprl {

void BcActorUpdate::run(SystemContext& context, const View& data) const {
  const LearnerBatch& batch = data.get<LearnerBatch>();
  if (batch.preference == 0) return;
  const ActorNetwork& actor = data.get<ActorNetwork>();
  ActorGradient& gradient = data.get<ActorGradient>();
  learn::open_actor_terms(gradient, context.tick(), "bc_actor_update");
  if (gradient.state == ActorGradient::State::refused) return;
  gradient.saved = gradient.values;
  const learn::Transitions<float>& prefs = batch.preference_part;
  const float loss =
      learn::mean_imitation_loss(actor.view(), prefs.obs, prefs.action, gradient.values,
                                 {&gradient.term_workspace, context.parallel(), gradient.blocks});
  if (std::isfinite(loss) && nn::all_finite(gradient.values)) {
    gradient.actor_loss = loss;
    gradient.state = ActorGradient::State::ready;
  } else {
    gradient.values = gradient.saved;
    ++gradient.skipped;
  }
}

}  // namespace ohprl
