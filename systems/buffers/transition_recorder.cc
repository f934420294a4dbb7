#include "systems/buffers/transition_recorder.h"

#include <array>
#include <stdexcept>
#include <string>

#include "engine/core/system_context.h"

namespace ohprl {

void TransitionRecorder::prepare(SystemContext& context) const {
  const int learned = context.read<ActionScale>().learned_size();
  for (const ReplayRing* ring :
       {&context.read<OnlineBuffer>().ring, &context.read<PreferenceBuffer>().ring}) {
    if (ring->action_size() != static_cast<std::size_t>(learned)) {
      throw std::invalid_argument("the replay buffers hold actions of " +
                                  std::to_string(ring->action_size()) +
                                  " values, the arbiter leaves " + std::to_string(learned) +
                                  " dimensions to the policy (replay_buffers.action_size 0 takes "
                                  "the arbiter's)");
    }
  }
}

void TransitionRecorder::run(SystemContext& context, const View& data) const {
  const ActionScale& scale = data.get<ActionScale>();
  const auto observations = data.get<Observation>();
  const auto executed = data.get<ExecutedAction>();
  const auto interventions = data.get<Intervention>();
  const auto outcomes = data.get<StepOutcome>();
  ReplayRing& online = data.get<OnlineBuffer>().ring;
  ReplayRing& preference = data.get<PreferenceBuffer>().ring;
  // one buffer for all entities: pushed in entity order, so serially
  for (Entity e = 0; e < context.entities(); ++e) {
    const Observation& o = observations[e];
    const Intervention& rec = interventions[e];
    const StepOutcome& outcome = outcomes[e];
    std::array<double, kActionSize> action{}, weak{};
    to_learned(rec.takeover ? rec.preferred : executed[e].commanded, scale, action.data());
    const RowFlags flags{rec.takeover && rec.segment_start, false,
                         static_cast<std::uint8_t>(rec.takeover ? rec.kind : TakeoverKind::clean)};
    const bool done = (params_.failures_terminal ? outcome.terminated : outcome.success) ||
                      (params_.truncation_terminal && outcome.truncated);
    if (rec.takeover) {
      to_learned(rec.weak, scale, weak.data());
      preference.push(o.previous.data(), action.data(), weak.data(), outcome.reward, done,
                      o.values.data(), flags);
    }
    if (!rec.takeover || params_.takeovers_online) {
      online.push(o.previous.data(), action.data(), nullptr, outcome.reward, done, o.values.data(),
                  flags);
    }
  }
}

}  // namespace ohprl
