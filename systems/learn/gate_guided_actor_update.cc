#include "systems/learn/gate_guided_actor_update.h"

#include <cmath>

#include "engine/learn/noise.h"
#include "systems/learn/actor_terms.h"

namespace ohprl {

void GateGuidedActorUpdate::declare_extra(Declaration& d) const {
  if (gated()) d.read<GateNetwork>();
}

void GateGuidedActorUpdate::run(SystemContext& context, const View& data) const {
  const LearnerBatch& batch = data.get<LearnerBatch>();
  if (batch.preference == 0 || params_.lambda_pref <= 0) return;
  const ActorNetwork& actor = data.get<ActorNetwork>();
  ActorGradient& gradient = data.get<ActorGradient>();
  learn::open_actor_terms(gradient, context.tick(), "gate_guided_actor_update");
  if (gradient.state == ActorGradient::State::refused) return;  // no actor step this iteration
  gradient.saved = gradient.values;                             // in case this term fails
  const learn::Transitions<float>& prefs = batch.preference_part;
  learn::fill_normal(context.rng_global(), actor.policy.actions(), prefs.size(),
                     gradient.guided_noise);
  const learn::Execution<float> run{&gradient.guided_workspace, context.parallel(),
                                    gradient.blocks};
  const float loss =
      gated()
          ? learn::preference_actor_loss(actor.view(), context.read<GateNetwork>().view(), prefs,
                                         float(params_.lambda_pref), gradient.guided_noise,
                                         gradient.values, 1e-6f, float(params_.weak_weight), run)
          : learn::preference_actor_loss(actor.view(), float(params_.fixed_beta), prefs,
                                         float(params_.lambda_pref), gradient.guided_noise,
                                         gradient.values, 1e-6f, float(params_.weak_weight), run);
  if (std::isfinite(loss) && nn::all_finite(gradient.values)) {
    gradient.preference_actor_loss = loss;
    gradient.state = ActorGradient::State::ready;
  } else {
    gradient.values = gradient.saved;  // the step goes on with the other terms alone
    ++gradient.skipped;
  }
}

}  // namespace ohprl
