#include "systems/learn/online_gate_update.h"

#include <cmath>

namespace ohprl {

void OnlineGateUpdate::run(SystemContext& context, const View& data) const {
  const LearnerBatch& batch = data.get<LearnerBatch>();
  if (batch.online == 0) return;
  GateNetwork& gate = data.get<GateNetwork>();
  gate.params.zero_grad();
  float mean_beta = 0;
  const float loss =
      learn::online_gate_loss(gate.view(), batch.online_part.obs, gate.params.grads(), &mean_beta,
                              {&gate.online_workspace, context.parallel(), gate.blocks});
  if (std::isfinite(loss) && gate.optimizer.step(gate.params, context.parallel())) {
    gate.online_loss = loss;
    gate.beta_online = mean_beta;
  } else {
    ++gate.skipped;
  }
}

}  // namespace ohprl
