#include "systems/learn/demonstration_recorder.h"

#include <array>

#include "engine/core/system_context.h"

namespace ohprl {

void DemonstrationRecorder::prepare(SystemContext& context) const {
  DemonstrationRecording& r = context.write<DemonstrationRecording>();
  const ObservationLayout& layout = context.read<ObservationLayout>();
  r.kept = learn::Demonstrations{};
  r.kept.observation_size = layout.size;
  r.kept.action_size = static_cast<std::size_t>(context.read<ActionScale>().learned_size());
  r.kept.observation_layout = learn::describe_layout(layout);
  r.under_way.assign(context.entities(), r.kept);
  r.kept_episodes = r.dropped_episodes = 0;
}

void DemonstrationRecorder::run(SystemContext& context, const View& data) const {
  const ActionScale& scale = data.get<ActionScale>();
  const auto observations = data.get<Observation>();
  const auto executed = data.get<ExecutedAction>();
  const auto outcomes = data.get<StepOutcome>();
  DemonstrationRecording& r = data.get<DemonstrationRecording>();
  RunControl& control = data.get<RunControl>();
  const std::int64_t attempts =
      params_.max_attempts > 0 ? params_.max_attempts : 5 * params_.episodes;
  for (Entity e = 0; e < context.entities(); ++e) {
    if (r.kept_episodes >= params_.episodes) break;  // done: later episodes are not wanted
    learn::Demonstrations& episode = r.under_way[e];
    std::array<double, kActionSize> action{};
    to_learned(executed[e].action, scale, action.data());
    const StepOutcome& outcome = outcomes[e];
    episode.append(observations[e].previous.data(), action.data(), outcome.reward,
                   outcome.terminated, observations[e].values.data());
    if (!outcome.done()) continue;
    if (outcome.success) {
      r.kept.append_all(episode);
      ++r.kept_episodes;
    } else {
      ++r.dropped_episodes;
    }
    episode.clear();
  }
  if (r.kept_episodes >= params_.episodes) {
    control.stop = true;
    control.reason = std::to_string(r.kept_episodes) + " demonstrations recorded";
  } else if (r.kept_episodes + r.dropped_episodes >= attempts) {
    control.stop = true;
    control.reason = "gave up after " + std::to_string(attempts) + " episodes with " +
                     std::to_string(r.kept_episodes) + " of " + std::to_string(params_.episodes) +
                     " successes";
  }
}

void DemonstrationRecorder::finish(SystemContext& context) const {
  if (params_.path.empty()) return;
  DemonstrationRecording& r = context.write<DemonstrationRecording>();
  learn::write_demonstrations(params_.path, r.kept);
  r.path = params_.path;
}

}  // namespace ohprl
