// ohprl record-rewards: run a pipeline and store, for every step, the reward features of the
// state it left with a success label (the simulator's detector, or the operator's success key),
// for `ohprl reward-classifier train`.
#include <iostream>
#include <string>

#include "apps/ohprl/commands.h"
#include "apps/ohprl/training.h"
#include "components/episode.h"
#include "components/operator.h"
#include "components/reward.h"
#include "engine/core/errors.h"
#include "engine/run/run_loop.h"
#include "engine/run/stop_signal.h"
#include "systems/register_builtin.h"
#include "systems/reward/reward_labels.h"

namespace ohprl::cli {
namespace {

int record_rewards(const Args& args) {
  install_stop_handlers();
  const auto path = args.value("out");
  if (!path) throw UsageError("--out FILE is required");
  const std::string label = args.value("label").value_or("detector");
  if (label != "detector" && label != "operator") {
    throw UsageError("--label is detector or operator, not '" + label + "'");
  }
  const bool by_operator = label == "operator";
  const Pipeline pipeline =
      load_from_args(args, labelling_overrides(load_from_args(args), by_operator));
  const auto wanted =
      static_cast<std::size_t>(pipeline.run.episodes > 0 ? pipeline.run.episodes : 100);

  PipelineRun run(pipeline, nullptr);
  World& world = run.world();
  if (!world.has<RewardFeatureLayout>()) {
    throw UsageError(pipeline.source +
                     ": the pipeline has no reward_features system, so there "
                     "is nothing to label (add one; see pipelines/press_bell_classifier.yaml)");
  }
  if (by_operator && !world.has<OperatorLabel>()) {
    throw UsageError(pipeline.source +
                     ": --label operator needs a spacemouse_operator with a success_button");
  }
  const RewardFeatureLayout& layout = world.resource<RewardFeatureLayout>();
  RewardLabels labels;
  labels.source = layout.provider;
  labels.features = layout.features;
  labels.width = layout.size;
  labels.label_source = label;
  labels.pipeline = pipeline.source;
  // each entity's episode under way, kept only once it finishes (and only `wanted` of them)
  std::vector<RewardLabels> under_way(world.entities(), labels);
  std::size_t finished = 0;
  run.run(~std::uint64_t{0}, [&](std::uint64_t) {
    const auto features = world.components<RewardFeatures>();
    const auto outcomes = world.components<StepOutcome>();
    for (Entity e = 0; e < world.entities() && finished < wanted; ++e) {
      // the operator's key as held during the step, for the state the step left
      const bool success =
          by_operator ? world.components<OperatorLabel>()[e].success_held : outcomes[e].success;
      const auto episode = static_cast<std::int64_t>(finished);
      under_way[e].append(features[e].values.data(), success, episode);
      if (!outcomes[e].done()) continue;
      labels.rows.insert(labels.rows.end(), under_way[e].rows.begin(), under_way[e].rows.end());
      labels.labels.insert(labels.labels.end(), under_way[e].labels.begin(),
                           under_way[e].labels.end());
      labels.episodes.insert(labels.episodes.end(), under_way[e].labels.size(), episode);
      under_way[e] = RewardLabels{};
      under_way[e].width = labels.width;
      ++finished;
    }
    return finished < wanted;
  });
  // what was recorded is written even when stopped early (whole episodes only)
  write_reward_labels(*path, labels);
  std::cout << labels.count() << " labelled steps (" << labels.positives() << " successes) from "
            << finished << " episodes in " << *path << "\n";
  return stop_requested() && finished < wanted ? kExitInterrupted : kExitOk;
}

}  // namespace

Command record_rewards_command() {
  CommandSpec spec;
  spec.name = "record-rewards";
  spec.summary = "record steps labelled success or not, to train a reward classifier";
  spec.positionals = {"PIPELINE"};
  spec.flags = pipeline_flags();
  spec.flags.push_back({"out", "FILE", "label file to write (safetensors)"});
  spec.flags.push_back({"label", "SOURCE",
                        "detector (the task's success check, default) or "
                        "operator (a spacemouse_operator's success_button)"});
  spec.details =
      "Runs the pipeline for --episodes episodes (default 100) with its reward classifier, the\n"
      "learner and the simulated operator off, and stores every step's reward features (the\n"
      "pipeline's reward_features system) with its label. Ctrl-C writes what was recorded.\n"
      "Example: ohprl record-rewards pipelines/press_bell_classifier.yaml --policy noisy_expert "
      "--episodes 400 --out labels.safetensors";
  return {spec, record_rewards};
}

}  // namespace ohprl::cli
