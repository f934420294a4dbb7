// A feature provider that concatenates others' features in order: an image classifier's cameras
// followed by the robot's own sensors (reward_features' `proprioception`), as the policy of a
// vision pipeline sees both. Its source is the parts' sources joined by '+' ("images+sensors"),
// so a model trained on images alone is refused by a pipeline that adds proprioception.
#pragma once

#include <memory>
#include <vector>

#include "systems/reward/feature_provider.h"

namespace ohprl {

class CombinedFeatures final : public FeatureProvider {
 public:
  explicit CombinedFeatures(std::vector<std::unique_ptr<FeatureProvider>> parts);
  [[nodiscard]] std::string source() const override;
  [[nodiscard]] std::vector<RewardFeatureLayout::Feature> features() const override;
  void declare(Declaration& d) const override;
  void prepare(SystemContext& context) const override;
  void extract(const SystemContext& context, Entity entity, double* out) const override;

 private:
  std::vector<std::unique_ptr<FeatureProvider>> parts_;
  // each part's total size, known once it is prepared (an image source's after the encoder's)
  mutable std::vector<std::size_t> sizes_;
};

}  // namespace ohprl
