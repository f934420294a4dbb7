// Where a reward classifier's input comes from. A provider names its features, declares what it
// reads, and fills one entity's feature vector in the observe phase from the state the step left.
// The reward_features system owns one; the classifier only sees RewardFeatures and its layout,
// so rendered camera frames through a frozen image encoder can become another provider without
// touching the classifier, its model file or its training.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "components/reward.h"
#include "engine/core/declaration.h"
#include "engine/core/system_context.h"

namespace ohprl {

/// The images provider's encoder of its own, when it has one (image_features_source.h).
struct OwnImageEncoding {
  std::string encoder;  // empty: the image_encoder system's features
  int map_grid = 0;     // ohprl's own encoder only, as image_encoder's
  bool labels = false;  // ohprl's own encoder only: its label head's predictions
};

class FeatureProvider {
 public:
  virtual ~FeatureProvider() = default;
  /// Its name, as a pipeline's `source` writes it.
  [[nodiscard]] virtual std::string source() const = 0;
  /// The features, in order, with their sizes (offsets are filled by the caller).
  [[nodiscard]] virtual std::vector<RewardFeatureLayout::Feature> features() const = 0;
  virtual void declare(Declaration& d) const = 0;
  virtual void prepare(SystemContext&) const {}
  /// Writes the entity's features (their total size) to `out`.
  virtual void extract(const SystemContext& context, Entity entity, double* out) const = 0;
};

/// The providers ohprl has: "sensors" (any observation feature, read from the post-step physics
/// state by the same code as the sensors) and "images" (the image_encoder's features of the
/// cameras named, all when none is), the latter followed by the `proprioception` sensor features
/// when any is named; with `own.encoder`, "images" encodes those cameras with that encoder itself
/// (image_features_source.h). Throws std::invalid_argument for an unknown source, a feature the
/// source lacks, proprioception or an encoder beside sensors, or proprioception that is object or
/// goal state.
[[nodiscard]] std::unique_ptr<FeatureProvider> make_feature_provider(
    const std::string& source, const std::vector<std::string>& features,
    const std::vector<std::string>& proprioception = {}, const OwnImageEncoding& own = {});
[[nodiscard]] std::vector<std::string> feature_provider_sources();

}  // namespace ohprl
