// Training a reward classifier from labelled steps (HIL-SERL's recipe where the paper is silent):
// episodes split into a training part, a validation part that picks the threshold, and a held-out
// part that is only measured; inputs standardised by the training part; Adam on the binary cross
// entropy of balanced batches (half successes, half failures, drawn with replacement, since
// successes are a few percent of the steps).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/pipeline/params.h"
#include "systems/reward/reward_labels.h"
#include "systems/reward/reward_model.h"

namespace ohprl {

struct ClassifierSettings {
  std::vector<std::int64_t> hidden = {64, 64};
  std::int64_t steps = 3000;
  std::int64_t batch = 256;
  double learning_rate = 1e-3;
  double validation = 0.15;  // fractions of the episodes
  double holdout = 0.2;
  double min_precision = 0.99;  // the threshold is the lowest reaching this on validation
  std::uint64_t seed = 0;

  template <class V>
  void visit(V& v) {
    v("hidden", hidden, Spec("hidden layer widths of the MLP"));
    v("steps", steps, Spec("Adam steps").range(1, 10000000));
    v("batch", batch, Spec("balanced batch size (half successes)").range(2, 1 << 20));
    v("learning_rate", learning_rate, Spec("Adam step size").above(0));
    v("validation", validation,
      Spec("share of episodes that picks the threshold").range(0.05, 0.5));
    v("holdout", holdout, Spec("share of episodes held out and only measured").range(0.05, 0.5));
    v("min_precision", min_precision,
      Spec("validation precision the threshold must reach").range(0.5, 1.0));
    v("seed", seed, Spec("seed of the split, the initialisation and the batches"));
  }
};

/// Settings from a YAML file of these keys (models/press_bell_reward_training.yaml), strictly
/// checked: a ConfigError names the file, line, column and key of a mistake.
[[nodiscard]] ClassifierSettings read_classifier_settings(const std::string& path);

/// Counts of one split at one threshold.
struct Confusion {
  std::size_t true_positives = 0, false_positives = 0, true_negatives = 0, false_negatives = 0;
  // false positives on the step right before a success of the same episode: a reward one
  // step early, where the task was all but done
  std::size_t early_positives = 0;
  [[nodiscard]] std::size_t count() const {
    return true_positives + false_positives + true_negatives + false_negatives;
  }
  [[nodiscard]] double accuracy() const;
  [[nodiscard]] double precision() const;  // 1 when nothing was predicted positive
  [[nodiscard]] double recall() const;     // 1 when there were no positives
};

struct ClassifierReport {
  std::size_t training_rows = 0, validation_rows = 0, holdout_rows = 0;
  std::size_t training_positives = 0, validation_positives = 0, holdout_positives = 0;
  std::size_t episodes = 0;
  double final_loss = 0.0;         // mean BCE of the last 100 balanced batches
  bool precision_reached = false;  // some threshold reached min_precision on validation
  Confusion validation, holdout;
};

/// The candidates a classifier's threshold is chosen from: 0.50 to 0.99 by 0.01, then 0.995, 0.998,
/// 0.999, 0.9995 and 0.9999 (a confident classifier's false positives sit above 0.95).
[[nodiscard]] const std::vector<double>& threshold_candidates();

struct ThresholdChoice {
  double threshold = -1.0;
  bool reached = false;  // false: no candidate reached the precision; the most precise one
};

/// The lowest candidate whose precision on the rows `which` (probabilities p, in that order)
/// reaches min_precision, the most recall for that precision; when none does, the one with the
/// best precision. A threshold that finds no success is never chosen; throws
/// std::invalid_argument when every one finds none.
[[nodiscard]] ThresholdChoice choose_threshold(const std::vector<double>& p,
                                               const RewardLabels& labels,
                                               const std::vector<std::size_t>& which,
                                               double min_precision);

/// The binary cross entropy of logits against labels (mean) and its gradient per logit:
/// d/dz = (sigmoid(z) - y) / n.
double binary_cross_entropy(const nn::Matrix<float>& logits, const std::vector<float>& labels,
                            nn::Matrix<float>* gradient);

/// Trains on `labels`; throws std::invalid_argument when a split lacks successes or failures.
[[nodiscard]] RewardModel train_reward_classifier(const RewardLabels& labels,
                                                  const ClassifierSettings& settings,
                                                  ClassifierReport& report);

/// The confusion of `model` (at its threshold) on the rows `which` of `labels`.
[[nodiscard]] Confusion evaluate_classifier(const RewardModel& model, const RewardLabels& labels,
                                            const std::vector<std::size_t>& which);

}  // namespace ohprl
