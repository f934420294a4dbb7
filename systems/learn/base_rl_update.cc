#include "systems/learn/base_rl_update.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "components/baselines.h"
#include "engine/core/errors.h"
#include "engine/learn/baseline_losses.h"
#include "engine/learn/noise.h"
#include "systems/learn/actor_terms.h"

namespace ohprl {
namespace {

// random stream indices: critic batch k uses k, the actor this one
constexpr std::uint64_t kActorStream = 1u << 20;

void check_sizes(const LearnerBatch& batch, const ActorNetwork& actor) {
  for (const learn::Transitions<float>& b : batch.batches) {
    if (b.obs.rows() != actor.policy.observations() || b.action.rows() != actor.policy.actions()) {
      throw RuntimeError("the replay buffers hold observations of " + std::to_string(b.obs.rows()) +
                         " and actions of " + std::to_string(b.action.rows()) +
                         " values, the learner's networks take " +
                         std::to_string(actor.policy.observations()) + " and " +
                         std::to_string(actor.policy.actions()));
    }
  }
}

// the rows of batch `b` a term applies to: the D_p columns that are not demonstrations, and
// with `onsets` only the first step of each takeover segment
void term_rows(const learn::Transitions<float>& b, Eigen::Index online, bool onsets,
               nn::Matrix<float>& mask) {
  mask.setZero(1, b.size());
  for (Eigen::Index c = online; c < b.size(); ++c) {
    mask(0, c) = (1.0f - b.demo(0, c)) * (onsets ? b.segment_start(0, c) : 1.0f);
  }
}

}  // namespace

void BaseRlUpdate::declare_extra(Declaration& d) const {
  if (params_.backup == "target_actor") d.read<TargetActor>();
}

void BaseRlUpdate::run(SystemContext& context, const View& data) const {
  const LearnerBatch& batch = data.get<LearnerBatch>();
  if (batch.batches.empty()) return;  // replay_sample is still waiting for transitions
  const ActorNetwork& actor = data.get<ActorNetwork>();
  CriticNetworks& critic = data.get<CriticNetworks>();
  ActorGradient& gradient = data.get<ActorGradient>();
  Temperature& temperature = data.get<Temperature>();
  check_sizes(batch, actor);
  if (params_.actor_term) learn::open_actor_terms(gradient, context.tick(), "base_rl_update");
  const Eigen::Index actions = actor.policy.actions();
  const float alpha = temperature.alpha();

  critic.target.check_same_layout(critic.params);  // for the Polyak step on each Adam chunk
  const learn::Execution<float> critic_run{&critic.workspace, context.parallel(), critic.blocks};
  const learn::Execution<float> extra_run{&critic.extra_workspace, context.parallel(),
                                          critic.blocks};
  for (std::size_t k = 0; k < batch.batches.size(); ++k) {
    const learn::Transitions<float>& b = batch.batches[k];
    critic.params.zero_grad();
    learn::fill_normal(context.rng_global(k), actions, b.size(), critic.noise);
    float loss = 0;
    if (params_.backup == "target_actor") {
      loss = learn::target_actor_critic_loss(critic.view(), context.read<TargetActor>().view(), b,
                                             float(params_.gamma), float(params_.backup_sigma),
                                             critic.noise, critic.params.grads(), critic_run);
    } else {
      loss = learn::critic_loss(critic.view(), actor.view(), b, alpha, float(params_.gamma),
                                params_.backup_entropy, critic.noise, critic.params.grads(),
                                critic_run, float(params_.reward_scale));
    }
    // the baselines' terms, in the same step: one gradient of the sum
    if (params_.proxy_weight > 0) {
      term_rows(b, batch.online, false, critic.mask);
      loss += learn::proxy_value_loss(critic.view(), b, critic.mask, float(params_.proxy_weight),
                                      critic.params.grads(), extra_run);
    }
    if (params_.alignment_weight > 0) {
      term_rows(b, batch.online, true, critic.mask);
      loss += learn::value_alignment_loss(
          critic.view(), b, critic.mask, float(params_.alignment_bound),
          float(params_.alignment_weight),
          params_.alignment_mean == "batch" ? learn::AlignmentMean::over_batch
                                            : learn::AlignmentMean::over_onsets,
          critic.params.grads(), extra_run);
    }
    const auto polyak = [&](std::size_t begin, std::size_t size) {
      critic.target.polyak_chunk(critic.params, float(params_.tau), begin, size);
    };
    if (std::isfinite(loss) &&
        critic.optimizer.step_then(critic.params, context.parallel(), polyak)) {
      ++critic.updates;
      critic.loss = loss;
    } else {
      ++critic.skipped;
    }
  }

  if (!params_.actor_term) return;  // the critic alone (another system trains the actor)
  const learn::Transitions<float>& last = batch.batches.back();
  learn::fill_normal(context.rng_global(kActorStream), actions, last.size(), gradient.actor_noise);
  float entropy = 0;
  // the forward only: the later terms on these states add to the kept sample, and actor_step
  // differentiates the actor once for all of them
  const float actor_loss = learn::actor_loss_kept(
      actor.view(), critic.view(), last.obs, alpha, gradient.actor_noise, gradient.kept, &entropy,
      {&gradient.actor_workspace, context.parallel(), gradient.blocks}, params_.actor_q == "min");
  if (gradient.state == ActorGradient::State::refused) {
    gradient.kept.tapes = nullptr;  // a term before this one failed: no actor step
  } else if (!std::isfinite(actor_loss) || !nn::all_finite(gradient.kept.d_action)) {
    gradient.kept.tapes = nullptr;
    std::fill(gradient.values.begin(), gradient.values.end(), 0.0f);
    gradient.state = ActorGradient::State::refused;  // no step, and nothing left for later
    ++gradient.skipped;
  } else {
    gradient.state = ActorGradient::State::ready;
    gradient.kept_critic_updates = critic.updates;
    gradient.actor_loss = actor_loss;
    gradient.entropy = entropy;
  }

  float d_rho = 0;
  const auto target = float(params_.target_entropy_per_dimension * static_cast<double>(actions));
  (void)learn::temperature_loss(temperature.param.values()[0], entropy, target, &d_rho);
  temperature.param.grads()[0] = d_rho;
  if (std::isfinite(actor_loss) && !temperature.optimizer.step(temperature.param)) {
    ++temperature.skipped;
  }
}

}  // namespace ohprl
