#include "systems/learn/learner_setup.h"

#include <stdexcept>

#include "components/arm.h"
#include "components/operator.h"
#include "engine/core/system_context.h"
#include "engine/nn/gemm_backend.h"

namespace ohprl {

LearnerSetup::LearnerSetup(Params params) : params_(std::move(params)) {
  if (params_.config.hidden.empty()) throw std::invalid_argument("hidden lists at least one width");
  for (std::int64_t width : params_.config.hidden) {
    if (width < 1) throw std::invalid_argument("hidden widths are at least 1");
  }
  if (params_.config.precision == "bf16") nn::require_bf16_products("precision");
}

void LearnerSetup::declare_extra(Declaration& d) const {
  if (params_.config.observation_size == 0) d.read<ObservationLayout>();
  if (params_.config.action_size == 0) d.read<ActionScale>();
}

void LearnerSetup::prepare(SystemContext& context) const {
  LearnerConfig config = params_.config;
  if (config.observation_size == 0) {
    config.observation_size = static_cast<std::int64_t>(context.read<ObservationLayout>().size);
  }
  if (config.action_size == 0) config.action_size = context.read<ActionScale>().learned_size();
  RandomStream init(config.seed);  // one stream, in this order: actor, critics, gate
  const ActorNetwork& actor = context.emplace<ActorNetwork>(config, init);
  context.emplace<CriticNetworks>(config, init);
  context.emplace<GateNetwork>(config, init);
  context.emplace<Temperature>(config);
  context.emplace<ActorGradient>(actor.params.size(), static_cast<int>(config.batch_blocks));
  context.emplace<PolicySnapshot>(initial_snapshot(config, actor));
}

}  // namespace ohprl
