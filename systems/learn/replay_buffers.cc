#include "systems/learn/replay_buffers.h"

#include "components/arm.h"
#include "components/operator.h"
#include "components/replay.h"
#include "engine/core/system_context.h"
#include "systems/learn/demonstrations.h"

namespace ohprl {

void ReplayBuffers::declare_extra(Declaration& d) const {
  if (params_.observation_size == 0) d.read<ObservationLayout>();
  if (params_.action_size == 0) d.read<ActionScale>();
}

void ReplayBuffers::prepare(SystemContext& context) const {
  std::size_t obs = static_cast<std::size_t>(params_.observation_size);
  std::string layout;
  if (obs == 0) {
    const ObservationLayout& l = context.read<ObservationLayout>();
    obs = l.size;
    layout = learn::describe_layout(l);
  }
  const auto act = static_cast<std::size_t>(
      params_.action_size > 0 ? params_.action_size : context.read<ActionScale>().learned_size());
  context.emplace<OnlineBuffer>(static_cast<std::size_t>(params_.online_capacity), obs, act);
  PreferenceBuffer& prefs = context.emplace<PreferenceBuffer>(
      static_cast<std::size_t>(params_.preference_capacity), obs, act);
  if (params_.demonstrations.empty()) return;
  const learn::Demonstrations demos =
      learn::read_demonstrations(params_.demonstrations, layout, obs, act);
  RandomStream rng = context.rng_global();
  std::vector<double> o(obs), next(obs), a(act), weak(act);
  for (std::size_t i = 0; i < demos.count(); ++i) {
    for (std::size_t k = 0; k < obs; ++k) {
      o[k] = demos.obs[i * obs + k];
      next[k] = demos.next_obs[i * obs + k];
    }
    for (std::size_t k = 0; k < act; ++k) {
      a[k] = demos.action[i * act + k];
      weak[k] = rng.uniform(-1.0, 1.0);  // the uniform action prior
    }
    prefs.ring.push(o.data(), a.data(), weak.data(), demos.reward[i], demos.done[i] > 0.5f,
                    next.data(), RowFlags{false, true});
  }
}

}  // namespace ohprl
