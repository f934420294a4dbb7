#include "systems/learn/imitation_update.h"

#include <algorithm>
#include <cmath>

#include "engine/core/random.h"

namespace ohprl {

void ImitationUpdate::declare_extra(Declaration& d) const {
  if (params_.pretrain_actor) d.write<ActorNetwork>().write<TargetActor>();
}

void ImitationUpdate::pretrain_actor_step(SystemContext& context,
                                          const learn::Transitions<float>& batch,
                                          ImitationPolicy& pi) const {
  ActorNetwork& actor = context.write<ActorNetwork>();
  actor.params.zero_grad();
  // -log N(a; tanh(mu), sigma^2 I) = ||a - tanh(mu)||^2 / (2 sigma^2) + const: the squared
  // error's loss and gradient, scaled (the scale matters under gradient clipping)
  const float scale = float(0.5 / (params_.actor_sigma * params_.actor_sigma));
  const float loss = scale * learn::mean_imitation_loss(
                                 actor.view(), batch.obs, batch.action, actor.params.grads(),
                                 {&pi.actor_workspace, context.parallel(), 1});
  for (float& g : actor.params.grads()) g *= scale;
  if (std::isfinite(loss) && actor.optimizer.step(actor.params, context.parallel())) {
    pi.actor_loss = loss;
    ++pi.actor_steps;
  }
}

void ImitationUpdate::prepare(SystemContext& context) const {
  const LearnerConfig& config = context.read<ActorNetwork>().config;
  RandomStream init(config.seed ^ stable_hash("imitation"));
  context.emplace<ImitationPolicy>(config, init, params_.learning_rate);
}

void ImitationUpdate::run(SystemContext& context, const View& data) const {
  const ReplayRing& prefs = data.get<PreferenceBuffer>().ring;
  ImitationPolicy& pi = data.get<ImitationPolicy>();
  if (prefs.size() == 0) return;
  const bool first = pi.steps == 0;
  const std::uint64_t fresh = prefs.inserted() - pi.trained_at;
  if (!first && fresh < static_cast<std::uint64_t>(params_.every)) return;
  const std::int64_t steps =
      first ? std::max(params_.pretrain_steps, params_.steps) : params_.steps;
  const auto size = static_cast<Eigen::Index>(params_.batch_size);
  const auto obs = static_cast<Eigen::Index>(prefs.observation_size());
  const auto act = static_cast<Eigen::Index>(prefs.action_size());
  learn::Transitions<float>& b = pi.batch;
  b.obs.resize(obs, size);
  b.next_obs.resize(obs, size);
  b.action.resize(act, size);
  b.weak_action.resize(act, size);
  b.reward.resize(1, size);
  b.done.resize(1, size);
  b.segment_start.resize(1, size);
  b.demo.resize(1, size);
  b.kind.resize(1, size);
  for (std::int64_t k = 0; k < steps; ++k) {
    RandomStream rng = context.rng_global(static_cast<std::uint64_t>(k));
    prefs.sample_into(rng, static_cast<std::size_t>(size), b, 0);
    pi.params.zero_grad();
    const float loss = learn::gaussian_nll_loss(pi.view(), b.obs, b.action, pi.params.grads(),
                                                {&pi.workspace, context.parallel(), 1});
    if (std::isfinite(loss) && pi.optimizer.step(pi.params, context.parallel())) {
      pi.loss = loss;
      ++pi.steps;
    } else {
      ++pi.skipped;
    }
    if (first && params_.pretrain_actor) pretrain_actor_step(context, b, pi);
  }
  if (first && params_.pretrain_actor) {
    context.write<TargetActor>().params.copy_values_from(context.write<ActorNetwork>().params);
  }
  pi.trained_at = prefs.inserted();
}

}  // namespace ohprl
