// ohprl record-rewards: store every step's reward features with a success label, for
// `ohprl reward-classifier train` (the pipeline's label mode; sessions/recording.h).
#include "apps/ohprl/commands.h"
#include "sessions/recording.h"

namespace ohprl::cli {
namespace {

int record_rewards(const Args& args) {
  sessions::LabelRequest request;
  request.pipeline = recording_choice(args);
  const auto path = args.value("out");
  if (!path) throw UsageError("--out FILE is required");
  request.path = *path;
  request.label = args.value("label").value_or("detector");
  request.episodes = args.integer("episodes", 1).value_or(100);
  return sessions::record_labels(request);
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
      "Runs the pipeline in its label mode (label_by_operator with --label operator: the\n"
      "reward classifier, the learner and the simulated operator off) for --episodes episodes\n"
      "(default 100), and stores every step's reward features (the pipeline's reward_features\n"
      "system) with its label. Ctrl-C writes what was recorded.\n"
      "Example: ohprl record-rewards pipelines/press_bell_classifier.yaml --policy noisy_expert "
      "--episodes 400 --out labels.safetensors";
  return {spec, record_rewards};
}

}  // namespace ohprl::cli
