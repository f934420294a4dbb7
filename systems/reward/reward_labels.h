// Labelled steps for training a reward classifier: each row is the reward features of the state
// a step left and whether that state was a success (from the simulator's detector or from the
// operator's success key), with the episode it belongs to, so held-out splits keep episodes
// whole. The file is safetensors, versioned, and names its feature source and list.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "components/reward.h"

namespace ohprl {

inline constexpr const char* kRewardLabelFormat = "ohprl-reward-labels";
inline constexpr int kRewardLabelVersion = 1;

struct RewardLabels {
  std::string source;  // the feature provider
  std::vector<RewardFeatureLayout::Feature> features;
  std::string label_source;  // "detector" or "operator"
  std::string pipeline;      // the file they were recorded with
  std::size_t width = 0;     // values per row
  std::vector<double> rows;  // count x width
  std::vector<std::uint8_t> labels;
  std::vector<std::int64_t> episodes;  // the episode each row belongs to, run-wide numbering

  [[nodiscard]] std::size_t count() const noexcept { return labels.size(); }
  [[nodiscard]] std::size_t positives() const;
  void append(const double* row, bool label, std::int64_t episode);
};

void write_reward_labels(const std::string& path, const RewardLabels& labels);
/// Throws RuntimeError naming the file for anything that is not a readable label file.
[[nodiscard]] RewardLabels read_reward_labels(const std::string& path);

}  // namespace ohprl
