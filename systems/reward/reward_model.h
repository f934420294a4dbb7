// A binary success classifier: the named input features standardised by the training set's
// mean and spread, then an MLP (engine/nn; HIL-SERL's head: two hidden layers with LayerNorm and
// tanh) to one logit; success when sigmoid(logit) > threshold.
//
// Its file is safetensors: the network's blocks, the standardisation, and in the metadata the
// format and version, the feature source and list, the hidden sizes, the threshold, and an FNV-1a
// checksum over every tensor and every other metadata entry, so a truncated, edited or
// bit-flipped file is refused with a message instead of silently judging with damaged weights.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "components/reward.h"
#include "engine/nn/mlp.h"
#include "engine/nn/parameters.h"

namespace ohprl {

inline constexpr const char* kRewardModelFormat = "ohprl-reward-classifier";
inline constexpr int kRewardModelVersion = 1;
// what a model's or label file's metadata may declare (a damaged file must not allocate more)
inline constexpr std::int64_t kMaxFeatureSize = 1 << 16;
inline constexpr std::int64_t kMaxHiddenSize = 4096;

class RewardModel {
 public:
  using Feature = RewardFeatureLayout::Feature;

  RewardModel(std::string source, std::vector<Feature> features, std::vector<Eigen::Index> hidden);
  RewardModel(const RewardModel& other);
  RewardModel& operator=(const RewardModel&) = delete;

  [[nodiscard]] const std::string& source() const noexcept { return source_; }
  [[nodiscard]] const std::vector<Feature>& features() const noexcept { return features_; }
  [[nodiscard]] std::size_t input_size() const noexcept { return input_size_; }
  [[nodiscard]] const std::vector<Eigen::Index>& hidden() const noexcept { return hidden_; }

  nn::Parameters<float>& parameters() noexcept { return params_; }
  [[nodiscard]] const nn::Parameters<float>& parameters() const noexcept { return params_; }
  [[nodiscard]] const nn::Mlp<float>& network() const noexcept { return net_; }

  /// Per-feature standardisation: x' = (x - mean) * inv_std.
  std::vector<float> mean, inv_std;
  double threshold = 0.5;

  /// Standardised inputs (input_size x count) from `count` raw rows of input_size values.
  void standardize(const double* rows, std::size_t count, nn::Matrix<float>& out) const;
  /// The logits of standardised inputs, one per column.
  void logits(const nn::Matrix<float>& x, nn::MlpTape<float>& tape) const;
  /// P(success) of one raw feature row.
  [[nodiscard]] double probability(const double* row, nn::MlpTape<float>& tape,
                                   nn::Matrix<float>& scratch) const;

 private:
  std::string source_;
  std::vector<Feature> features_;
  std::size_t input_size_ = 0;
  std::vector<Eigen::Index> hidden_;
  nn::Parameters<float> params_;
  nn::Mlp<float> net_;
};

/// "name:size,name:size" (what a model and a label file record and compare).
[[nodiscard]] std::string describe_features(const std::vector<RewardFeatureLayout::Feature>& f);
/// The inverse; throws std::invalid_argument on a malformed list.
[[nodiscard]] std::vector<RewardFeatureLayout::Feature> parse_features(const std::string& text);

/// Writes the model atomically; `notes` go into the metadata as they are (training figures).
void save_reward_model(const std::string& path, const RewardModel& model,
                       const std::map<std::string, std::string>& notes = {});
/// Reads and checks a model; throws RuntimeError naming the file and what is wrong.
[[nodiscard]] RewardModel load_reward_model(const std::string& path);

/// sigmoid, without overflow for large |logit|.
[[nodiscard]] inline double sigmoid(double logit) {
  return logit >= 0 ? 1.0 / (1.0 + std::exp(-logit)) : std::exp(logit) / (1.0 + std::exp(logit));
}

}  // namespace ohprl
