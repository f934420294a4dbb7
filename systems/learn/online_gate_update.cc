#include "systems/learn/online_gate_update.h"

#include <cmath>

#include "components/learner.h"
#include "components/replay.h"
#include "engine/core/system_context.h"

namespace ohprl {

void OnlineGateUpdate::declare(Declaration& d) const {
  d.in_phase(Phase::update).read<LearnerBatch>().write<LearnerNetworks>();
}

void OnlineGateUpdate::run(SystemContext& context) const {
  using T = LearnerNetworks::T;
  const LearnerBatch& batch = context.read<LearnerBatch>();
  if (batch.online == 0) return;
  LearnerNetworks& net = context.write<LearnerNetworks>();
  net.gate_params.zero_grad();
  T mean_beta = 0;
  const T loss = learn::online_gate_loss(net.networks(context.parallel()), batch.online_part().obs, &mean_beta);
  if (std::isfinite(loss) && net.gate_optimizer.step(net.gate_params, context.parallel())) {
    net.stats.online_gate_loss = loss;
    net.stats.beta_online = mean_beta;
  } else {
    ++net.skipped_updates;
  }
}

}  // namespace ohprl
