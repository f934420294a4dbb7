#include "systems/learn/multiplier_update.h"

#include <cmath>

#include "engine/core/random.h"
#include "systems/learn/silri_terms.h"

namespace ohprl {

void MultiplierUpdate::prepare(SystemContext& context) const {
  const LearnerConfig& config = context.read<ActorNetwork>().config;
  RandomStream init(config.seed ^ stable_hash("multiplier"));
  context.emplace<Multiplier>(config, init, params_.learning_rate);
}

void MultiplierUpdate::run(SystemContext& context, const View& data) const {
  const LearnerBatch& batch = data.get<LearnerBatch>();
  if (batch.batches.empty()) return;
  Multiplier& m = data.get<Multiplier>();
  const nn::Matrix<float>& obs = batch.batches.back().obs;
  learn::constraint_slack(data.get<ImitationPolicy>(), data.get<ActorNetwork>(), obs,
                          float(params_.margin), m);
  m.params.zero_grad();
  const float loss = learn::multiplier_loss(m.mlp, m.params, obs, m.slack, m.params.grads(),
                                            {&m.workspace, context.parallel(), 1});
  if (std::isfinite(loss) && m.optimizer.step(m.params, context.parallel())) {
    m.loss = loss;
    m.mean_slack = m.slack.mean();
    m.mean_distance = (m.expert_mean - m.actor_mean).colwise().norm().mean();
    learn::multiplier_values(m, obs);
    m.mean_lambda = m.lambda.mean();
  } else {
    ++m.skipped;
  }
}

}  // namespace ohprl
