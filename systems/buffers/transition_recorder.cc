#include "systems/buffers/transition_recorder.h"

#include <stdexcept>
#include <string>

#include "components/arm.h"
#include "components/episode.h"
#include "components/operator.h"
#include "components/replay.h"
#include "engine/core/system_context.h"

namespace ohprl {
namespace {

void push(const PendingTransition& t, const std::vector<double>& next, OnlineBuffer& online,
          PreferenceBuffer& preference) {
  if (t.takeover) {
    preference.ring.push(t.obs.data(), t.action.data(), t.weak.data(), t.reward, t.done, next.data());
  } else {
    online.ring.push(t.obs.data(), t.action.data(), nullptr, t.reward, t.done, next.data());
  }
}

}  // namespace

void TransitionRecorder::declare(Declaration& d) const {
  d.in_phase(Phase::record)
      .read<Observation>()
      .read<ExecutedAction>()
      .read<Intervention>()
      .read<StepOutcome>()
      .read<ActionScale>()
      .write<PendingTransition>()
      .write<OnlineBuffer>()
      .write<PreferenceBuffer>();
}

void TransitionRecorder::prepare(SystemContext& context) const {
  const int learned = context.read<ActionScale>().learned_size();
  for (const ReplayRing* ring : {&context.read<OnlineBuffer>().ring, &context.read<PreferenceBuffer>().ring}) {
    if (ring->action_size() != static_cast<std::size_t>(learned)) {
      throw std::invalid_argument("the replay buffers hold actions of " +
                                  std::to_string(ring->action_size()) +
                                  " values, the arbiter leaves " + std::to_string(learned) +
                                  " dimensions to the policy (replay_buffers.action_size 0 takes "
                                  "the arbiter's)");
    }
  }
}

void TransitionRecorder::run(SystemContext& context) const {
  const ActionScale& scale = context.read<ActionScale>();
  const auto observations = context.read<Observation>();
  const auto executed = context.read<ExecutedAction>();
  const auto interventions = context.read<Intervention>();
  const auto outcomes = context.read<StepOutcome>();
  const auto pending = context.write<PendingTransition>();
  OnlineBuffer& online = context.write<OnlineBuffer>();
  PreferenceBuffer& preference = context.write<PreferenceBuffer>();
  // one buffer for all entities: pushed in entity order, so serially
  for (Entity e = 0; e < context.entities(); ++e) {
    const std::vector<double>& s = observations[e].values;
    PendingTransition& t = pending[e];
    if (t.staged) push(t, s, online, preference);  // the previous step, now that s' = s is known
    const Intervention& rec = interventions[e];
    t.staged = true;
    t.obs = s;
    t.takeover = rec.takeover;
    to_learned(rec.takeover ? rec.preferred : executed[e].commanded, scale, t.action.data());
    if (rec.takeover) to_learned(rec.weak, scale, t.weak.data());
    t.reward = outcomes[e].reward;
    t.done = outcomes[e].terminated;
    if (outcomes[e].done()) {
      push(t, s, online, preference);
      t.staged = false;
    }
  }
}

}  // namespace ohprl
