#include "sessions/classifier_session.h"

#include <cstdio>
#include <iostream>

#include "engine/core/errors.h"
#include "engine/pipeline/scalar_format.h"
#include "sessions/session.h"
#include "systems/reward/reward_labels.h"
#include "systems/reward/reward_model.h"

namespace ohprl::sessions {
namespace {

std::string percent(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f%%", 100.0 * v);
  return buf;
}

void print_confusion(const char* part, const Confusion& c) {
  std::cout << part << ": " << c.count() << " steps, " << c.true_positives + c.false_negatives
            << " successes; accuracy " << percent(c.accuracy()) << ", precision "
            << percent(c.precision()) << ", recall " << percent(c.recall()) << " ("
            << c.false_positives << " false positives, " << c.early_positives
            << " of them the step before a success; " << c.false_negatives << " false negatives)\n";
}

}  // namespace

int train_classifier(const ClassifierRequest& request) {
  ClassifierSettings s;
  if (!request.settings.empty()) s = read_classifier_settings(request.settings);
  if (request.hidden) s.hidden = *request.hidden;
  if (request.steps) s.steps = *request.steps;
  if (request.batch) s.batch = *request.batch;
  if (request.seed) s.seed = *request.seed;
  if (request.holdout) s.holdout = *request.holdout;
  if (request.min_precision) s.min_precision = *request.min_precision;
  const RewardLabels labels = read_reward_labels(request.labels);
  std::cout << labels.count() << " steps, " << labels.positives() << " successes ("
            << labels.label_source << " labels, " << labels.source << " features ["
            << describe_features(labels.features) << "])\n";
  ClassifierReport report;
  RewardModel model = [&] {
    try {
      return train_reward_classifier(labels, s, report);
    } catch (const std::invalid_argument& e) {
      throw RuntimeError(request.labels + ": " + e.what());
    }
  }();
  std::cout << report.episodes << " episodes: training " << report.training_rows << " steps ("
            << report.training_positives << " successes), validation " << report.validation_rows
            << " (" << report.validation_positives << "), held out " << report.holdout_rows << " ("
            << report.holdout_positives << ")\n"
            << "final loss " << format_double(report.final_loss) << "; threshold "
            << format_double(model.threshold);
  if (report.precision_reached) {
    std::cout << " (the lowest with validation precision >= " << percent(s.min_precision) << ")\n";
  } else {
    std::cout << " (no threshold up to " << format_double(threshold_candidates().back())
              << " reaches validation precision " << percent(s.min_precision)
              << "; this one gives the best, " << percent(report.validation.precision()) << ")\n";
  }
  print_confusion("validation", report.validation);
  print_confusion("held out", report.holdout);
  save_reward_model(request.model, model,
                    {{"labels", request.labels},
                     {"holdout_precision", format_double(report.holdout.precision())},
                     {"holdout_recall", format_double(report.holdout.recall())}});
  std::cout << "model written to " << request.model << "\n";
  return kExitOk;
}

int score_classifier(const std::string& model_file, const std::string& labels_file) {
  const RewardModel model = load_reward_model(model_file);
  const RewardLabels labels = read_reward_labels(labels_file);
  if (model.source() != labels.source ||
      describe_features(model.features()) != describe_features(labels.features)) {
    throw RuntimeError(model_file + " was trained on [" + describe_features(model.features()) +
                       "], " + labels_file + " holds [" + describe_features(labels.features) + "]");
  }
  std::vector<std::size_t> all(labels.count());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  std::cout << "threshold " << format_double(model.threshold) << "\n";
  print_confusion(labels_file.c_str(), evaluate_classifier(model, labels, all));
  return kExitOk;
}

}  // namespace ohprl::sessions
