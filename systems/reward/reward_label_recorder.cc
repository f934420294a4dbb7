#include "systems/reward/reward_label_recorder.h"

#include "components/operator.h"
#include "engine/core/system_context.h"

namespace ohprl {

void RewardLabelRecorder::declare_extra(Declaration& d) const {
  if (params_.label == "operator") d.read<OperatorLabel>();
}

void RewardLabelRecorder::prepare(SystemContext& context) const {
  const RewardFeatureLayout& layout = context.read<RewardFeatureLayout>();
  LabelRecording& r = context.write<LabelRecording>();
  r.labels = RewardLabels{};
  r.labels.source = layout.provider;
  r.labels.features = layout.features;
  r.labels.width = layout.size;
  r.labels.label_source = params_.label;
  r.labels.pipeline = params_.pipeline;
  RewardLabels empty;
  empty.width = layout.size;
  r.under_way.assign(context.entities(), empty);
  r.episodes = 0;
}

void RewardLabelRecorder::run(SystemContext& context, const View& data) const {
  const auto features = data.get<RewardFeatures>();
  const auto outcomes = data.get<StepOutcome>();
  LabelRecording& r = data.get<LabelRecording>();
  const bool by_operator = params_.label == "operator";
  for (Entity e = 0; e < context.entities() && r.episodes < params_.episodes; ++e) {
    // the operator's key as held during the step, for the state the step left
    const bool success =
        by_operator ? context.read<OperatorLabel>()[e].success_held : outcomes[e].success;
    RewardLabels& episode = r.under_way[e];
    episode.append(features[e].values.data(), success, r.episodes);
    if (!outcomes[e].done()) continue;
    RewardLabels& all = r.labels;
    all.rows.insert(all.rows.end(), episode.rows.begin(), episode.rows.end());
    all.labels.insert(all.labels.end(), episode.labels.begin(), episode.labels.end());
    all.episodes.insert(all.episodes.end(), episode.labels.size(), r.episodes);
    episode.rows.clear();
    episode.labels.clear();
    episode.episodes.clear();
    ++r.episodes;
  }
  if (r.episodes >= params_.episodes) {
    RunControl& control = data.get<RunControl>();
    control.stop = true;
    control.reason = std::to_string(r.episodes) + " labelled episodes recorded";
  }
}

void RewardLabelRecorder::finish(SystemContext& context) const {
  if (params_.path.empty()) return;
  write_reward_labels(params_.path, context.read<LabelRecording>().labels);
}

}  // namespace ohprl
