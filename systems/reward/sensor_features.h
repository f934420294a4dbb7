// The "sensors" feature provider: observation features (systems/sensors/observation_features.h)
// of the sensors' components, read in the observe phase after them: the numbers the observation
// holds for the state the step left, sensed once.
#pragma once

#include "systems/reward/feature_provider.h"
#include "systems/sensors/observation_features.h"

namespace ohprl {

class SensorFeatures final : public FeatureProvider {
 public:
  /// Throws std::invalid_argument for an unknown or repeated feature name.
  explicit SensorFeatures(const std::vector<std::string>& names);
  [[nodiscard]] std::string source() const override { return "sensors"; }
  [[nodiscard]] std::vector<RewardFeatureLayout::Feature> features() const override;
  void declare(Declaration& d) const override;
  void prepare(SystemContext& context) const override;
  void extract(const SystemContext& context, Entity entity, double* out) const override;

 private:
  std::vector<const ObservationFeature*> features_;
  unsigned needs_ = 0;
  int max_object_ = -1;  // the highest object<i> named
};

}  // namespace ohprl
