#include "systems/learn/demo_collector.h"

#include "components/arm.h"
#include "components/episode.h"
#include "components/operator.h"
#include "engine/core/errors.h"

namespace ohprl::learn {

DemoCollector::DemoCollector(World& world) {
  if (!world.has<ObservationLayout>()) {
    throw RuntimeError("the pipeline builds no observation (observation_builder)");
  }
  if (!world.has<ActionScale>()) {
    throw RuntimeError("the pipeline has no intervention_arbiter (it defines the action scale)");
  }
  const ObservationLayout& layout = world.resource<ObservationLayout>();
  demos_.observation_size = layout.size;
  demos_.action_size = static_cast<std::size_t>(world.resource<ActionScale>().learned_size());
  demos_.observation_layout = describe_layout(layout);
  episodes_.resize(world.entities());
}

void DemoCollector::close(Episode& episode, bool success) {
  if (success) {
    for (std::size_t i = 0; i < episode.steps.size(); ++i) {
      const Step& s = episode.steps[i];
      const std::vector<double>& next = i + 1 < episode.steps.size() ? episode.steps[i + 1].obs : s.obs;
      demos_.append(s.obs.data(), s.action.data(), s.reward, s.done, next.data());
    }
    ++kept_;
  } else {
    ++dropped_;
  }
  episode = Episode{};
}

void DemoCollector::observe(World& world) {
  const ActionScale& scale = world.resource<ActionScale>();
  const auto observations = world.components<Observation>();
  const auto executed = world.components<ExecutedAction>();
  const auto outcomes = world.components<StepOutcome>();
  for (Entity e = 0; e < world.entities(); ++e) {
    Episode& episode = episodes_[e];
    Step step;
    step.obs = observations[e].values;
    to_learned(executed[e].action, scale, step.action.data());
    step.reward = outcomes[e].reward;
    step.done = outcomes[e].terminated;
    episode.steps.push_back(std::move(step));
    if (outcomes[e].done()) close(episode, outcomes[e].success);
  }
}

}  // namespace ohprl::learn
