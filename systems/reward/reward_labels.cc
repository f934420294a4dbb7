#include "systems/reward/reward_labels.h"

#include <algorithm>

#include "engine/core/errors.h"
#include "engine/nn/safetensors.h"
#include "systems/reward/reward_model.h"

namespace ohprl {

std::size_t RewardLabels::positives() const {
  return static_cast<std::size_t>(std::count(labels.begin(), labels.end(), std::uint8_t{1}));
}

void RewardLabels::append(const double* row, bool label, std::int64_t episode) {
  rows.insert(rows.end(), row, row + width);
  labels.push_back(label ? 1 : 0);
  episodes.push_back(episode);
}

void write_reward_labels(const std::string& path, const RewardLabels& l) {
  const auto n = static_cast<std::int64_t>(l.count());
  const std::vector<std::int64_t> labels(l.labels.begin(), l.labels.end());
  nn::write_safetensors(path,
                        {nn::tensor("features", l.rows, {n, static_cast<std::int64_t>(l.width)}),
                         nn::tensor("label", labels, {n}), nn::tensor("episode", l.episodes, {n})},
                        {{"format", kRewardLabelFormat},
                         {"version", std::to_string(kRewardLabelVersion)},
                         {"source", l.source},
                         {"features", describe_features(l.features)},
                         {"label_source", l.label_source},
                         {"pipeline", l.pipeline}});
}

RewardLabels read_reward_labels(const std::string& path) {
  const nn::SafetensorsFile file(path);
  const nn::FileKind kind{kRewardLabelFormat, kRewardLabelVersion, "a reward label file"};
  kind.check(file);
  auto meta = [&](const std::string& key) { return kind.metadata(file, key); };
  RewardLabels l;
  l.source = meta("source");
  try {
    l.features = parse_features(meta("features"));
  } catch (const std::logic_error& e) {
    throw RuntimeError(path + ": malformed feature list (" + e.what() + ")");
  }
  for (const auto& f : l.features) l.width += f.size;
  l.label_source = meta("label_source");
  l.pipeline = meta("pipeline");
  const nn::TensorRecord& label = file.record("label");
  if (label.shape.size() != 1) throw RuntimeError(path + ": 'label' is not a vector");
  const auto n = static_cast<std::size_t>(label.shape[0]);
  const std::vector<std::int64_t> labels = file.i64("label", n);
  for (std::int64_t v : labels) {
    if (v != 0 && v != 1) {
      throw RuntimeError(path + ": a label is " + std::to_string(v) + ", not 0 or 1");
    }
    l.labels.push_back(static_cast<std::uint8_t>(v));
  }
  l.episodes = file.i64("episode", n);
  l.rows = file.f64("features", n * l.width);
  return l;
}

}  // namespace ohprl
