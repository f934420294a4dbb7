#include "systems/learn/base_rl_update.h"

#include <cmath>

#include "components/learner.h"
#include "components/replay.h"
#include "engine/core/system_context.h"
#include "engine/core/errors.h"
#include "systems/learn/learn_support.h"

namespace ohprl {
namespace {

// random stream indices: critic batch k uses k, the actor this one
constexpr std::uint64_t kActorStream = 1u << 20;

}  // namespace

void BaseRlUpdate::declare(Declaration& d) const {
  d.in_phase(Phase::update).read<LearnerBatch>().write<LearnerNetworks>();
}

void BaseRlUpdate::run(SystemContext& context) const {
  using T = LearnerNetworks::T;
  const LearnerBatch& batch = context.read<LearnerBatch>();
  if (batch.batches.empty()) return;  // replay_sample is still waiting for transitions
  LearnerNetworks& net = context.write<LearnerNetworks>();
  const learn::Networks<T> n = net.networks(context.parallel());
  const Eigen::Index actions = net.config.action_size;
  const T alpha = net.temperature();
  if (net.actor_gradient == LearnerNetworks::ActorGradient::pending) {
    throw RuntimeError("base_rl_update left the actor's gradient for a later step (step_actor: "
                       "false), but nothing took it: add gate_guided_actor_update after it, or "
                       "set step_actor: true");
  }
  for (const learn::Transitions<T>& b : batch.batches) {
    if (b.obs.rows() != net.config.observation_size || b.action.rows() != actions) {
      throw RuntimeError("the replay buffers hold observations of " +
                         std::to_string(b.obs.rows()) + " and actions of " +
                         std::to_string(b.action.rows()) + " values, the learner's networks take " +
                         std::to_string(net.config.observation_size) + " and " +
                         std::to_string(actions));
    }
  }

  for (std::size_t k = 0; k < batch.batches.size(); ++k) {
    const learn::Transitions<T>& b = batch.batches[k];
    net.critic_params.zero_grad();
    const T loss = learn::critic_loss(n, b, alpha, T(params_.gamma), params_.backup_entropy,
                                      learn::normal_noise(context.rng_global(k), actions, b.size()));
    if (std::isfinite(loss) && net.critic_optimizer.step(net.critic_params, context.parallel())) {
      net.target_params.polyak_from(net.critic_params, T(params_.tau), context.parallel());
      ++net.critic_updates;
      net.stats.critic_loss = loss;
    } else {
      ++net.skipped_updates;
    }
  }

  const learn::Transitions<T>& last = batch.batches.back();
  net.actor_params.zero_grad();
  T entropy = 0;
  const T actor_loss = learn::actor_loss(
      n, last.obs, alpha, learn::normal_noise(context.rng_global(kActorStream), actions, last.size()),
      &entropy);
  using Hand = LearnerNetworks::ActorGradient;
  if (!std::isfinite(actor_loss) || !net.actor_params.grads_finite()) {
    net.actor_params.zero_grad();  // no step this iteration, and nothing left for a later one
    net.actor_gradient = Hand::skipped;
    ++net.skipped_updates;
  } else {
    net.stats.actor_loss = actor_loss;
    net.stats.entropy = entropy;
    if (params_.step_actor) {
      net.actor_optimizer.step(net.actor_params, context.parallel());
      net.actor_gradient = Hand::stepped;
    } else {
      net.actor_gradient = Hand::pending;
    }
  }

  T d_rho = 0;
  const T target = T(params_.target_entropy_per_dimension * static_cast<double>(actions));
  (void)learn::temperature_loss(net.temperature_param.values()[0], entropy, target, &d_rho);
  net.temperature_param.grads()[0] = d_rho;
  if (std::isfinite(actor_loss) && !net.temperature_optimizer.step(net.temperature_param)) {
    ++net.skipped_updates;
  }
  net.stats.temperature = net.temperature();
  ++net.iterations;
}

}  // namespace ohprl
