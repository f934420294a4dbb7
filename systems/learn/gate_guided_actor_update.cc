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
  ActorGradient& gradient = data.get<ActorGradient>();
  learn::open_actor_terms(gradient, context.tick(), "gate_guided_actor_update");
  if (gradient.state == ActorGradient::State::refused) return;  // no actor step this iteration
  const learn::Transitions<float>& prefs = batch.preference_part;
  const learn::Execution<float> run{&gradient.term_workspace, context.parallel(), gradient.blocks};
  if (gradient.kept_on(context.tick(), batch.online + batch.preference)) {
    add_to_kept_sample(context, gradient, prefs, batch.online, run);
  } else {
    own_sample(context, data.get<ActorNetwork>(), gradient, prefs, run);  // no base actor term
  }
}

void GateGuidedActorUpdate::add_to_kept_sample(SystemContext& context, ActorGradient& gradient,
                                               const learn::Transitions<float>& prefs,
                                               Eigen::Index first,
                                               const learn::Execution<float>& run) const {
  gradient.kept_saved = gradient.kept.d_action;  // in case this term fails
  const auto lambda = float(params_.lambda_pref);
  const auto weak = float(params_.weak_weight);
  const float loss =
      gated()
          ? learn::preference_actor_loss(gradient.kept, first, context.read<GateNetwork>().view(),
                                         prefs, lambda, 1e-6f, weak, run)
          : learn::preference_actor_loss(gradient.kept, first, float(params_.fixed_beta), prefs,
                                         lambda, 1e-6f, weak, run);
  if (std::isfinite(loss) && nn::all_finite(gradient.kept.d_action)) {
    gradient.preference_actor_loss = loss;
  } else {
    gradient.kept.d_action = gradient.kept_saved;  // the step goes on with base's term alone
    ++gradient.skipped;
  }
}

void GateGuidedActorUpdate::own_sample(SystemContext& context, const ActorNetwork& actor,
                                       ActorGradient& gradient,
                                       const learn::Transitions<float>& prefs,
                                       const learn::Execution<float>& run) const {
  gradient.saved = gradient.values;  // in case this term fails
  learn::fill_normal(context.rng_global(), actor.policy.actions(), prefs.size(),
                     gradient.guided_noise);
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
