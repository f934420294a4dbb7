#include "systems/learn/cost_critic_update.h"

#include <cmath>

#include "engine/core/random.h"
#include "engine/learn/noise.h"

namespace ohprl {

float takeover_cost(const float* weak, const float* preferred, Eigen::Index size) {
  double dot = 0, ww = 0, pp = 0;
  for (Eigen::Index j = 0; j < size; ++j) {
    dot += double(weak[j]) * preferred[j];
    ww += double(weak[j]) * weak[j];
    pp += double(preferred[j]) * preferred[j];
  }
  const double norms = std::sqrt(ww) * std::sqrt(pp);
  return norms < 1e-6 ? 0.0f : static_cast<float>(1.0 - dot / norms);
}

void CostCriticUpdate::prepare(SystemContext& context) const {
  const LearnerConfig& config = context.read<ActorNetwork>().config;
  RandomStream init(config.seed ^ stable_hash("cost_critic"));
  context.emplace<CostCritic>(config, init);
}

void CostCriticUpdate::run(SystemContext& context, const View& data) const {
  const LearnerBatch& batch = data.get<LearnerBatch>();
  if (batch.batches.empty()) return;
  const ActorNetwork& actor = data.get<ActorNetwork>();
  CostCritic& cost = data.get<CostCritic>();
  const learn::Transitions<float>& b = batch.batches.back();
  const Eigen::Index actions = b.action.rows();
  // a_n and c per column
  cost.agent_action = b.action;
  cost.cost.setZero(1, b.size());
  for (Eigen::Index c = batch.online; c < b.size(); ++c) {
    // a demonstration's weak action is a random stand-in: its agent took no action, so a_n is
    // the executed one there, as on D_online's rows (baseline-audit.md, HACO (b))
    if (b.demo(0, c) > 0.5f) continue;
    cost.agent_action.col(c) = b.weak_action.col(c);
    if (b.segment_start(0, c) > 0.5f) {
      cost.cost(0, c) = takeover_cost(&b.weak_action(0, c), &b.action(0, c), actions);
    }
  }
  cost.mean_cost = cost.cost.mean();
  cost.params.zero_grad();
  learn::fill_normal(context.rng_global(), actions, b.size(), cost.noise);
  const float loss = learn::cost_critic_loss(
      cost.view(), actor.view(), b, cost.agent_action, cost.cost, float(params_.gamma), cost.noise,
      cost.params.grads(), {&cost.workspace, context.parallel(), cost.blocks});
  if (std::isfinite(loss) && cost.optimizer.step(cost.params, context.parallel())) {
    cost.target.polyak_from(cost.params, float(params_.tau), context.parallel());
    ++cost.updates;
    cost.loss = loss;
  } else {
    ++cost.skipped;
  }
}

}  // namespace ohprl
