// ohprl reward-classifier: train a success classifier on a label file (ohprl record-rewards) and
// report it on held-out episodes, or score a trained model on another label file
// (sessions/classifier_session.h).
#include "apps/ohprl/commands.h"
#include "sessions/classifier_session.h"

namespace ohprl::cli {
namespace {

int reward_classifier(const Args& args) {
  const std::string& action = args.positional(0);
  if (action == "evaluate") {
    if (args.positional_count() < 3) throw UsageError("evaluate needs MODEL and LABELS");
    return sessions::score_classifier(args.positional(1), args.positional(2));
  }
  if (action != "train") {
    throw UsageError("reward-classifier ACTION is train or evaluate, not '" + action + "'");
  }
  sessions::ClassifierRequest request;
  request.labels = args.positional(1);
  const auto out = args.value("out");
  if (!out) throw UsageError("--out MODEL is required");
  request.model = *out;
  request.settings = args.value("settings").value_or("");
  request.hidden = args.integers("hidden", 1, 4096);
  if (auto n = args.integer("steps", 1)) request.steps = *n;
  if (auto n = args.integer("batch", 2)) request.batch = *n;
  if (auto n = args.integer("seed", 0)) request.seed = static_cast<std::uint64_t>(*n);
  request.holdout = args.number("holdout", 0.05, 0.5);
  request.min_precision = args.number("min-precision", 0.5, 1.0);
  return sessions::train_classifier(request);
}

}  // namespace

Command reward_classifier_command() {
  CommandSpec spec;
  spec.name = "reward-classifier";
  spec.summary = "train a reward classifier on recorded labels, or score one";
  spec.positionals = {"ACTION", "FILE"};
  spec.optional_positionals = {"LABELS"};
  spec.flags = {
      {"out", "MODEL", "train: the model file to write (safetensors)"},
      {"settings", "FILE", "train: settings file (models/press_bell_reward_training.yaml)"},
      {"hidden", "SIZES", "train: hidden layer sizes (default 64,64)"},
      {"steps", "N", "train: Adam steps (default 3000)"},
      {"batch", "N", "train: balanced batch size (default 256)"},
      {"holdout", "F", "train: share of episodes held out (default 0.2)"},
      {"min-precision", "P", "train: validation precision the threshold must reach (default 0.99)"},
      {"seed", "S", "train: seed of the split, initialisation and batches"}};
  spec.details =
      "  ohprl reward-classifier train LABELS --out MODEL [--settings FILE] [flags]\n"
      "  ohprl reward-classifier evaluate MODEL LABELS\n"
      "train splits the recorded episodes into training, validation (picks the threshold) and\n"
      "held-out parts, trains the MLP on balanced batches and prints accuracy, precision and\n"
      "recall on validation and held-out steps with the threshold chosen; settings come from\n"
      "--settings (YAML), then the flags. evaluate scores a model on every step of another\n"
      "label file (episodes recorded with another seed).";
  return {spec, reward_classifier};
}

}  // namespace ohprl::cli
