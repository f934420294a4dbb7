// ohprl reward-classifier: train a success classifier on a label file (ohprl record-rewards) and
// report it on held-out episodes, or score a trained model on another label file.
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

#include "apps/ohprl/commands.h"
#include "engine/core/errors.h"
#include "engine/pipeline/scalar_format.h"
#include "systems/reward/classifier_training.h"
#include "systems/reward/reward_labels.h"
#include "systems/reward/reward_model.h"

namespace ohprl::cli {
namespace {

double fraction(const Args& args, const std::string& flag, double fallback, double lo, double hi) {
  const auto text = args.value(flag);
  if (!text) return fallback;
  const auto parsed = parse_double(*text);
  if (!parsed || !(*parsed >= lo && *parsed <= hi)) {
    throw UsageError("--" + flag + " expects a number in [" + format_double(lo) + ", " +
                     format_double(hi) + "], got '" + *text + "'");
  }
  return *parsed;
}

std::vector<Eigen::Index> hidden_sizes(const std::string& text) {
  std::vector<Eigen::Index> sizes;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) {
    const auto n = parse_int64(item);
    if (!n || *n < 1 || *n > 4096) {
      throw UsageError("--hidden expects sizes such as 64,64, got '" + text + "'");
    }
    sizes.push_back(static_cast<Eigen::Index>(*n));
  }
  if (sizes.empty()) throw UsageError("--hidden expects sizes such as 64,64, got '" + text + "'");
  return sizes;
}

std::string percent(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f%%", 100.0 * v);
  return buf;
}

void print_confusion(const char* part, const Confusion& c) {
  std::cout << part << ": " << c.count() << " steps, " << c.true_positives + c.false_negatives
            << " successes; accuracy " << percent(c.accuracy()) << ", precision "
            << percent(c.precision()) << ", recall " << percent(c.recall()) << " ("
            << c.false_positives << " false positives, " << c.false_negatives
            << " false negatives)\n";
}

int train(const Args& args) {
  const auto out = args.value("out");
  if (!out) throw UsageError("--out MODEL is required");
  const RewardLabels labels = read_reward_labels(args.positional(1));
  ClassifierSettings s;
  if (auto h = args.value("hidden")) s.hidden = hidden_sizes(*h);
  s.steps = args.integer("steps", 1).value_or(s.steps);
  s.batch = args.integer("batch", 2).value_or(s.batch);
  s.seed = static_cast<std::uint64_t>(args.integer("seed", 0).value_or(0));
  s.holdout = fraction(args, "holdout", s.holdout, 0.05, 0.5);
  s.min_precision = fraction(args, "min-precision", s.min_precision, 0.5, 1.0);
  std::cout << labels.count() << " steps, " << labels.positives() << " successes ("
            << labels.label_source << " labels, " << labels.source << " features ["
            << describe_features(labels.features) << "])\n";
  ClassifierReport report;
  RewardModel model = [&] {
    try {
      return train_reward_classifier(labels, s, report);
    } catch (const std::invalid_argument& e) {
      throw RuntimeError(args.positional(1) + ": " + e.what());
    }
  }();
  std::cout << report.episodes << " episodes: training " << report.training_rows << " steps ("
            << report.training_positives << " successes), validation " << report.validation_rows
            << " (" << report.validation_positives << "), held out " << report.holdout_rows << " ("
            << report.holdout_positives << ")\n"
            << "final loss " << format_double(report.final_loss) << "; threshold "
            << format_double(model.threshold)
            << " (the lowest with validation precision >= " << percent(s.min_precision) << ")\n";
  print_confusion("validation", report.validation);
  print_confusion("held out", report.holdout);
  save_reward_model(*out, model,
                    {{"labels", args.positional(1)},
                     {"holdout_precision", format_double(report.holdout.precision())},
                     {"holdout_recall", format_double(report.holdout.recall())}});
  std::cout << "model written to " << *out << "\n";
  return kExitOk;
}

int evaluate(const Args& args) {
  if (args.positional_count() < 3) throw UsageError("evaluate needs MODEL and LABELS");
  const RewardModel model = load_reward_model(args.positional(1));
  const RewardLabels labels = read_reward_labels(args.positional(2));
  if (model.source() != labels.source ||
      describe_features(model.features()) != describe_features(labels.features)) {
    throw RuntimeError(args.positional(1) + " was trained on [" +
                       describe_features(model.features()) + "], " + args.positional(2) +
                       " holds [" + describe_features(labels.features) + "]");
  }
  std::vector<std::size_t> all(labels.count());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  std::cout << "threshold " << format_double(model.threshold) << "\n";
  print_confusion(args.positional(2).c_str(), evaluate_classifier(model, labels, all));
  return kExitOk;
}

int reward_classifier(const Args& args) {
  const std::string& action = args.positional(0);
  if (action == "train") return train(args);
  if (action == "evaluate") return evaluate(args);
  throw UsageError("reward-classifier ACTION is train or evaluate, not '" + action + "'");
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
      {"hidden", "SIZES", "train: hidden layer sizes (default 64,64)"},
      {"steps", "N", "train: Adam steps (default 3000)"},
      {"batch", "N", "train: balanced batch size (default 256)"},
      {"holdout", "F", "train: share of episodes held out (default 0.2)"},
      {"min-precision", "P", "train: validation precision the threshold must reach (default 0.99)"},
      {"seed", "S", "train: seed of the split, initialisation and batches"}};
  spec.details =
      "  ohprl reward-classifier train LABELS --out MODEL [flags]\n"
      "  ohprl reward-classifier evaluate MODEL LABELS\n"
      "train splits the recorded episodes into training, validation (15%, picks the threshold)\n"
      "and held-out parts, trains the MLP on balanced batches and prints accuracy, precision\n"
      "and recall on validation and held-out steps with the threshold chosen. evaluate scores a\n"
      "model on every step of another label file (episodes recorded with another seed).";
  return {spec, reward_classifier};
}

}  // namespace ohprl::cli
