#include "systems/reward/reward_classifier.h"

#include "components/episode.h"
#include "components/reward.h"
#include "components/task.h"
#include "engine/core/errors.h"
#include "engine/core/system_context.h"

namespace ohprl {
namespace {

bool is_failure(TaskEvent e) {
  return e != TaskEvent::none && e != TaskEvent::success && e != TaskEvent::time_limit;
}

// the judge's outcome with the classifier's success in place of its own. A task judge never
// reports a success and a failure together (task::end_step), so a failure event here is the
// judge's, and it stands.
void replace_success(bool success, StepOutcome& outcome, EpisodeClock& clock, TaskStatus& status) {
  const bool failed = is_failure(status.event);
  const double reward = success && !failed ? 1.0 : 0.0;
  clock.episode_return += reward - outcome.reward;
  outcome.reward = reward;
  outcome.success = success && !failed;
  outcome.terminated = outcome.success || failed;
  outcome.truncated = !outcome.terminated && outcome.out_of_time;
  if (!failed) {
    status.event = outcome.success ? TaskEvent::success
                                   : (outcome.truncated ? TaskEvent::time_limit : TaskEvent::none);
  }
}

}  // namespace

void RewardClassifier::declare_extra(Declaration& d) const {
  // the judge's outcome is the ground truth in either mode, and rewritten in one
  if (params_.reward == "classifier") {
    d.write<StepOutcome>().write<EpisodeClock>().write<TaskStatus>();
  } else {
    d.read<StepOutcome>();
  }
}

void RewardClassifier::prepare(SystemContext& context) const {
  auto model = std::make_shared<const RewardModel>(load_reward_model(params_.model));
  const RewardFeatureLayout& layout = context.read<RewardFeatureLayout>();
  const std::string expected = describe_features(layout.features);
  if (model->source() != layout.provider || describe_features(model->features()) != expected) {
    throw RuntimeError(params_.model + ": trained on " + model->source() + " features [" +
                       describe_features(model->features()) + "], but this pipeline's " +
                       "reward_features gives " + layout.provider + " features [" + expected +
                       "]; retrain it on labels recorded with this pipeline");
  }
  RewardClassifierModel& loaded = context.emplace<RewardClassifierModel>();
  loaded.model = std::move(model);
  loaded.threshold = params_.threshold > 0.0 ? params_.threshold : loaded.model->threshold;
}

void RewardClassifier::run(SystemContext& context, const View& data) const {
  const RewardClassifierModel& loaded = data.get<RewardClassifierModel>();
  const auto features = data.get<RewardFeatures>();
  const auto verdicts = data.get<RewardVerdict>();
  const bool replaces = params_.reward == "classifier";
  const auto outcomes = replaces ? context.write<StepOutcome>() : Span<StepOutcome>();
  const auto judged = replaces ? Span<const StepOutcome>() : context.read<StepOutcome>();
  nn::MlpTape<float> tape;
  nn::Matrix<float> scratch;
  // entity order on one thread: a few thousand flops per entity, and one tape
  for (Entity e = 0; e < context.entities(); ++e) {
    RewardVerdict& v = verdicts[e];
    if (v.last_step_ended_episode) {
      v = RewardVerdict{};  // the last step ended an episode: this one is the next one's first
    }
    v.probability = loaded.model->probability(features[e].values.data(), tape, scratch);
    v.streak = v.probability > loaded.threshold ? v.streak + 1 : 0;
    v.predicted = v.streak >= params_.consecutive;
    v.detector_success = replaces ? outcomes[e].success : judged[e].success;
    v.detector_succeeded = v.detector_succeeded || v.detector_success;
    v.false_positives += v.predicted && !v.detector_success ? 1 : 0;
    v.false_negatives += v.detector_success && !v.predicted ? 1 : 0;
    if (replaces) {
      replace_success(v.predicted, outcomes[e], context.write<EpisodeClock>()[e],
                      context.write<TaskStatus>()[e]);
    }
    v.last_step_ended_episode = replaces ? outcomes[e].done() : judged[e].done();
  }
}

}  // namespace ohprl
