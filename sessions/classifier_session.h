// ohprl reward-classifier as one call each: train a success classifier on a label file (settings
// from a YAML file, then the command line's), report it on held-out episodes and save it; or
// score a saved model on another label file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "systems/reward/classifier_training.h"

namespace ohprl::sessions {

struct ClassifierRequest {
  std::string labels;
  std::string model;     // the model file to write
  std::string settings;  // a settings file (models/press_bell_reward_training.yaml), or empty
  // the command line's settings, over the file's
  std::optional<std::vector<std::int64_t>> hidden;
  std::optional<std::int64_t> steps, batch;
  std::optional<std::uint64_t> seed;
  std::optional<double> holdout, min_precision;
};

/// Trains, prints the report and saves the model; returns the exit code.
int train_classifier(const ClassifierRequest& request);

/// Scores `model` on every step of `labels` and prints it; returns the exit code.
int score_classifier(const std::string& model, const std::string& labels);

}  // namespace ohprl::sessions
